// A replay's frames from `from` to `to`, drawn and written or encoded: the
// unit of work of every renderer, on one thread or shared between several
// (render-threads.js). Any range gives the bytes the whole sequence has
// there (lib/render/frames.js and gif.js say how), so that a GIF or PNG
// sequence is byte-identical however its frames were split.
/// <reference path="./gifenc.d.ts" />
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import * as gifenc from 'gifenc';
import { RENDER_DEFAULTS, frameDuration, framePlan, overlayLines, goalFrame, drawFrames } from '../../render/frames.js';
import { GIF_MAX_FPS, checkGifFps, gifDelay, gifPalette, quantize, colourCache, GIF_HEAD, GIF_TRAILER, encodeGifFrames as encodeWith, gifFrameWriter } from '../../render/gif.js';

// The planning, drawing and encoding are the core's (lib/render/frames.js,
// gif.js), which the static page draws its GIFs with too; this module gives
// them node-canvas's frames, files and gifenc from node_modules.
export { RENDER_DEFAULTS, frameDuration, framePlan, overlayLines, goalFrame, drawFrames, GIF_MAX_FPS, checkGifFps, gifDelay, gifPalette, quantize, colourCache, GIF_HEAD, GIF_TRAILER };

// gifenc ships CommonJS (which Node imports as a default export) and an ESM
// build (which bundlers and vitest pick, with named exports): take either.
const { GIFEncoder } = /** @type {typeof gifenc.default} */ (gifenc.GIFEncoder ? gifenc : gifenc.default); // either build has it there

/** File name of PNG frame i (0-based): frame-00001.png, sortable. */
/** @type {(i: number) => string} */
export const pngFrameName = (i) => `frame-${String(i + 1).padStart(5, '0')}.png`;

/** File name of SVG frame i (0-based): frame-00001.svg. */
/** @type {(i: number) => string} */
export const svgFrameName = (i) => `frame-${String(i + 1).padStart(5, '0')}.svg`;

/**
 * Writes PNG frames from … to − 1 into `dir`.
 * @param {import('./canvas.js').CanvasModule} canvasLib
 * @param {import('./render.js').Replay} replay
 * @param {object} options
 * @param {string} dir
 * @param {number} from
 * @param {number} to
 * @returns {number}  frames written
 */
export function writePngFrames(canvasLib, replay, options, dir, from, to) {
  let n = 0;
  for (const { index, canvas } of drawFrames(canvasLib, replay, options, from, to)) {
    writeFileSync(join(dir, pngFrameName(index)), canvas.toBuffer('image/png', { compressionLevel: 3 }));
    n += 1;
  }
  return n;
}

/**
 * GIF frames from … to − 1, encoded with gifenc (lib/render/gif.js).
 * @param {import('./canvas.js').CanvasModule} canvasLib
 * @param {import('./render.js').Replay} replay
 * @param {object} options
 * @param {number} from
 * @param {number} to
 * @param {{ opensFile?: boolean }} [where]
 * @returns {Uint8Array}
 */
export function encodeGifFrames(canvasLib, replay, options, from, to, where) {
  return encodeWith(GIFEncoder, canvasLib, replay, options, from, to, where);
}

/**
 * A GIF written a frame at a time, with gifenc (lib/render/gif.js): for
 * frames composed here rather than drawn from one replay (a gallery's panels).
 * @param {import('../../render/style.js').RenderStyle} style
 */
export function gifFrames(style) {
  return gifFrameWriter(GIFEncoder, style);
}
