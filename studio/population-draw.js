// @ts-check
// Draws a generation on one ground: the scenery and the leader through the
// renderer every other picture uses (lib/render/draw.js), the rest of the
// generation as faint ghosts behind it, the run's best so far as an amber
// ghost, and a label over the leader and the best. Pure drawing: it is given
// poses and numbers.
import { drawFrame } from '../lib/render/draw.js';

/** @typedef {import('../lib/simulation/trajectory.js').Trajectory} Trajectory */
const GHOST = { alpha: 0.22, bone: '#5b6b80', far: '#3c4a5c', outline: '#33404f', head: '#c9a24a' };
const BEST = { alpha: 0.7, bone: '#e0a100', far: '#a87400', outline: '#7a4d00', head: '#f0b429' };

/**
 * One creature's bones and head, in one colour (a ghost).
 * @param {CanvasRenderingContext2D} ctx
 * @param {Trajectory} t  its trajectory
 * @param {number} frame
 * @param {(x: number) => number} sx
 * @param {(y: number) => number} sy
 * @param {number} scale
 * @param {{ alpha: number, bone: string, far: string, outline: string, head: string, width?: number }} look  far: the far limb of a mirrored pair; width: the outline's
 */
function drawGhost(ctx, t, frame, sx, sy, scale, look) {
  const n = t.bodies.length;
  const base = frame * n * 3;
  const p = t.poses;
  ctx.globalAlpha = look.alpha;
  ctx.strokeStyle = look.outline;
  ctx.lineWidth = look.width ?? 1;
  // the far limbs of mirrored pairs first, darker, behind the body
  const order = [...t.bodies.keys()].sort((a, b) => Number(t.bodies[b].side === 'far') - Number(t.bodies[a].side === 'far'));
  for (const b of order) {
    const body = t.bodies[b];
    ctx.fillStyle = body.side === 'far' ? look.far : look.bone;
    if (body.kind === 'box') {
      ctx.save();
      ctx.translate(sx(p[base + b * 3]), sy(p[base + b * 3 + 1]));
      ctx.rotate(-p[base + b * 3 + 2]);
      const w = (body.halfLength ?? 0) * scale;
      const h = (body.halfWidth ?? 0) * scale;
      ctx.fillRect(-w, -h, 2 * w, 2 * h);
      ctx.strokeRect(-w, -h, 2 * w, 2 * h);
      ctx.restore();
    } else {
      ctx.fillStyle = look.head;
      ctx.beginPath();
      ctx.arc(sx(p[base + b * 3]), sy(p[base + b * 3 + 1]), (body.radius ?? 0) * scale, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
  }
  ctx.globalAlpha = 1;
}

/**
 * A label on a white box, centred over a point; kept inside the canvas.
 * @param {CanvasRenderingContext2D} ctx
 * @param {string} text
 * @param {number} x  canvas px
 * @param {number} y  canvas px
 * @param {number} width  the canvas's, px
 * @param {string} colour
 */
function label(ctx, text, x, y, width, colour) {
  ctx.font = '12px sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  const w = ctx.measureText(text).width + 8;
  const cx = Math.min(width - w / 2 - 2, Math.max(w / 2 + 2, x));
  const top = Math.max(2, y - 18);
  ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
  ctx.fillRect(cx - w / 2, top, w, 16);
  ctx.strokeStyle = colour;
  ctx.strokeRect(cx - w / 2 + 0.5, top + 0.5, w - 1, 15);
  ctx.fillStyle = colour;
  ctx.fillText(text, cx, top + 15);
}

/**
 * The head's highest point on screen in frame `frame`.
 * @param {Trajectory} t
 * @param {number} frame
 * @param {(x: number) => number} sx
 * @param {(y: number) => number} sy
 * @param {number} scale  px/m
 */
function headTop(t, frame, sx, sy, scale) {
  const n = t.bodies.length;
  const h = (frame * n + n - 1) * 3;
  return [sx(t.poses[h]), sy(t.poses[h + 1]) - (t.bodies[n - 1].radius ?? 0) * scale];
}

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {{ ghosts: { trajectory: Trajectory, frame: number }[], leader: { trajectory: Trajectory, frame: number, label: string },
 *   best: { trajectory: Trajectory, frame: number, label: string, isLeader?: boolean } | null, cameraX: number, cameraY: number, scale: number,
 *   groundY: number, width: number, height: number, overlay: string[] }} f
 * @param {import('../lib/render/style.js').RenderStyle} style
 */
export function drawPopulation(ctx, f, style) {
  const { cameraX, cameraY, scale, groundY, width, height } = f;
  const sx = (/** @type {number} */ x) => width / 2 + (x - cameraX) * scale;
  const sy = (/** @type {number} */ y) => groundY - (y - cameraY) * scale;
  // the scenery (ground, marks, start and goal lines), with the leader as every picture draws a creature
  drawFrame(ctx, { trajectory: f.leader.trajectory, frame: f.leader.frame, cameraX, cameraY, scale, groundY, width, height }, style);
  ctx.save();
  for (const g of f.ghosts) drawGhost(ctx, g.trajectory, g.frame, sx, sy, scale, GHOST);
  if (f.best && !f.best.isLeader) drawGhost(ctx, f.best.trajectory, f.best.frame, sx, sy, scale, BEST);
  // the leader again, over the ghosts: the one creature drawn solid; outlined in amber when it is the
  // best so far itself (an improvement: the same genome, the same moves, which would hide the amber ghost)
  const outline = f.best?.isLeader ? BEST.bone : style.boneOutline;
  drawGhost(ctx, f.leader.trajectory, f.leader.frame, sx, sy, scale, { alpha: 1, bone: style.bone, far: style.boneFar ?? style.bone, outline, head: style.head, width: f.best?.isLeader ? 3 : 1 });
  const [lx, ly] = headTop(f.leader.trajectory, f.leader.frame, sx, sy, scale);
  if (f.best) {
    const [bx, by] = headTop(f.best.trajectory, f.best.frame, sx, sy, scale);
    // one above the other when they would overlap
    const close = Math.abs(bx - lx) < 110 && Math.abs(by - ly) < 20;
    label(ctx, f.best.label, bx, close ? Math.min(by, ly) - 20 : by, width, '#7a4d00');
  }
  label(ctx, f.leader.label, lx, ly, width, '#1f3556');
  overlay(ctx, f.overlay, style);
  ctx.restore();
}

/**
 * Lines of text top left, on the renderer's overlay colour.
 * @param {CanvasRenderingContext2D} ctx
 * @param {string[]} lines
 * @param {import('../lib/render/style.js').RenderStyle} style
 */
function overlay(ctx, lines, style) {
  if (!lines.length) return;
  const size = 13;
  ctx.font = `${size}px ${style.font}`;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  const pad = 6;
  const w = Math.max(...lines.map((l) => ctx.measureText(l).width)) + 2 * pad;
  ctx.fillStyle = style.overlay;
  ctx.fillRect(pad, pad, w, lines.length * size * 1.25 + 2 * pad - size * 0.25);
  ctx.fillStyle = style.text;
  lines.forEach((l, i) => ctx.fillText(l, 2 * pad, 2 * pad + i * size * 1.25));
}
