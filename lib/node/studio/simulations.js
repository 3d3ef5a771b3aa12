// The studio's simulation threads: one small piscina pool for the studio's
// life, so that replays and GIFs never run on the thread that answers
// requests. Work is bounded three ways: the studio's limits on each
// document (lib/run/studio-limits.js), a fixed number of waiting tasks (more is a 503), and
// a task whose client hangs up is stopped rather than finished for nobody.
import { Piscina } from 'piscina';
import { EngineError } from '../../support/errors.js';
import { HttpError } from './http-error.js';
import { loadCanvas } from '../render/canvas.js';
import { threadSpecifier } from '../evaluation/thread-engine.js';

const WORKER = new URL('./simulation-worker.js', import.meta.url).href;

/** How a simulation thread ends when its engine trapped (simulation-worker.js): its task fails with this code. */
export const TRAPPED_EXIT = 70;

/** The reply to a task whose engine trapped. */
const TRAPPED = `the physics engine trapped while simulating this elite (its memory may be corrupt): the thread was replaced, and no other request ran on it`;

export const SIMULATION_DEFAULTS = Object.freeze({
  /** threads: one replay can wait while a GIF renders */
  threads: 2,
  /** tasks that may wait for a thread before more are refused */
  queue: 8,
});

/**
 * @param {object} options
 * @param {import('../../simulation/physics-adapter.js').Engine & { specifier?: string }} options.engine  loaded by name or path
 * @param {number} [options.threads]
 * @param {number} [options.queue]
 */
export async function createSimulationPool({ engine, threads = SIMULATION_DEFAULTS.threads, queue = SIMULATION_DEFAULTS.queue }) {
  // the studio simulates on worker threads
  const adapter = threadSpecifier(engine);
  // node-canvas loaded only on worker threads crashes the process (SIGSEGV)
  // when the last of them exits: its native library is unloaded while cairo
  // still holds on to it. Loaded here too, it stays for the process's life.
  // Without node-canvas a GIF is answered 501, so its absence is no error.
  await loadCanvas().catch(() => {});
  const pool = new Piscina({
    filename: WORKER,
    minThreads: 1,
    maxThreads: threads,
    idleTimeout: 60_000,
    workerData: { adapter, expectEngine: { name: engine.name, version: engine.version, build: engine.build } },
  });
  // A thread that cannot load the engine never takes a task; piscina reports
  // it as an 'error' on the pool. Waiting for one task here makes a broken
  // engine fail the studio's start instead of its first replay.
  const startFailure = new Promise((_, reject) => pool.once('error', reject));
  try {
    await Promise.race([pool.run({ kind: 'ping' }), startFailure]);
  } catch (e) {
    await pool.destroy();
    throw new EngineError(`the studio's simulation threads could not start the engine: ${String(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e).split('\n')[0]}`, { path: 'engine', cause: e });
  }
  startFailure.catch(() => {});

  /** what the pool is doing, for tests and diagnostics */
  const stats = { running: 0, aborted: 0, trapped: 0 };

  return {
    stats,
    /**
     * Runs one task (see simulation-worker.js) on a thread.
     * @param {object} task
     * @param {AbortSignal} [signal]  aborting stops the thread at once (piscina starts a fresh one)
     * @returns {Promise<Uint8Array>}  the reply's bytes
     */
    async run(task, signal) {
      if (stats.running >= threads + queue) {
        throw new HttpError(503, `the studio is busy: ${stats.running} replays or GIFs are running or waiting (${threads + queue} at most); try again when one finishes`);
      }
      stats.running += 1;
      try {
        const out = await pool.run(task, { signal });
        if (out.error) throw new HttpError(out.status, out.error);
        return out;
      } catch (e) {
        if (signal?.aborted) stats.aborted += 1;
        if (String(/** @type {{ message?: unknown } | null} */ (e)?.message).endsWith(`worker exited with code: ${TRAPPED_EXIT}`)) {
          stats.trapped += 1;
          throw new HttpError(500, TRAPPED);
        }
        throw e;
      } finally {
        stats.running -= 1;
      }
    },
    close: () => pool.destroy(),
  };
}
