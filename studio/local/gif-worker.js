// @ts-check
// The static page's "download GIF": a Web Worker that replays the elite
// (checked against its recorded fitness, as `skelevo render` checks it),
// draws its frames with the core's drawing code on an OffscreenCanvas and
// encodes them with gifenc, with the CLI's frame plan, delays and palette
// (lib/render/frames.js, gif.js). Off the page's thread, since a 20 s walk
// is some 400 frames to draw and encode.
import { prepareReplay } from '../../lib/run/render-replay.js';
import { encodeGifFrames, GIF_HEAD, GIF_TRAILER } from '../../lib/render/gif.js';
import { GIFEncoder } from '../../vendor/gifenc.esm.js';
import { createEngine } from '../../adapters/box2d-wasm-browser.js';

const canvasLib = { createCanvas: (/** @type {number} */ width, /** @type {number} */ height) => new OffscreenCanvas(width, height) };

self.onmessage = async ({ data }) => {
  try {
    const engine = await createEngine({ base: data.base, module: data.module });
    const replay = prepareReplay(data.elite, engine, { file: 'elite' });
    const frames = encodeGifFrames(GIFEncoder, canvasLib, replay, data.options, 0, Infinity);
    const bytes = new Uint8Array(GIF_HEAD.length + frames.length + GIF_TRAILER.length);
    bytes.set(GIF_HEAD, 0);
    bytes.set(frames, GIF_HEAD.length);
    bytes.set(GIF_TRAILER, GIF_HEAD.length + frames.length);
    self.postMessage({ bytes }, { transfer: [bytes.buffer] });
  } catch (err) {
    self.postMessage({ error: err instanceof Error ? err.message : String(err) });
  }
};
