// Draws one frame of a creature on any 2D canvas context: node-canvas's for
// PNG and GIF files, a browser's for the studio. Pure drawing: it is given
// poses and numbers, never touches physics.
import { heightAt } from '../terrain/geometry.js';
import { drawFootfalls } from './footfalls.js';
import { cos, sin } from '../math/index.js';

/**
 * @typedef {object} FrameState
 * @property {import('../simulation/trajectory.js').Trajectory} trajectory
 * @property {number} frame        index of the recorded pose to draw
 * @property {number} cameraX      world x at the image's centre
 * @property {number} scale        pixels per metre
 * @property {number} groundY      pixel row of the ground line (of world height cameraY)
 * @property {number} [cameraY]    world height drawn at groundY (0: the flat ground's line)
 * @property {number} width
 * @property {number} height
 * @property {string[]} [overlay]  lines of text, top left
 * @property {{ origin: number, spacing: number }} [marks]  ground marks at origin + k × spacing, m, unlabelled
 *   (default: every metre from the start, labelled every five); a loop's marks repeat with its progress
 * @property {boolean} [lines]  draw the start and goal lines (true)
 * @property {import('./footfalls.js').FootfallDiagram | null} [footfalls]  draw this footfall diagram in the ground
 *   below the creature, its cursor at this frame
 */

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {FrameState} f
 * @param {import('./style.js').RenderStyle} style
 */
