// A MAP-Elites run's archive as pictures: a heat map of the archive
// (archive.png) and a gallery GIF of a few elites far apart in the behaviour
// space (gallery.gif), drawn beside its archive.json (read by
// lib/node/documents/archive-file.js). They need node-canvas; without it they
// are skipped with a notice, never failing the run.
import { join } from 'node:path';
import { DEFAULT_STYLE } from '../../render/style.js';
import { loadCanvas, CanvasMissingError } from './canvas.js';
import { writeFileAtomic } from '../io/files.js';
import { readArchiveFile } from '../documents/archive-file.js';
import { prepareReplay, renderFrames, writeGifFile } from './render.js';
import { gifDelay, gifFrames } from './render-chunks.js';

/** @typedef {import('../../run/archive-document.js').ArchiveCell} Cell */

/**
 * Up to `count` cells far apart in the behaviour space: the best cell that
 * reaches the goal, then repeatedly the cell farthest (in grid units) from
 * those chosen. Cells that reach the goal come before any that do not.
 * @param {Cell[]} cells  archive.json cells
 * @param {number} count
 */
export function diverseCells(cells, count) {
  /** @param {Cell} c */
  const score = (c) => c.elite.fitness.total;
  /** @type {Cell[]} */
  const chosen = [];
  for (const pool of [cells.filter((c) => c.elite.goalReached), cells.filter((c) => !c.elite.goalReached)]) {
    const left = [...pool];
    while (chosen.length < count && left.length) {
      let pick = 0;
      let far = -1;
      left.forEach((c, k) => {
        const d = chosen.length ? Math.min(...chosen.map((o) => Math.hypot(...c.bin.map((b, i) => b - o.bin[i])))) : score(c);
        if (d > far || (d === far && score(c) > score(left[pick]))) { far = d; pick = k; }
      });
      chosen.push(left.splice(pick, 1)[0]);
    }
  }
  return chosen;
}

// A perceptual ramp (viridis' end points and three between) for scores.
const RAMP = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
/** @param {number} t  0 … 1 */
const ramp = (t) => {
  const x = Math.min(1, Math.max(0, t)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(x));
  const f = x - i;
  const c = RAMP[i].map((v, k) => Math.round(v + (RAMP[i + 1][k] - v) * f));
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
};

/**
 * The heat map: one square per cell of the first two descriptor dimensions
 * (a higher-dimensional archive shows the best over the others), coloured by
 * score, with a ring on cells whose elite reaches the goal.
 * @param {import('../../run/archive-document.js').ArchiveDocument} doc  archive.json, checked
 * @param {string} file
 * @param {{ width?: number, height?: number }} [size]
 */
