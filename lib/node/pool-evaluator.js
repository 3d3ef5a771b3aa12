// The worker-pool evaluator: the same `evaluate(chromosomes) → results`
// seam as the inline one, on worker_threads through piscina. Results are
// placed by index, so they are identical whatever the worker count and
// whatever order the workers finish in.
//
// Faults are charged to the individual that caused them and to no other.
// Each task's shared block (task-block.js) tells which individuals finished,
// which one was running and why it failed; the time limit counts from when a
// worker starts an evaluation (time-limit.js). An individual whose engine
// throws or traps, that overruns its time limit, or whose worker dies under
// it, is run again alone up to `retries` times, then gets the failed fitness
// and its error. Individuals of the same batch that finished keep their
// results; those not yet started go round again, which is no retry of theirs.
import { Piscina } from 'piscina';
import { availableParallelism } from 'node:os';
import { createTaskBlock } from './task-block.js';
import { layoutFor } from './result-packing.js';
import { watchTimeLimit } from './time-limit.js';
import { checkWorkers } from './worker-count.js';
import { DEFAULT_RETRIES, retriesProblem, failedResult } from '../evaluator.js';
import { ConfigError, EngineError } from '../errors.js';

const WORKER = new URL('./evaluation-worker.js', import.meta.url).href;

export const POOL_DEFAULTS = Object.freeze({
  /** ms one evaluation may take, counted from when a worker starts it, before that worker is stopped */
  evaluationTimeout: 30_000,
  /** re-runs of a failed individual after its first failure, alone, before it is marked failed (0: none) */
  retries: DEFAULT_RETRIES,
  /** batches per worker and generation: more balances uneven evaluations, fewer saves messages */
  batchesPerWorker: 3,
  /** ms all workers together may take to load the engine at start */
  startupTimeout: 120_000,
});

const positiveInteger = (v) => (Number.isInteger(v) && v >= 1 ? null : 'expected an integer >= 1');
const OPTION_RULES = {
  evaluationTimeout: positiveInteger,
  retries: retriesProblem,
  batchesPerWorker: positiveInteger,
  startupTimeout: positiveInteger,
  resourceLimits: (v) => (typeof v === 'object' && v !== null ? null : 'expected an object of worker_threads resource limits'),
};
const KNOWN = ['engine', 'model', 'simulation', 'workers', ...Object.keys(OPTION_RULES)];

/** Would-be blameless failures of the same individuals in a row before the pool gives up. */
const STRIKES = 3;

const firstLine = (e) => String(e?.message ?? e).split('\n')[0];

/**
 * @param {object} options
 * @param {import('../physics-adapter.js').Engine & { specifier?: string }} options.engine  loaded with loadEngine(name or path)
 * @param {import('../skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation  simulation options (from the run config)
 * @param {number} [options.workers]   default os.availableParallelism(); at most maxWorkers()
 * @param {number} [options.evaluationTimeout]
 * @param {number} [options.retries]
 * @param {number} [options.batchesPerWorker]
 * @param {number} [options.startupTimeout]
 * @param {object} [options.resourceLimits]  worker_threads resource limits
 * @returns {import('../evaluator.js').Evaluator & { workers: number }}
 */
