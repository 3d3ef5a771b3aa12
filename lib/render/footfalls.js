// A footfall diagram (Hildebrand's gait diagram): a bar per foot over time,
// solid where the foot is on the ground, with a cursor at the frame shown,
// so a viewer reads which foot is down, when, and which leads. Drawn on any
// 2D context, under a creature's animation or on a canvas of its own. Pure
// drawing once the footfalls are read (lib/gait/feet.js).
import { footfalls } from '../gait/feet.js';

/**
 * @typedef {object} FootfallDiagram  what a diagram draws, for a whole trajectory
 * @property {{ id: string, far: boolean, down: Uint8Array }[]} feet  per leg, frame by frame
 * @property {Uint8Array} other  frames where something other than a foot touches the ground
 * @property {number} timeStep  s per frame
 */

/**
 * The diagram of a trajectory that recorded its contacts, or null for one
 * without legs or contacts.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {number} gravity  m/s² (its world's)
 * @returns {FootfallDiagram | null}
 */
export function footfallDiagram(t, gravity) {
  if (!t.contacts || !t.legs?.length || t.every !== 1) return null;
  const f = footfalls(t, { from: 0, end: t.frameCount - 1, gravity });
  return {
    feet: t.legs.map((l, k) => ({ id: l.id, far: t.bodies[l.bones[0]].side === 'far', down: f.down[k] })),
    other: f.other, timeStep: t.timeStep,
  };
}

/**
 * Draws the diagram of the `seconds` around `frame` into a rectangle.
 * @param {CanvasRenderingContext2D} ctx
 * @param {FootfallDiagram} d
 * @param {number} frame  the frame the cursor marks
 * @param {{ x: number, y: number, width: number, height: number }} rect  px
 * @param {import('./style.js').RenderStyle} style
 * @param {{ seconds?: number, labels?: boolean, fontPx?: number }} [options]  seconds: the span shown (3); fontPx: the labels' size, else fitted to the rows
 */
export function drawFootfalls(ctx, d, frame, rect, style, { seconds = 3, labels = true, fontPx = 0 } = {}) {
  const n = d.feet.length;
  if (n === 0 || rect.height < 2 * n) return;
  const span = Math.max(1, Math.round(seconds / d.timeStep));
  const first = frame - Math.floor(span / 2);
  const rowH = rect.height / n;
  // a page asks for legible labels (fontPx); an image fits them to its rows
  const size = fontPx || Math.max(7, Math.min(11, Math.floor(rowH * 0.8)));
  ctx.save();
  ctx.font = `${size}px ${style.font}`;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  const labelW = labels ? Math.min(rect.width * 0.3, Math.max(...d.feet.map((f) => ctx.measureText(f.id).width)) + 6) : 0;
  const x0 = rect.x + labelW, w = rect.width - labelW;
  const px = w / span;
  ctx.fillStyle = style.overlay;
  ctx.fillRect(rect.x, rect.y, rect.width, rect.height);
  d.feet.forEach((foot, k) => {
    const y = rect.y + k * rowH;
    if (labels) { ctx.fillStyle = style.text; ctx.fillText(foot.id, rect.x + 3, y + rowH / 2); }
    ctx.fillStyle = foot.far ? style.boneFar ?? style.bone : style.bone;
    // each run of frames with the foot down, as one bar
    let i = Math.max(0, first);
    const last = Math.min(foot.down.length, first + span);
    while (i < last) {
      if (!foot.down[i]) { i += 1; continue; }
      let j = i;
      while (j < last && foot.down[j]) j += 1;
      ctx.fillRect(x0 + (i - first) * px, y + rowH * 0.2, Math.max(1, (j - i) * px), rowH * 0.6);
      i = j;
    }
  });
  // the cursor at the frame shown
  ctx.strokeStyle = style.headContact;
  ctx.lineWidth = 1.5;
  const cx = x0 + (frame - first + 0.5) * px;
  ctx.beginPath();
  ctx.moveTo(cx, rect.y);
  ctx.lineTo(cx, rect.y + rect.height);
  ctx.stroke();
  ctx.restore();
}

/**
 * A diagram as runs of frames, [from, to) per foot, for sending over the
 * wire (a page draws it with diagramFromRuns): a bar per run.
 * @param {FootfallDiagram} d
 */
export function footfallRuns(d) {
  /** @param {Uint8Array} down @returns {[number, number][]} */
  const runs = (down) => {
    /** @type {[number, number][]} */
    const out = [];
    for (let i = 0; i < down.length; i++) {
      if (!down[i]) continue;
      let j = i;
      while (j < down.length && down[j]) j += 1;
      out.push([i, j]);
      i = j;
    }
    return out;
  };
  return { timeStep: d.timeStep, frames: d.other.length, feet: d.feet.map((f) => ({ id: f.id, far: f.far, runs: runs(f.down) })), other: runs(d.other) };
}

/**
 * The diagram that footfallRuns sent.
 * @param {ReturnType<typeof footfallRuns>} r
 * @returns {FootfallDiagram}
 */
export function diagramFromRuns(r) {
  /** @param {[number, number][]} runs */
  const fill = (runs) => {
    const a = new Uint8Array(r.frames);
    for (const [from, to] of runs) a.fill(1, Math.max(0, from), Math.min(r.frames, to));
    return a;
  };
  return { timeStep: r.timeStep, feet: r.feet.map((f) => ({ id: f.id, far: f.far, down: fill(f.runs) })), other: fill(r.other) };
}
