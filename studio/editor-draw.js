// Draws the editor's canvas: the creature with the renderer's own code
// (lib/render/draw.js, as the PNGs and GIFs are drawn), and on top of it what
// only an editor shows: the selected bone, the bone a message is about, the
// end points to drag, and the goal line's label.
import { drawFrame } from '/lib/render/draw.js';
import { DEFAULT_STYLE } from '/lib/render/style.js';
import { isEditable, isDrawable, hasEnds, ends, poseOf, goalOf } from '/studio/skeleton-doc.js';

/** Text on the canvas, CSS px: legible at every canvas size. */
export const STYLE = Object.freeze({ ...DEFAULT_STYLE, labels: true, textSize: 12 });
const SELECTED = '#b7791f';
const BAD = '#c62828';

/** Outlines a bone on top of everything (a short one may be under its head); a bone with no box, where it would be. */
function outline(ctx, view, b, colour, { dash = [], pad = 3 } = {}) {
  const [ax, ay] = view.toScreen(b.from);
  const [bx, by] = view.toScreen(b.to);
  ctx.save();
  ctx.strokeStyle = colour;
  ctx.lineWidth = 3;
  ctx.setLineDash(dash);
  if (isDrawable(b)) {
    const len = Math.hypot(bx - ax, by - ay);
    const w = b.width * view.scale / 2 + pad;
    ctx.translate((ax + bx) / 2, (ay + by) / 2);
    ctx.rotate(Math.atan2(by - ay, bx - ax));
    ctx.strokeRect(-len / 2 - pad, -w, len + 2 * pad, 2 * w);
  } else {
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(bx, by);
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(ax, ay, 6, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.restore();
}

/**
 * @param {{ ctx: CanvasRenderingContext2D, width: number, height: number }} size
 * @param {ReturnType<typeof import('/studio/editor-view.js').createView>} view
 * @param {unknown} doc  any JSON value: what can be drawn of it is
 * @param {{ selected: number, bad: number, handles: boolean }} marks  bone indices (-1: none); handles: the draggable ends
 */
export function drawEditor({ ctx, width: W, height: H }, view, doc, { selected, bad, handles }) {
  const t = poseOf(doc);
  drawFrame(ctx, { trajectory: t, frame: 0, cameraX: view.left + W / 2 / view.scale, scale: view.scale, groundY: view.groundY, width: W, height: H }, STYLE);
  const bones = isEditable(doc) ? /** @type {any} */ (doc).bones : [];
  if (selected >= 0 && hasEnds(bones[selected])) outline(ctx, view, bones[selected], SELECTED);
  if (bad >= 0 && hasEnds(bones[bad])) outline(ctx, view, bones[bad], BAD, { dash: [6, 4], pad: 6 });
  if (handles) {
    ctx.fillStyle = '#1f3556';
    for (const [, , q] of ends(doc)) { const [x, y] = view.toScreen(q); ctx.fillRect(x - 3, y - 3, 6, 6); }
  }
  // the goal line's label, pointing to it when it is off the canvas
  const g = goalOf(doc);
  if (Number.isFinite(g)) {
    const gx = view.toScreen([t.goalX, 0])[0];
    ctx.fillStyle = '#1e7a34';
    ctx.font = `bold ${STYLE.textSize}px ${STYLE.font}`;
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    const label = gx > W ? `goal ${g} m →` : gx < 0 ? `← goal ${g} m` : `goal ${g} m (drag)`;
    ctx.fillText(label, Math.max(4, Math.min(gx + 5, W - ctx.measureText(label).width - 4)), 6);
  }
}
