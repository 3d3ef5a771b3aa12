// Elite replays to image files: a PNG sequence and/or an animated GIF, drawn
// frame by frame with the shared drawing code (lib/render/draw.js) on a
// node-canvas canvas. Frames are streamed: one canvas is reused, and only
// the encoded GIF bytes (not the frames) are kept until the file is written.
import { mkdirSync, writeFileSync, renameSync, rmSync, readdirSync } from 'node:fs';
import { join, dirname } from 'node:path';
import * as gifenc from 'gifenc';
import { loadCanvas } from './canvas.js';
import { drawFrame } from '../render/draw.js';
import { planFrames, createCamera } from '../render/view.js';
import { DEFAULT_STYLE } from '../render/style.js';
import { replayElite, assertReplayMatches } from '../replay.js';
import { ConfigError } from '../errors.js';
import { refuseUnknown } from '../options.js';
import { writeFileAtomic } from './files.js';

// gifenc ships CommonJS (which Node imports as a default export) and an ESM
// build (which bundlers and vitest pick, with named exports): take either.
const { GIFEncoder } = gifenc.GIFEncoder ? gifenc : gifenc.default;

/** @type {Readonly<{ width: number, height: number, fps: number, holdEnd: number }>} px, px, frames per simulated second, s */
export const RENDER_DEFAULTS = Object.freeze({ width: 640, height: 360, fps: 30, holdEnd: 1 });

/**
 * @typedef {object} Replay  what a renderer needs: a trajectory and its labels
 * @property {import('../trajectory.js').Trajectory} trajectory  recorded every step
 * @property {string} name
 * @property {number} [generation]
 * @property {import('../fitness/index.js').FitnessTerms} fitness  the replay's terms
 */

/**
 * Re-simulates an elite with every step recorded and checks that it scores
 * what its file says.
 * @param {unknown} doc  elite document (or what readEliteFile / parseEliteDocument returned)
 * @param {import('../physics-adapter.js').Engine} engine
 * @param {{ file?: string, allowMismatch?: boolean }} [options]
 * @returns {Replay}
 */
export function prepareReplay(doc, engine, { file, allowMismatch = false } = {}) {
  const r = replayElite(doc, engine, { file, recordEvery: 1 });
  if (!allowMismatch) assertReplayMatches(r, { file, doing: 'not rendering' });
  return { trajectory: r.result.trajectory, name: r.elite.model.name, generation: r.elite.generation, fitness: r.result.fitness };
}

function checkOptions(o) {
  refuseUnknown(o, ['width', 'height', 'fps', 'holdEnd', 'style']);
  for (const k of ['width', 'height', 'fps']) {
    if (!Number.isInteger(o[k]) || o[k] < 1 || o[k] > 8192) throw new ConfigError(`expected an integer in [1, 8192], found ${o[k]}`, { path: k });
  }
  if (!(o.holdEnd >= 0 && o.holdEnd <= 60)) throw new ConfigError(`expected seconds in [0, 60], found ${o.holdEnd}`, { path: 'holdEnd' });
}

/**
 * Draws every frame of a replay, in order, on one reused canvas.
 * @param {Replay} replay
 * @param {Partial<typeof RENDER_DEFAULTS> & { style?: Partial<import('../render/style.js').RenderStyle> }} [options]
 * @returns {AsyncGenerator<{ index: number, frameCount: number, canvas: import('./canvas.js').Canvas, ctx: any }>}  `ctx`: the canvas's CanvasRenderingContext2D
 */
