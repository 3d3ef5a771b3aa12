// Elite replays to image files: a PNG sequence and/or an animated GIF, drawn
// frame by frame with the shared drawing code (lib/render/draw.js) on a
// node-canvas canvas. Frames are streamed: one canvas is reused per thread,
// and only the encoded GIF bytes (not the frames) are kept until the file is
// written. Big renders share their frames out among threads
// (render-threads.js), with the same bytes as on one (render-chunks.js).
import { mkdirSync, renameSync, rmSync, readdirSync, writeFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { loadCanvas } from './canvas.js';
import { prepareReplay } from '../../run/render-replay.js';
import { ConfigError } from '../../support/errors.js';
import { refuseUnknown } from '../../support/options.js';
import { writeFileAtomic, ensureDirectory } from '../io/files.js';
import {
  RENDER_DEFAULTS, GIF_MAX_FPS, checkGifFps, pngFrameName, svgFrameName, framePlan, drawFrames, writePngFrames, encodeGifFrames, gifPalette, quantize, colourCache, GIF_HEAD, GIF_TRAILER,
} from './render-chunks.js';
import { renderThreads, frameChunks, renderChunks } from './render-threads.js';

export { prepareReplay, RENDER_DEFAULTS, GIF_MAX_FPS, pngFrameName, svgFrameName, gifPalette, quantize, colourCache };

/** @typedef {import('../../run/render-replay.js').Replay} Replay */

/** @param {typeof RENDER_DEFAULTS & DrawOptions} o  the defaults with the caller's options over them */
function checkOptions(o) {
  refuseUnknown(o, ['width', 'height', 'fps', 'holdEnd', 'style', 'loop', 'footfalls']);
  if (o.footfalls !== undefined && typeof o.footfalls !== 'boolean') throw new ConfigError(`expected true or false, found ${o.footfalls}`, { path: 'footfalls' });
  for (const k of /** @type {const} */ (['width', 'height', 'fps'])) {
    if (!Number.isInteger(o[k]) || o[k] < 1 || o[k] > 8192) throw new ConfigError(`expected an integer in [1, 8192], found ${o[k]}`, { path: k });
  }
  if (!(o.holdEnd >= 0 && o.holdEnd <= 60)) throw new ConfigError(`expected seconds in [0, 60], found ${o.holdEnd}`, { path: 'holdEnd' });
}

/**
 * Draws every frame of a replay, in order, on one reused canvas.
 * @param {Replay} replay
 * @param {DrawOptions} [options]
 * @returns {AsyncGenerator<{ index: number, frameCount: number, canvas: import('./canvas.js').Canvas, ctx: CanvasRenderingContext2D }, void, undefined>}  `ctx`: the canvas's 2D context
 */
export async function* renderFrames(replay, options = {}) {
  checkOptions({ ...RENDER_DEFAULTS, ...options });
  yield* drawFrames(await loadCanvas(), replay, options);
}

/**
 * @typedef {Partial<typeof RENDER_DEFAULTS> & { style?: Partial<import('../../render/style.js').RenderStyle>, loop?: import('../../gait/loop.js').GaitLoop, footfalls?: boolean }} DrawOptions
 *   loop: draw one pass of this gait loop (findGaitLoop) in place, instead of the whole replay; footfalls: draw
 *   the feet's footfall diagram in the ground under the creature (a creature with legs)
 */

/**
 * @typedef {DrawOptions & { threads?: number | 'auto' }} FileRenderOptions
 *   threads: how many threads draw ('auto', the default: one per core once the render is big enough
 *   to pay for starting a worker, else 1); the file is the same byte for byte on any number
 */

/**
 * The frame count, the threads and their chunks of a file render.
 * @param {Replay} replay
 * @param {FileRenderOptions} options
 */
function split(replay, options) {
  const { threads, ...drawing } = options;
  checkOptions({ ...RENDER_DEFAULTS, ...drawing });
  const { o, plan } = framePlan(replay, drawing);
  const n = renderThreads(threads, plan.frameCount, o.width, o.height);
  return { drawing, frames: plan.frameCount, threads: n, chunks: frameChunks(plan.frameCount, n) };
}

/**
 * Writes frame-00001.png … into `outDir`. Frames go to a temporary folder
 * first and replace the old sequence only when all are written, so a failed
 * render never leaves a half sequence or removes an earlier one.
 * @param {Replay} replay
 * @param {string} outDir
 * @param {FileRenderOptions} [options]
 * @returns {Promise<{ frames: number, files: string[] }>}
 */
export async function renderPngSequence(replay, outDir, options = {}) {
  const { drawing, frames, threads, chunks } = split(replay, options);
  const canvasLib = await loadCanvas();
  ensureDirectory(outDir);
  const tmp = join(outDir, `.frames-${process.pid}.tmp`);
  rmSync(tmp, { recursive: true, force: true });
  mkdirSync(tmp);
  try {
    await renderChunks({
      chunks, threads,
      here: (from, to) => writePngFrames(canvasLib, replay, drawing, tmp, from, to),
      task: { kind: 'png', replay, options: drawing, dir: tmp },
      fromWorker: () => null,
    });
    for (const old of readdirSync(outDir)) if (/^frame-\d+\.png$/.test(old)) rmSync(join(outDir, old));
    for (let i = 0; i < frames; i++) renameSync(join(tmp, pngFrameName(i)), join(outDir, pngFrameName(i)));
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
  return { frames, files: Array.from({ length: frames }, (_, i) => join(outDir, pngFrameName(i))) };
}

/**
 * cairo's SVG, made deterministic and pixel-sized: cairo numbers its surfaces
 * per process (the only part of the file that is not the drawing's), and
 * sizes the image in points, which a browser shows at 4/3 of the pixels drawn.
 * @param {Uint8Array} bytes
 */
function svgText(bytes) {
  return new TextDecoder().decode(bytes)
    .replace(/ id="surface\d+"/g, ' id="surface1"')
    .replace(/(<svg[^>]*? width=")([\d.]+)pt(" height=")([\d.]+)pt"/, '$1$2$3$4"');
}

/**
 * Writes frame-00001.svg … into `outDir`: vector frames (node-canvas's SVG
 * surface), crisp at any size. Like the PNG sequence, the frames replace an
 * earlier sequence only once all are written.
 * @param {Replay} replay
 * @param {string} outDir
 * @param {DrawOptions} [options]
 * @returns {Promise<{ frames: number, files: string[] }>}
 */
export async function renderSvgSequence(replay, outDir, options = {}) {
  checkOptions({ ...RENDER_DEFAULTS, ...options });
  const canvasLib = await loadCanvas();
  ensureDirectory(outDir);
  const tmp = join(outDir, `.svg-frames-${process.pid}.tmp`);
  rmSync(tmp, { recursive: true, force: true });
  mkdirSync(tmp);
  let frames = 0;
  try {
    for (const { index, canvas } of drawFrames(canvasLib, replay, { ...options, surface: 'svg' })) {
      writeFileSync(join(tmp, svgFrameName(index)), svgText(canvas.toBuffer()));
      frames += 1;
    }
    for (const old of readdirSync(outDir)) if (/^frame-\d+\.svg$/.test(old)) rmSync(join(outDir, old));
    for (let i = 0; i < frames; i++) renameSync(join(tmp, svgFrameName(i)), join(outDir, svgFrameName(i)));
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
  return { frames, files: Array.from({ length: frames }, (_, i) => join(outDir, svgFrameName(i))) };
}

/**
 * Writes an animated GIF (looping) of a replay, atomically.
 * @param {Replay} replay
 * @param {string} file
 * @param {FileRenderOptions} [options]
 * @returns {Promise<{ frames: number, bytes: number }>}
 */
export async function renderGif(replay, file, options = {}) {
  const { drawing, frames, threads, chunks } = split(replay, options);
  checkGifFps(drawing.fps ?? RENDER_DEFAULTS.fps);
  const canvasLib = await loadCanvas();
  const parts = await renderChunks({
    chunks, threads,
    here: (from, to) => encodeGifFrames(canvasLib, replay, drawing, from, to),
    task: { kind: 'gif', replay, options: drawing },
    fromWorker: (d) => d.bytes,
  });
  return { frames, bytes: writeGifFile(file, parts) };
}

/**
 * Writes a GIF whose frames were encoded in parts (by threads, or an elite
 * each), between the file's head and trailer, atomically.
 * @param {string} file
 * @param {Uint8Array[]} parts
 * @returns {number} the file's size in bytes
 */
export function writeGifFile(file, parts) {
  const bytes = new Uint8Array(GIF_HEAD.length + parts.reduce((n, p) => n + p.length, 0) + GIF_TRAILER.length);
  let at = 0;
  for (const part of [GIF_HEAD, ...parts, GIF_TRAILER]) { bytes.set(part, at); at += part.length; }
  ensureDirectory(dirname(file));
  writeFileAtomic(file, bytes);
  return bytes.length;
}