export function drawFrame(ctx, f, style) {
  const { trajectory: t, frame, cameraX, scale, groundY, width, height } = f;
  const sx = (/** @type {number} */ x) => width / 2 + (x - cameraX) * scale;
  const cameraY = f.cameraY ?? 0;
  const sy = (/** @type {number} */ y) => groundY - (y - cameraY) * scale;
  const worldLeft = cameraX - width / 2 / scale;
  const worldRight = cameraX + width / 2 / scale;

  ctx.save();
  if (style.scenery === false) {
    // a sprite: the creature alone, on whatever the background colour is
    ctx.clearRect(0, 0, width, height);
    ctx.fillStyle = style.background;
    ctx.fillRect(0, 0, width, height);
  } else {
    drawScenery(ctx, f, style, sx, sy, worldLeft, worldRight);
  }

  const n = t.bodies.length;
  const base = frame * n * 3;
  const p = t.poses;
  // bones: the far limbs of mirrored pairs first, darker, behind the body
  ctx.lineWidth = Math.max(1, scale * 0.012);
  for (const far of [true, false]) {
    for (let b = 0; b < n; b++) {
      const body = t.bodies[b];
      if (body.kind !== 'box' || (body.side === 'far') !== far) continue;
      const x = p[base + b * 3];
      const y = p[base + b * 3 + 1];
      const a = p[base + b * 3 + 2];
      ctx.save();
      ctx.translate(sx(x), sy(y));
      ctx.rotate(-a);
      ctx.fillStyle = far ? style.boneFar ?? style.bone : style.bone;
      ctx.strokeStyle = style.boneOutline;
      const w = body.halfLength * scale;
      const h = body.halfWidth * scale;
      ctx.fillRect(-w, -h, 2 * w, 2 * h);
      ctx.strokeRect(-w, -h, 2 * w, 2 * h);
      ctx.restore();
    }
  }
  // joints, at each child bone's `from` end
  const jr = Math.max(2, scale * 0.03);
  ctx.fillStyle = style.joint;
  ctx.strokeStyle = style.jointOutline;
  for (let b = 0; b < n; b++) {
    const body = t.bodies[b];
    if (body.kind !== 'box' || body.parent < 0) continue;
    const a = p[base + b * 3 + 2];
    const jx = p[base + b * 3] - cos(a) * body.halfLength;
    const jy = p[base + b * 3 + 1] - sin(a) * body.halfLength;
    ctx.beginPath();
    ctx.arc(sx(jx), sy(jy), jr, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  // the head, red while it touches the ground
  for (let b = 0; b < n; b++) {
    const body = t.bodies[b];
    if (body.kind !== 'circle') continue;
    ctx.fillStyle = t.headContact[frame] ? style.headContact : style.head;
    ctx.strokeStyle = style.headOutline;
    ctx.beginPath();
    ctx.arc(sx(p[base + b * 3]), sy(p[base + b * 3 + 1]), body.radius * scale, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }

  if (f.footfalls && style.scenery !== false) {
    const pad = 4;
    const top = Math.min(height - pad, groundY + Math.max(14, (height - groundY) * 0.35));
    const rows = Math.min(height - pad - top, f.footfalls.feet.length * 12);
    drawFootfalls(ctx, f.footfalls, frame, { x: pad, y: top, width: width - 2 * pad, height: rows }, style, { labels: style.labels });
  }

  if (style.labels && f.overlay?.length) {
    const size = style.textSize ? Math.round(style.textSize * 1.15) : Math.max(10, Math.round(height / 26));
    ctx.font = `${size}px ${style.font}`;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    const pad = Math.round(size * 0.5);
    const boxW = Math.max(...f.overlay.map((l) => ctx.measureText(l).width)) + 2 * pad;
    const boxH = f.overlay.length * size * 1.25 + 2 * pad - size * 0.25;
    ctx.fillStyle = style.overlay;
    ctx.fillRect(pad, pad, boxW, boxH);
    ctx.fillStyle = style.text;
    f.overlay.forEach((line, i) => ctx.fillText(line, 2 * pad, 2 * pad + i * size * 1.25));
  }
  ctx.restore();
}

/**
 * Sky, ground, distance marks, start and goal lines.
 * @param {CanvasRenderingContext2D} ctx
 * @param {FrameState} f
 * @param {import('./style.js').RenderStyle} style
 * @param {(x: number) => number} sx
 * @param {(y: number) => number} sy
 * @param {number} worldLeft
 * @param {number} worldRight
 */
function drawScenery(ctx, f, style, sx, sy, worldLeft, worldRight) {
  const { trajectory: t, groundY, width, height } = f;
  ctx.fillStyle = style.background;
  ctx.fillRect(0, 0, width, height);

  /** @type {(x: number) => number} the ground's pixel row at world x */
  let groundAt = () => groundY;
  if (t.terrain) groundAt = drawTerrain(ctx, t.terrain, { sx, sy, worldLeft, worldRight, height }, style);
  else {
    // ground and a mark every metre, a longer one every five
    ctx.fillStyle = style.ground;
    ctx.fillRect(0, groundY, width, height - groundY);
  }
  ctx.strokeStyle = style.marks;
  ctx.fillStyle = style.marks;
  ctx.lineWidth = 1;
  // Text scales with the image unless the style fixes it: a page shows a
  // small canvas at its own size, where height-scaled text would be too small to read.
  ctx.font = `${style.textSize ?? Math.max(9, Math.round(height / 32))}px ${style.font}`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  const origin = f.marks ? f.marks.origin : t.startX;
  const spacing = f.marks ? f.marks.spacing : 1;
  for (let m = Math.ceil((worldLeft - origin) / spacing); m <= (worldRight - origin) / spacing; m++) {
    const x = Math.round(sx(origin + m * spacing)) + 0.5;
    const gy = groundAt(origin + m * spacing);
    const long = !f.marks && m % 5 === 0;
    ctx.beginPath();
    ctx.moveTo(x, gy);
    ctx.lineTo(x, gy + (long ? 10 : 5));
    ctx.stroke();
    if (long && style.labels) {
      // kept inside the image: a label centred on a mark at the edge was cut in half
      const label = `${m} m`;
      const half = ctx.measureText(label).width / 2 + 3;
      ctx.fillText(label, Math.min(Math.max(x, half), width - half), gy + 12);
    }
  }
  if (!t.terrain) {
    ctx.strokeStyle = style.groundLine;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(0, groundY);
    ctx.lineTo(width, groundY);
    ctx.stroke();
  }

  // start (faint) and goal (green) lines
  if (f.lines === false) return;
  for (const [x, colour, w] of /** @type {[number, string, number][]} */ ([[t.startX, style.startLine, 1.5], [t.goalX, style.goal, 3]])) {
    ctx.strokeStyle = colour;
    ctx.lineWidth = w;
    ctx.beginPath();
    ctx.moveTo(sx(x), 0);
    ctx.lineTo(sx(x), groundAt(x));
    ctx.stroke();
  }
}

/**
 * Draws a recorded terrain: the ground filled below its line, then each
 * obstacle. Only the points in view (and one either side) are drawn.
 * @param {CanvasRenderingContext2D} ctx
 * @param {{ ground: ArrayLike<number>, obstacles: ArrayLike<number>[] }} terrain
 * @param {{ sx: (x: number) => number, sy: (y: number) => number, worldLeft: number, worldRight: number, height: number }} view
 * @param {import('./style.js').RenderStyle} style
 * @returns {(x: number) => number}  the ground's pixel row at world x
 */
function drawTerrain(ctx, terrain, { sx, sy, worldLeft, worldRight, height }, style) {
  const g = terrain.ground;
  const n = g.length >> 1;
  let first = 0;
  while (first + 1 < n && g[2 * (first + 1)] < worldLeft) first += 1;
  let last = n - 1;
  while (last - 1 > first && g[2 * (last - 1)] > worldRight) last -= 1;
  const line = () => {
    ctx.beginPath();
    ctx.moveTo(sx(g[2 * first]), sy(g[2 * first + 1]));
    for (let i = first + 1; i <= last; i++) ctx.lineTo(sx(g[2 * i]), sy(g[2 * i + 1]));
  };
  ctx.fillStyle = style.ground;
  line();
  ctx.lineTo(sx(g[2 * last]), height + 1);
  ctx.lineTo(sx(g[2 * first]), height + 1);
  ctx.closePath();
  ctx.fill();
  ctx.strokeStyle = style.groundLine;
  ctx.lineWidth = 2;
  line();
  ctx.stroke();
  for (const o of terrain.obstacles) {
    if (o[o.length - 2] < worldLeft || o[0] > worldRight) continue;
    ctx.fillStyle = style.obstacle ?? style.groundLine;
    ctx.beginPath();
    ctx.moveTo(sx(o[0]), sy(o[1]));
    for (let i = 2; i < o.length; i += 2) ctx.lineTo(sx(o[i]), sy(o[i + 1]));
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
  }
  return (x) => sy(heightAt(g, x));
}