export async function* renderFrames(replay, options = {}) {
  const o = { ...RENDER_DEFAULTS, ...options };
  checkOptions(o);
  const style = { ...DEFAULT_STYLE, ...options.style };
  const { createCanvas } = await loadCanvas();
  const t = replay.trajectory;
  const plan = planFrames(t, { width: o.width, height: o.height, fps: o.fps, holdEnd: o.holdEnd, style });
  const camera = createCamera(t.bodies.length, o.fps, style.cameraLag);
  const canvas = createCanvas(o.width, o.height);
  const ctx = canvas.getContext('2d');
  const head = t.bodies.length - 1;
  for (let i = 0; i < plan.frameCount; i++) {
    const frame = plan.recordedFrame(i);
    const base = frame * t.bodies.length * 3;
    const cameraX = camera.next(t.poses, base);
    const headX = t.poses[base + head * 3];
    const overlay = [
      `${replay.name}${replay.generation === undefined ? '' : `, generation ${replay.generation}`}`,
      `fitness ${replay.fitness.total.toFixed(1)}`,
      `t = ${(t.steps[frame] * t.timeStep).toFixed(2)} s`,
      `to goal ${Math.max(0, t.goalX - headX).toFixed(2)} m`,
    ];
    // node-canvas's context has the DOM's 2D API that drawFrame uses
    drawFrame(/** @type {any} */ (ctx), { trajectory: t, frame, cameraX, scale: plan.scale, groundY: plan.groundY, width: o.width, height: o.height, overlay }, style);
    yield { index: i, frameCount: plan.frameCount, canvas, ctx };
  }
}

/** File name of PNG frame i (0-based): frame-00001.png, sortable. */
export const pngFrameName = (i) => `frame-${String(i + 1).padStart(5, '0')}.png`;

/**
 * Writes frame-00001.png … into `outDir`. Frames go to a temporary folder
 * first and replace the old sequence only when all are written, so a failed
 * render never leaves a half sequence or removes an earlier one.
 * @param {Replay} replay
 * @param {string} outDir
 * @param {Parameters<typeof renderFrames>[1]} [options]
 * @returns {Promise<{ frames: number, files: string[] }>}
 */