export async function renderArchiveHeatmap(doc, file, { width = 640, height = 520 } = {}) {
  const { createCanvas } = await loadCanvas();
  const { names, ranges, bins } = doc.descriptor;
  const nx = bins[0];
  const ny = bins.length > 1 ? bins[1] : 1;
  const grid = new Map();
  for (const c of doc.cells) {
    const key = `${c.bin[0]},${bins.length > 1 ? c.bin[1] : 0}`;
    if (!grid.has(key) || grid.get(key).elite.fitness.total < c.elite.fitness.total) grid.set(key, c);
  }
  const scores = doc.cells.map(/** @param {Cell} c */ (c) => c.elite.fitness.total);
  const lo = Math.min(...scores);
  const hi = Math.max(...scores);
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  const style = DEFAULT_STYLE;
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  const left = 70, right = 90, top = 46, bottom = 56;
  const cw = (width - left - right) / nx;
  const ch = (height - top - bottom) / ny;
  ctx.fillStyle = style.text;
  ctx.font = `15px ${style.font}`;
  ctx.textAlign = 'left';
  ctx.fillText(`MAP-Elites archive: ${doc.cells.length} of ${bins.reduce(/** @param {number} a @param {number} b */ (a, b) => a * b, 1)} cells (${(doc.coverage * 100).toFixed(0)} %), `
    + `${doc.cells.filter(/** @param {Cell} c */ (c) => c.elite.goalReached).length} reach the goal`, left, 20);
  ctx.font = `12px ${style.font}`;
  ctx.fillText(`QD-score ${doc.qdScore.toExponential(3)}, after ${doc.evaluations} evaluations`, left, 37);
  for (let i = 0; i < nx; i++) {
    for (let j = 0; j < ny; j++) {
      const x = left + i * cw;
      const y = top + (ny - 1 - j) * ch;
      const c = grid.get(`${i},${j}`);
      ctx.fillStyle = c ? ramp(hi > lo ? (c.elite.fitness.total - lo) / (hi - lo) : 1) : '#e6e9ee';
      ctx.fillRect(x + 1, y + 1, cw - 2, ch - 2);
      if (c?.elite.goalReached) {
        ctx.strokeStyle = '#ffffff';
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(x + cw / 2, y + ch / 2, Math.max(2, Math.min(cw, ch) * 0.22), 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
  }
  /** @param {number} v */
  const fmt = (v) => String(+v.toFixed(3));
  ctx.fillStyle = style.text;
  ctx.textAlign = 'center';
  ctx.fillText(fmt(ranges[0][0]), left, height - bottom + 16);
  ctx.fillText(fmt(ranges[0][1]), width - right, height - bottom + 16);
  ctx.fillText(names[0], left + (width - left - right) / 2, height - bottom + 34);
  if (bins.length > 1) {
    ctx.textAlign = 'right';
    ctx.fillText(fmt(ranges[1][0]), left - 6, height - bottom);
    ctx.fillText(fmt(ranges[1][1]), left - 6, top + 10);
    ctx.save();
    ctx.translate(18, top + (height - top - bottom) / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.fillText(names[1], 0, 0);
    ctx.restore();
  }
  // colour bar
  const bx = width - right + 24;
  const bh = height - top - bottom;
  for (let k = 0; k < bh; k++) { ctx.fillStyle = ramp(1 - k / bh); ctx.fillRect(bx, top + k, 16, 1); }
  ctx.fillStyle = style.text;
  ctx.textAlign = 'left';
  ctx.font = `10px ${style.font}`;
  ctx.fillText(hi.toFixed(0), bx - 2, top - 4);
  ctx.fillText(lo.toFixed(0), bx - 2, top + bh + 12);
  ctx.fillText('fitness', bx - 4, top + bh + 26);
  ctx.fillText('○ goal', bx - 4, top + bh + 40);
  writeFileAtomic(file, canvas.toBuffer('image/png'));
}

/**
 * The gallery: up to four diverse elites replayed side by side, each in its
 * own panel and camera, labelled with its cell's descriptor.
 * @param {import('../../run/archive-document.js').ArchiveDocument} doc  archive.json, checked
 * @param {import('../../simulation/physics-adapter.js').Engine} engine
 * @param {string} file
 * @param {{ count?: number, panelWidth?: number, panelHeight?: number, fps?: number }} [options]
 */
export async function renderGallery(doc, engine, file, { count = 4, panelWidth = 320, panelHeight = 180, fps = 12 } = {}) {
  const { createCanvas } = await loadCanvas();
  const cells = diverseCells(doc.cells, count);
  if (!cells.length) return { frames: 0, cells: [] };
  const cols = cells.length > 1 ? 2 : 1;
  const rows = Math.ceil(cells.length / cols);
  const width = cols * panelWidth;
  const height = rows * panelHeight;
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  const style = DEFAULT_STYLE;
  const panels = cells.map((c) => ({
    cell: c,
    frames: renderFrames(prepareReplay(c.elite, engine), { width: panelWidth, height: panelHeight, fps, holdEnd: 1 }),
    canvas: /** @type {import('../render/canvas.js').Canvas | null} */ (null),
    done: false,
  }));
  const gif = gifFrames(style);
  let frames = 0;
  for (;;) {
    let any = false;
    for (const p of panels) {
      if (p.done) continue;
      const r = await p.frames.next();
      if (r.done) p.done = true;
      else if (r.value) { p.canvas = r.value.canvas; any = true; }
    }
    if (!any) break;
    ctx.fillStyle = style.background;
    ctx.fillRect(0, 0, width, height);
    panels.forEach((p, k) => {
      const x = (k % cols) * panelWidth;
      const y = Math.floor(k / cols) * panelHeight;
      if (p.canvas) ctx.drawImage(p.canvas, x, y);
      const label = doc.descriptor.names.map(/** @param {string} name @param {number} i */ (name, i) => `${name} ${p.cell.descriptor[i].toFixed(2)}`).join(', ');
      ctx.fillStyle = style.overlay;
      ctx.fillRect(x, y + panelHeight - 18, panelWidth, 18);
      ctx.fillStyle = style.text;
      ctx.font = `11px ${style.font}`;
      ctx.textAlign = 'left';
      ctx.fillText(`cell ${p.cell.index}: ${label}`, x + 6, y + panelHeight - 5);
      ctx.strokeStyle = style.boneOutline;
      ctx.lineWidth = 1;
      ctx.strokeRect(x + 0.5, y + 0.5, panelWidth - 1, panelHeight - 1);
    });
    const { data } = ctx.getImageData(0, 0, width, height);
    gif.add(data, width, height, frames, gifDelay(frames, 1 / fps));
    frames += 1;
  }
  writeGifFile(file, [gif.bytes()]);
  return { frames, cells: cells.map((c) => c.index) };
}

/**
 * Draws archive.png and gallery.gif next to archive.json. Without
 * node-canvas, says so through `onNotice` and draws nothing.
 * @param {{ archiveFile: string, engine: import('../../simulation/physics-adapter.js').Engine, outDir: string, onNotice?: (m: string) => void }} where
 * @returns {Promise<string[]>}  the files written
 */
export async function writeArchiveMedia({ archiveFile, engine, outDir, onNotice }) {
  try {
    await loadCanvas();
  } catch (e) {
    if (!(e instanceof CanvasMissingError)) throw e;
    onNotice?.(`skipped archive.png and gallery.gif: ${e.message}`);
    return [];
  }
  const doc = readArchiveFile(archiveFile);
  if (!doc.cells.length) {
    onNotice?.('the archive is empty: no archive.png or gallery.gif');
    return [];
  }
  const png = join(outDir, 'archive.png');
  const gif = join(outDir, 'gallery.gif');
  await renderArchiveHeatmap(doc, png);
  await renderGallery(doc, engine, gif);
  return [png, gif];
}