export function createPoolEvaluator(options) {
  for (const k of Object.keys(options)) {
    if (!KNOWN.includes(k)) throw new ConfigError(`unknown option (known: ${KNOWN.join(', ')})`, { path: k });
  }
  const { engine, model, simulation } = options;
  const layout = layoutFor(simulation);
  /** @type {{ evaluationTimeout: number, retries: number, batchesPerWorker: number, startupTimeout: number, resourceLimits?: import('node:worker_threads').ResourceLimits }} */
  const o = { ...POOL_DEFAULTS };
  for (const [k, rule] of Object.entries(OPTION_RULES)) {
    if (options[k] === undefined) continue;
    const err = rule(options[k]);
    if (err) throw new ConfigError(`${err}, found ${JSON.stringify(options[k])}`, { path: k });
    o[k] = options[k];
  }
  const workers = checkWorkers(options.workers ?? availableParallelism());
  if (!engine?.specifier) {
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

  // piscina reports a worker that fails outside any task (one that cannot
  // load the engine, at start or as a replacement) as an 'error' on the pool,
  // for the pool's whole life. No individual is at fault, so none is failed
  // for it: the run stops with this error instead.
  let broken = null;
  let warming = true;
  let reportBroken;
  const whenBroken = new Promise((_, reject) => { reportBroken = reject; });
  whenBroken.catch(() => {});
  pool.on('error', (e) => {
    if (broken) return;
    broken = new EngineError(warming
      ? `worker threads could not start the engine: ${firstLine(e)}`
      : `a worker thread failed outside any evaluation (a replacement starting the engine), so the pool cannot go on: ${firstLine(e)}`,
    { path: 'workers', cause: e });
    reportBroken(broken);
  });

  // Warm-up: one task per worker, each blocking until every worker has
  // loaded its engine, so that all workers are warm before the first
  // generation.
  const pings = Promise.all(Array.from({ length: workers }, () => pool.run({ warmUp: workers, ms: o.startupTimeout },
    { signal: AbortSignal.timeout(o.startupTimeout + 5000) })));
  let warm = Promise.race([pings, whenBroken])
    .then((ok) => {
      if (!ok.every(Boolean)) throw new EngineError(`worker threads did not all start within ${o.startupTimeout} ms`, { path: 'workers' });
    }, (e) => {
      throw broken ?? new EngineError(`worker threads could not start the engine: ${firstLine(e)}`, { path: 'workers', cause: e });
    })
    .finally(() => { warming = false; });
  warm.catch(() => {}); // reported by the first evaluate()
  pings.catch(() => {});
  const genes = model.joints.length * 7;
  let closed = false;

  /**
   * Runs one task and says what became of each of its individuals:
   * `results[k]` if it finished, `faults.get(k)` if it is to blame, neither
   * if it was not reached. Rejects only when the run or the pool stops.
   */
  async function runTask(chromosomes, indices, signal) {
    if (signal?.aborted) throw signal.reason;
    if (broken) throw broken;
    const count = indices.length;
    const packed = new Float64Array(count * genes);
    indices.forEach((i, k) => packed.set(chromosomes[i], k * genes));
    const block = createTaskBlock(count, layout);
    // One controller per task, aborted by its time limit or by the run's
    // signal (combined by hand: AbortSignal.any needs Node 20.3).
    const ac = new AbortController();
    let late = -1;
    const stopClock = watchTimeLimit(block, o.evaluationTimeout, (k) => { late = k; ac.abort(new Error('time limit')); });
    const onAbort = () => ac.abort(signal.reason);
    signal?.addEventListener('abort', onAbort, { once: true });
    let failure = null;
    try {
      await Promise.race([
        pool.run({ chromosomes: packed, count, block: block.buffer }, { transferList: [packed.buffer], signal: ac.signal }),
        whenBroken,
      ]);
    } catch (e) {
      failure = e;
    } finally {
      stopClock();
      signal?.removeEventListener('abort', onAbort);
    }
    if (signal?.aborted) throw signal.reason ?? failure;
    if (broken) throw broken;
    if (closed && failure) throw failure;
    const results = new Array(count);
    const faults = new Map();
    for (let k = 0; k < count; k++) {
      const out = block.outcome(k);
      if (out?.result) results[k] = out.result;
      else if (out) faults.set(k, out.fault);
    }
    if (failure && ![...faults.keys()].some((k) => block.outcome(k).trapped)) {
      // Not a trap (that one is already charged): the task overran its time
      // limit, or its worker died (out of memory, killed) under the
      // individual it was running.
      const running = block.started() - 1;
      if (late >= 0 && !block.finished(late)) faults.set(late, `timeout: evaluation took longer than ${o.evaluationTimeout} ms`);
      else if (late < 0 && running >= 0 && !block.finished(running)) faults.set(running, `worker-error: ${firstLine(failure)}`.slice(0, 300));
    }
    return { results, faults, failure };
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
      if (broken) throw broken;
      const n = chromosomes.length;
      const results = new Array(n);

      // Re-runs an individual that failed once, alone, `retries` times.
      const charge = async (i, fault) => {
        let last = fault;
        for (let r = 0; r < o.retries; r++) {
          const out = await runTask(chromosomes, [i], signal);
          if (out.results[0]) { results[i] = out.results[0]; return; }
          last = out.faults.get(0) ?? `worker-error: ${firstLine(out.failure)}`.slice(0, 300);
        }
        results[i] = failedResult(simulation, last);
      };
      const run = async (indices, strikes = 0) => {
        const out = await runTask(chromosomes, indices, signal);
        const again = [];
        const charged = [];
        indices.forEach((i, k) => {
          if (out.results[k]) results[i] = out.results[k];
          else if (out.faults.has(k)) charged.push(charge(i, out.faults.get(k)));
          else again.push(i);
        });
        // A task that failed before anyone started, with nobody to blame,
        // goes round again; but not for ever.
        const idle = again.length === indices.length;
        if (idle && strikes + 1 >= STRIKES) {
          throw new EngineError(`worker threads fail before evaluating anything: ${firstLine(out.failure)}`, { path: 'workers', cause: out.failure });
        }
        await Promise.all([...charged, again.length ? run(again, idle ? strikes + 1 : 0) : null]);
      };

      // Several batches per worker balance evaluations of very different
      // lengths across workers; a single worker gains nothing from them.
      const size = Math.max(1, Math.ceil(n / (workers === 1 ? 1 : workers * o.batchesPerWorker)));
      const batches = [];
      for (let i = 0; i < n; i += size) batches.push(Array.from({ length: Math.min(size, n - i) }, (_, k) => i + k));
      await Promise.all(batches.map((indices) => run(indices)));
      return results;
    },
    async close() {
      if (closed) return;
      closed = true;
      await pool.destroy();
    },
  };
}
