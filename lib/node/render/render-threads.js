// Rendering on several threads: a replay's frames cut into chunks that the
// calling thread and worker threads take from a shared counter, one at a
// time, until none is left. Drawing and encoding cost 170-500× the
// simulation, so a replay's frames are the one part of a render worth
// sharing out; the chunks' bytes are put back in frame order, and any split
// gives the file one thread writes (render-chunks.js).
//
// The calling thread draws too: it has node-canvas loaded already (and must
// keep it loaded: node-canvas's native library is unloaded when the last
// thread that loaded it exits, and cairo crashes the process if that was a
// worker), and a worker only joins once it has loaded node-canvas itself,
// so the calling thread is never idle while workers start.
import { Piscina } from 'piscina';
import { availableParallelism } from 'node:os';
import { ConfigError } from '../../support/errors.js';
import { brief } from '../../support/brief.js';

const WORKER = new URL('./render-worker.js', import.meta.url).href;

/**
 * Below this many pixels (frames × width × height) a render stays on one
 * thread: starting a worker that loads node-canvas takes about 0.1-0.2 s,
 * as long as drawing and encoding some 25-50 frames at 640×360.
 */
export const THREADS_FROM_PIXELS = 120 * 640 * 360;

/** Chunks per thread: more balance the threads better; each costs one extra frame drawn for a GIF. */
const CHUNKS_PER_THREAD = 4;
const MIN_CHUNK = 16;

/**
 * How many threads render `frames` frames of width × height: a count, or
 * 'auto' (one per core once the render is big enough to pay for a worker).
 * @param {number | 'auto' | undefined} threads
 * @param {number} frames
 * @param {number} width
 * @param {number} height
 */
export function renderThreads(threads, frames, width, height) {
  if (threads === undefined || threads === 'auto') {
    return frames * width * height < THREADS_FROM_PIXELS ? 1 : Math.max(1, Math.min(availableParallelism(), Math.floor(frames / MIN_CHUNK)));
  }
  if (!Number.isInteger(threads) || threads < 1 || threads > 64) throw new ConfigError(`expected an integer in [1, 64] or "auto", found ${brief(threads)}`, { path: 'threads' });
  return threads;
}

/**
 * Frames 0 … frames − 1 cut into chunks [from, to).
 * @param {number} frames
 * @param {number} threads
 * @returns {[number, number][]}
 */
export function frameChunks(frames, threads) {
  if (threads === 1) return [[0, frames]];
  const size = Math.max(MIN_CHUNK, Math.ceil(frames / (threads * CHUNKS_PER_THREAD)));
  /** @type {[number, number][]} */
  const chunks = [];
  for (let from = 0; from < frames; from += size) chunks.push([from, Math.min(frames, from + size)]);
  return chunks;
}

/**
 * Runs every chunk once, on this thread (`here`) and on threads − 1 workers,
 * and returns what each chunk gave, in chunk order.
 * @template T
 * @param {object} o
 * @param {[number, number][]} o.chunks
 * @param {number} o.threads
 * @param {(from: number, to: number) => T} o.here  one chunk on this thread
 * @param {object} o.task  what a worker needs (render-worker.js), less chunks and counter
 * @param {(done: any) => T} o.fromWorker  a chunk's result as a worker sent it
 * @returns {Promise<T[]>}
 */
export async function renderChunks({ chunks, threads, here, task, fromWorker }) {
  const out = new Array(chunks.length);
  // [next chunk, workers that have begun]
  const next = new Int32Array(new SharedArrayBuffer(8));
  const ac = new AbortController();
  const pool = threads > 1 ? new Piscina({ filename: WORKER, minThreads: threads - 1, maxThreads: threads - 1, idleTimeout: 1000 }) : null;
  try {
    const workers = pool
      ? Array.from({ length: threads - 1 }, () => pool.run({ ...task, chunks, next: next.buffer }, { signal: ac.signal }))
      : [];
    workers.forEach((w) => w.catch(() => {})); // awaited below
    for (let c = Atomics.add(next, 0, 1); c < chunks.length; c = Atomics.add(next, 0, 1)) {
      out[c] = here(chunks[c][0], chunks[c][1]);
      // Let piscina hand the workers their task as they become ready.
      if (pool) await new Promise((resolve) => setImmediate(resolve));
    }
    // Every chunk is taken. If no worker has begun, none took one (a worker
    // counts itself in before it takes a chunk): do not wait for them to load.
    if (pool && Atomics.load(next, 1) === 0) {
      ac.abort();
      return out;
    }
    for (const { done } of await Promise.all(workers)) for (const d of done) out[d.chunk] = fromWorker(d);
    return out;
  } finally {
    await pool?.destroy();
  }
}
