// @ts-check
// Draws the editor's canvas: the creature with the renderer's own code
// (lib/render/draw.js, as the PNGs and GIFs are drawn), and on top of it what
// only an editor shows: the joints, the selected bone, the bone a message is
// about, the end points to drag, and the goal line's label.
import { drawFrame } from '../lib/render/draw.js';
import { DEFAULT_STYLE } from '../lib/render/style.js';
import { isEditable, isDrawable, hasEnds, ends, poseOf, goalOf, groundPoints } from './skeleton-doc.js';
import { jointsOf } from './bone-edits.js';
import { validateSkeleton, terrainFor, withTerrain, hasSeed, isFlat, isUserGround } from '../lib/core-internals.js';

/** @typedef {ReturnType<typeof import('./editor-view.js').createView>} View */

/**
 * The ground of a skeleton document's world.terrain, if it is a valid skeleton on terrain; null: draw the plane y = 0.
 * With `choice` (the run form's terrain), the ground the run will put it on, laid out as the server lays it (withTerrain).
 * @param {unknown} doc
 * @param {{ kind: string, seed: number } | null} choice
 * @returns {import('../lib/simulation/trajectory.js').Trajectory['terrain']}
 */
function groundOf(doc, choice) {
  if (choice) {
    try {
      const model = withTerrain(validateSkeleton(doc), { kind: choice.kind, seed: hasSeed(choice.kind) ? choice.seed : undefined });
      const t = terrainFor(model);
      return t && { kind: t.kind, seed: t.seed, ground: t.ground, obstacles: t.obstacles };
    } catch {
      // not a skeleton yet, or a seed the form will refuse: the drawing's own ground, and the messages say why
    }
  }
  const kind = /** @type {any} */ (doc)?.world?.terrain?.kind;
  if (isFlat(kind)) return null;
  // the user's own ground is drawn from its points as they are, valid or not, so that a
  // point dragged into a bone shows where it is (the message says what is wrong)
  const pts = groundPoints(doc);
  if (isUserGround(kind)) {
    if (pts.length < 2) return null;
    const ground = Float64Array.of(-1e4, pts[0][1], ...pts.flat(), 1e4, pts[pts.length - 1][1]);
    return { kind, seed: null, ground, obstacles: [] };
  }
  try {
    const t = terrainFor(validateSkeleton(doc));
    return t && { kind: t.kind, seed: t.seed, ground: t.ground, obstacles: t.obstacles };
  } catch {
    return null; // the validation message says what is wrong
  }
}

/** Text on the canvas, CSS px: legible at every canvas size. */
export const STYLE = Object.freeze({ ...DEFAULT_STYLE, labels: true, textSize: 12 });
const SELECTED = '#b7791f';
const BAD = '#c62828';

const JOINT = '#1f3556';

/**
 * Each joint as a ring at its pivot, so that where a limb turns is seen and
 * not guessed from overlapping boxes; the selected bone's own joint larger,
 * in the selection's colour.
 * @param {CanvasRenderingContext2D} ctx
 * @param {View} view
 * @param {import('./skeleton-doc.js').EditableDoc} doc
 * @param {number} selected  a bone's index, or -1
 */
function joints(ctx, view, doc, selected) {
  ctx.save();
  for (const [child, , q] of jointsOf(doc)) {
    const [x, y] = view.toScreen(q);
    const mine = child === selected;
    ctx.beginPath();
    ctx.arc(x, y, mine ? 6 : 4.5, 0, 2 * Math.PI);
    ctx.fillStyle = '#ffffff';
    ctx.fill();
    ctx.lineWidth = mine ? 2.5 : 1.5;
    ctx.strokeStyle = mine ? SELECTED : JOINT;
    ctx.stroke();
  }
  ctx.restore();
}

/**
 * Outlines a bone on top of everything (a short one may be under its head); a bone with no box, where it would be.
 * @param {CanvasRenderingContext2D} ctx
 * @param {View} view
 * @param {{ from: number[], to: number[] }} b
 * @param {string} colour
 * @param {{ dash?: number[], pad?: number }} [look]  pad: px around the bone's box
 */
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
 * @param {ReturnType<typeof import('./editor-view.js').createView>} view
 * @param {unknown} doc  any JSON value: what can be drawn of it is
 * @param {{ selected: number, bad: number, handles: boolean, ground?: { kind: string, seed: number } | null }} marks  bone indices
 *   (-1: none); handles: the draggable ends; ground: the terrain the run form asks for (null: the drawing's own)
 */
export function drawEditor({ ctx, width: W, height: H }, view, doc, { selected, bad, handles, ground = null }) {
  const t = { ...poseOf(doc), terrain: groundOf(doc, ground) };
  drawFrame(ctx, { trajectory: t, frame: 0, cameraX: view.left + W / 2 / view.scale, scale: view.scale, groundY: view.groundY, width: W, height: H }, STYLE);
  const bones = isEditable(doc) ? doc.bones : [];
  if (isEditable(doc)) joints(ctx, view, doc, selected);
  if (selected >= 0 && hasEnds(bones[selected])) outline(ctx, view, bones[selected], SELECTED);
  if (bad >= 0 && hasEnds(bones[bad])) outline(ctx, view, bones[bad], BAD, { dash: [6, 4], pad: 6 });
  if (handles) {
    ctx.fillStyle = '#1f3556';
    for (const [, , q] of ends(doc)) { const [x, y] = view.toScreen(q); ctx.fillRect(x - 3, y - 3, 6, 6); }
    // the points of a polyline ground, as rings: they drag like ends
    ctx.strokeStyle = '#5a4a35';
    ctx.lineWidth = 2;
    for (const q of groundPoints(doc)) { const [x, y] = view.toScreen(q); ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI); ctx.stroke(); }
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