export async function renderPngSequence(replay, outDir, options = {}) {
  mkdirSync(outDir, { recursive: true });
  const tmp = join(outDir, `.frames-${process.pid}.tmp`);
  rmSync(tmp, { recursive: true, force: true });
  mkdirSync(tmp);
  let frames = 0;
  try {
    for await (const { index, canvas } of renderFrames(replay, options)) {
      writeFileSync(join(tmp, pngFrameName(index)), canvas.toBuffer('image/png', { compressionLevel: 3 }));
      frames += 1;
    }
    for (const old of readdirSync(outDir)) if (/^frame-\d+\.png$/.test(old)) rmSync(join(outDir, old));
    for (let i = 0; i < frames; i++) renameSync(join(tmp, pngFrameName(i)), join(outDir, pngFrameName(i)));
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
  return { frames, files: Array.from({ length: frames }, (_, i) => join(outDir, pngFrameName(i))) };
}

/**
 * A fixed palette: the style's colours plus a ramp between each drawn colour
 * and the background, so anti-aliased edges quantise smoothly. Fixed (not
 * per-frame) so encoding is fast and colours do not flicker.
 * @param {import('../render/style.js').RenderStyle} style
 */
export function gifPalette(style) {
  const parse = (c) => {
    const m = /^#([0-9a-f]{6})$/i.exec(c);
    if (!m) return null;
    const n = parseInt(m[1], 16);
    return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
  };
  const keys = ['background', 'ground', 'groundLine', 'marks', 'startLine', 'goal', 'bone', 'boneOutline', 'joint', 'jointOutline', 'head', 'headContact', 'headOutline', 'text'];
  const colours = keys.map((k) => parse(style[k])).filter(Boolean);
  const bg = [parse(style.background) ?? [255, 255, 255], parse(style.ground) ?? [200, 200, 200]];
  const palette = [];
  const seen = new Set();
  const add = (c) => { const k = c.join(','); if (!seen.has(k) && palette.length < 256) { seen.add(k); palette.push(c); } };
  colours.forEach(add);
  // Ramps: each colour blended towards the two large backgrounds, and
  // towards each other for edges between touching shapes.
  const blends = [0.2, 0.4, 0.6, 0.8];
  for (const c of colours) for (const b of [...bg, ...colours]) for (const t of blends) {
    add(c.map((v, i) => Math.round(v + (b[i] - v) * t)));
  }
  // the overlay box: white blended over the background
  add([255, 255, 255]);
  for (let g = 0; g < 256 && palette.length < 256; g += 17) add([g, g, g]);
  return palette;
}

/**
 * Maps RGBA pixels to the nearest palette entry, through a cache keyed by
 * the pixel's RGB565 value. This does gifenc's applyPalette job at about a
 * sixth of its cost (measured: 3.3 ms → 0.5 ms a 640×360 frame), which is
 * most of the difference between a 600-frame GIF in 4.4 s and in 3 s.
 * @param {Uint8ClampedArray} rgba
 * @param {number[][]} palette
 * @param {Int16Array} cache  65,536 entries, -1 where not yet known; reused across frames
 * @param {Uint8Array} out
 */
export function quantize(rgba, palette, cache, out) {
  const px = new Uint32Array(rgba.buffer, rgba.byteOffset, rgba.length >> 2);
  for (let i = 0; i < px.length; i++) {
    const v = px[i]; // little-endian: A B G R
    const key = ((v & 0xf8) << 8) | ((v >> 5) & 0x7e0) | ((v >> 19) & 0x1f);
    let k = cache[key];
    if (k < 0) {
      const r = v & 0xff, g = (v >> 8) & 0xff, b = (v >> 16) & 0xff;
      let best = Infinity;
      for (let j = 0; j < palette.length; j++) {
        const c = palette[j];
        const d = (c[0] - r) ** 2 + (c[1] - g) ** 2 + (c[2] - b) ** 2;
        if (d < best) { best = d; k = j; }
      }
      cache[key] = k;
    }
    out[i] = k;
  }
  return out;
}

/**
 * Writes an animated GIF (looping) of a replay, atomically.
 * @param {Replay} replay
 * @param {string} file
 * @param {Parameters<typeof renderFrames>[1]} [options]
 * @returns {Promise<{ frames: number, bytes: number }>}
 */
export async function renderGif(replay, file, options = {}) {
  const style = { ...DEFAULT_STYLE, ...options.style };
  const colours = gifPalette(style).slice(0, 255);
  // One extra entry marks "unchanged since the last frame": those pixels are
  // written transparent over the previous frame, which LZW packs into long
  // runs (the background rarely changes). Quantising uses only the real
  // colours, so no drawn pixel can map to it.
  const clear = colours.length;
  const palette = [...colours, [255, 0, 255]];
  const gif = GIFEncoder();
  const fps = options.fps ?? RENDER_DEFAULTS.fps;
  const delay = Math.round(1000 / fps);
  let frames = 0;
  let previous = null;
  let index = null;
  const cache = new Int16Array(65536).fill(-1);
  for await (const { ctx, canvas } of renderFrames(replay, options)) {
    const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
    [previous, index] = [index, previous ?? new Uint8Array(canvas.width * canvas.height)];
    quantize(data, colours, cache, index);
    if (previous) {
      const delta = new Uint8Array(index.length);
      for (let i = 0; i < index.length; i++) delta[i] = index[i] === previous[i] ? clear : index[i];
      gif.writeFrame(delta, canvas.width, canvas.height, { delay, transparent: true, transparentIndex: clear, dispose: 1 });
    } else {
      gif.writeFrame(index, canvas.width, canvas.height, { palette, delay, repeat: 0, dispose: 1 });
    }
    frames += 1;
  }
  gif.finish();
  const bytes = gif.bytes();
  mkdirSync(dirname(file), { recursive: true });
  writeFileAtomic(file, bytes);
  return { frames, bytes: bytes.length };
}

