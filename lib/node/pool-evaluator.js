// The worker-pool evaluator: the same `evaluate(chromosomes) → results`
// seam as the inline one, on worker_threads through piscina. Results are
// placed by index, so they are identical whatever the worker count and
// whatever order the workers finish in.
//
// Faults: a batch whose worker throws, runs out of memory, is killed or
// overruns its time limit is re-run one individual at a time on fresh
// workers, up to `retries` more times each; an individual that fails every
// time gets the failed fitness and its error, and the generation goes on.
import { Piscina } from 'piscina';
import { availableParallelism } from 'node:os';
import { failedFitness } from '../fitness.js';
import { RESULT_WIDTH, unpackResult } from './result-packing.js';
import { ConfigError, EngineError } from '../errors.js';

const WORKER = new URL('./evaluation-worker.js', import.meta.url).href;

export const POOL_DEFAULTS = Object.freeze({
  /** ms one evaluation may take before its worker is stopped */
  evaluationTimeout: 30_000,
  /** runs of each individual of a failed batch, one at a time on fresh workers, before it is marked failed */
  retries: 2,
  /** batches per worker and generation: more balances uneven evaluations, fewer saves messages */
  batchesPerWorker: 3,
  /** ms all workers together may take to load the engine at start */
  startupTimeout: 120_000,
});

/**
 * @param {object} options
 * @param {import('../physics-adapter.js').Engine & { specifier?: string }} options.engine  loaded with loadEngine(name or path)
 * @param {import('../skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation  simulation options (from the run config)
 * @param {number} [options.workers]   default os.availableParallelism()
 * @param {number} [options.evaluationTimeout]
 * @param {number} [options.retries]
 * @param {number} [options.batchesPerWorker]
 * @param {object} [options.resourceLimits]  worker_threads resource limits
 * @returns {import('../evaluator.js').Evaluator & { workers: number }}
 */
export function createPoolEvaluator({ engine, model, simulation, workers = availableParallelism(), ...rest }) {
  const o = { ...POOL_DEFAULTS };
  for (const [k, v] of Object.entries(rest)) if (v !== undefined) o[k] = v;
  if (!Number.isInteger(workers) || workers < 1) throw new ConfigError(`expected an integer >= 1, found ${workers}`, { path: 'workers' });
  if (!engine.specifier) {
    throw new ConfigError('worker threads load the engine themselves: give it by name or module path (loadEngine("box2d-wasm")), not as an object', { path: 'engine' });
  }
  const started = new Int32Array(new SharedArrayBuffer(4));
  const pool = new Piscina({
    filename: WORKER,
    minThreads: workers,
    maxThreads: workers,
    idleTimeout: Infinity,
    resourceLimits: o.resourceLimits,
    workerData: {
      adapter: engine.specifier,
      skeleton: model.document,
      simulation,
      expectEngine: { name: engine.name, version: engine.version, build: engine.build },
      started,
    },
  });
  // Warm-up: one task per worker, each blocking until every worker has
  // loaded its engine, so that all workers are warm (and time limits count
  // evaluation only) before the first generation.
  // A worker that fails while loading never takes a task; piscina reports it
  // as an 'error' event on the pool.
  const startFailure = new Promise((_, reject) => pool.once('error', reject));
  const pings = Promise.all(Array.from({ length: workers }, () => pool.run({ warmUp: workers, ms: o.startupTimeout },
    { signal: AbortSignal.timeout(o.startupTimeout + 5000) })));
  let warm = Promise.race([pings, startFailure])
    .then((ok) => {
      if (!ok.every(Boolean)) throw new EngineError(`worker threads did not all start within ${o.startupTimeout} ms`, { path: 'workers' });
    }, (e) => {
      throw new EngineError(`worker threads could not start the engine: ${String(e?.message ?? e).split('\n')[0]}`, { path: 'workers', cause: e });
    });
  warm.catch(() => {}); // reported by the first evaluate()
  startFailure.catch(() => {});
  const genes = model.joints.length * 7;
  const failed = (error) => ({
    fitness: failedFitness(simulation.maxSteps, simulation.fitnessWeights),
    steps: 0, goalReached: false, headTouched: false, failed: error,
  });
  let closed = false;

  async function runTask(chromosomes, indices, signal) {
    const packed = new Float64Array(indices.length * genes);
    indices.forEach((i, k) => packed.set(chromosomes[i], k * genes));
    const timeout = AbortSignal.timeout(o.evaluationTimeout * indices.length);
    const out = await pool.run({ chromosomes: packed, count: indices.length }, {
      transferList: [packed.buffer],
      signal: signal ? AbortSignal.any([signal, timeout]) : timeout,
    }).catch((e) => {
      if (signal?.aborted) throw signal.reason ?? e;
      if (timeout.aborted) throw Object.assign(new Error(`evaluation took longer than ${o.evaluationTimeout} ms`), { code: 'timeout' });
      throw e;
    });
    return indices.map((_, k) => unpackResult(out, k * RESULT_WIDTH));
  }

  return {
    workers,
    /**
     * @param {number[][]} chromosomes
     * @param {{ signal?: AbortSignal }} [options]  aborting stops the workers at once
     */
    async evaluate(chromosomes, { signal } = {}) {
      if (closed) throw new Error('evaluator is closed');
      if (warm) { await warm; warm = null; }
      const n = chromosomes.length;
      const results = new Array(n);
      // Several batches per worker balance evaluations of very different
      // lengths across workers; a single worker gains nothing from them.
      const size = Math.max(1, Math.ceil(n / (workers === 1 ? 1 : workers * o.batchesPerWorker)));
      const batches = [];
      for (let i = 0; i < n; i += size) batches.push(Array.from({ length: Math.min(size, n - i) }, (_, k) => i + k));

      await Promise.all(batches.map(async (indices) => {
        try {
          const rs = await runTask(chromosomes, indices, signal);
          indices.forEach((i, k) => { results[i] = rs[k]; });
        } catch (e) {
          if (signal?.aborted) throw e;
          // One at a time, so that one bad individual cannot fail the
          // others; at least once each, so siblings are never blamed.
          for (const i of indices) {
            let last = e;
            for (let attempt = 0; attempt < Math.max(1, o.retries) && results[i] === undefined; attempt++) {
              try {
                [results[i]] = await runTask(chromosomes, [i], signal);
              } catch (err) {
                if (signal?.aborted) throw err;
                last = err;
              }
            }
            if (results[i] === undefined) {
              const why = last?.code === 'timeout' ? 'timeout' : 'worker-error';
              results[i] = failed(`${why}: ${String(last?.message ?? last).split('\n')[0]}`.slice(0, 300));
            }
          }
        }
      }));
      return results;
    },
    async close() {
      if (closed) return;
      closed = true;
      await pool.destroy();
    },
  };
}
