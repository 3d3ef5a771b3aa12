// A rendering thread: takes chunks of a replay's frames from a shared
// counter (render-threads.js) until none is left, drawing and encoding them
// exactly as the calling thread does (render-chunks.js). A film's chunks are
// its elites, whole: `replay` is then the list of their replays.
import { loadCanvas } from './canvas.js';
import { encodeGifFrames, writePngFrames } from './render-chunks.js';

const canvasLib = await loadCanvas();

/**
 * @param {{ kind: 'gif' | 'png' | 'film', replay: any, options: object, dir?: string,
 *   chunks: [number, number][], next: SharedArrayBuffer }} task
 * @returns {{ done: { chunk: number, bytes?: Uint8Array }[] }}
 */
export default function renderChunks({ kind, replay, options, dir, chunks, next }) {
  const counter = new Int32Array(next);
  Atomics.add(counter, 1, 1); // begun: the calling thread waits for this worker now
  const done = [];
  for (let c = Atomics.add(counter, 0, 1); c < chunks.length; c = Atomics.add(counter, 0, 1)) {
    const [from, to] = chunks[c];
    if (kind === 'film') done.push({ chunk: c, bytes: encodeGifFrames(canvasLib, replay[c], options, 0, Infinity, { opensFile: c === 0 }) });
    else if (kind === 'gif') done.push({ chunk: c, bytes: encodeGifFrames(canvasLib, replay, options, from, to) });
    // (a png task always names its folder)
    else { writePngFrames(canvasLib, replay, options, /** @type {string} */ (dir), from, to); done.push({ chunk: c }); }
  }
  return { done };
}
