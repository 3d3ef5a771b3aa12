// @ts-check
// Where the editor's canvas looks: pixels per metre, the world x at its left
// edge and the row of the ground. The wheel zooms about the pointer, a drag
// on empty space pans, and fit shows the creature and its goal line
// together, zooming out as far as that takes (a goal 8 m away included).

const ZOOM = { min: 10, max: 1500 };
/** the closest fit zooms in, px/m: a tiny creature is not blown up to fill the canvas */
const FIT_MAX = 300;

/**
 * @param {HTMLCanvasElement} canvas
 * @param {{ width: number, height: number }} size  CSS px, kept current by autoSize
 * @param {() => void} changed  called after a zoom or a pan
 */
export function createView(canvas, size, changed) {
  const view = {
    scale: 100, left: -1.5, groundY: 300,
    /** until the user zooms or pans, a resize fits again */
    auto: true,
    /** The canvas's drawing area on the screen (inside its border). */
    origin() {
      const r = canvas.getBoundingClientRect();
      return [r.left + canvas.clientLeft, r.top + canvas.clientTop];
    },
    /** @param {{ clientX: number, clientY: number }} e */
    toWorld(e) {
      const [ox, oy] = view.origin();
      return [view.left + (e.clientX - ox) / view.scale, (view.groundY - (e.clientY - oy)) / view.scale];
    },
    /** canvas px of a world point */
    toScreen: (/** @type {[number, number] | number[]} */ [x, y]) => [(x - view.left) * view.scale, view.groundY - y * view.scale],
    /** @param {ReturnType<typeof import('./skeleton-doc.js').poseOf>} pose  what is drawn of the document */
    fit(pose) {
      const W = size.width;
      const H = size.height;
      const xs = [pose.startX, ...(Number.isFinite(pose.goalX) ? [pose.goalX] : [])];
      let top = 0.5;
      for (let b = 0; b < pose.bodies.length; b++) {
        const body = pose.bodies[b];
        const [x, y] = [pose.poses[b * 3], pose.poses[b * 3 + 1]];
        // a bone's box lies within this of its centre, whatever its angle
        const r = body.kind === 'circle' ? body.radius ?? 0 : (body.halfLength ?? 0) + (body.halfWidth ?? 0);
        xs.push(x - r, x + r);
        top = Math.max(top, y + r);
      }
      const x0 = Math.min(...xs);
      const x1 = Math.max(...xs);
      const margin = 40;
      const ground = H * 0.82;
      view.scale = Math.max(ZOOM.min, Math.min(FIT_MAX, (W - 2 * margin) / Math.max(0.5, x1 - x0), (ground - 24) / top));
      view.left = (x0 + x1) / 2 - W / 2 / view.scale;
      view.groundY = ground;
      view.auto = true;
    },
    /**
     * Zooms by `factor` keeping the world point under canvas px (px, py) where it is.
     * @param {number} factor
     * @param {number[]} p
     */
    zoomAt(factor, [px, py]) {
      const scale = Math.min(ZOOM.max, Math.max(ZOOM.min, view.scale * factor));
      const wx = view.left + px / view.scale;
      const wy = (view.groundY - py) / view.scale;
      view.scale = scale;
      view.left = wx - px / scale;
      view.groundY = py + wy * scale;
      view.auto = false;
      changed();
    },
    /** @param {number} dx  @param {number} dy  canvas px */
    pan(dx, dy) {
      view.left -= dx / view.scale;
      view.groundY += dy;
      view.auto = false;
      changed();
    },
  };
  return view;
}
