// The worker-pool evaluator: the same `evaluate(chromosomes) → results`
// seam as the inline one, on worker threads (worker-pool.js). Results are
// placed by index, so they are identical whatever the worker count and
// whatever order the workers finish in.
//
// Each generation is one shared work block (work-block.js); the workers'
// lanes claim its individuals one at a time, so the generation is balanced
// to within one evaluation whatever their lengths, and handing out an
// individual costs a compare-and-swap, not a message.
//
// Faults are charged to the individual that caused them and to no other.
// An individual whose engine throws is tried again in place, up to
// `retries` more times (a throw leaves the engine as it was). One whose
// engine traps, that overruns its time limit (counted from its start:
// time-limit.js), or whose worker dies under it, goes back into the block
// for another worker, while it has tries left; then it gets the failed
// fitness and its error. No other individual is re-run or failed for it: an
// item is claimed and started in one atomic write that names the lane, so
// the block always says who was running where.
import { createWorkerPool, WORKER_POOL_DEFAULTS } from './worker-pool.js';
import { createWorkBlock, openWorkBlock } from './work-block.js';
import { layoutFor } from './result-packing.js';
import { watchTimeLimits } from './time-limit.js';
import { prepareSpec, runItem } from './lane.js';
import { DEFAULT_RETRIES, retriesProblem, failedResult } from '../../run/evaluator.js';
import { sameEngine, describeEngine } from '../../simulation/engine-identity.js';
import { ConfigError } from '../../support/errors.js';
import { timeoutProblem } from '../../support/limit-checks.js';

export const POOL_DEFAULTS = Object.freeze({
  /** ms one evaluation may take, counted from when a worker starts it, before that worker is stopped */
  evaluationTimeout: 30_000,
  /** re-runs of a failed individual after its first failure, alone, before it is marked failed (0: none) */
  retries: DEFAULT_RETRIES,
  /** ms all workers together may take to load the engine at start */
  startupTimeout: WORKER_POOL_DEFAULTS.startupTimeout,
});

/** @typedef {import('../../simulation/simulate.js').SimulationOptions} SimulationOptions */
/** @typedef {import('./worker-pool.js').BlockOwner} BlockOwner */

const OPTION_RULES = {
  evaluationTimeout: timeoutProblem,
  retries: retriesProblem,
  startupTimeout: timeoutProblem,
  /** @param {unknown} v */
  resourceLimits: (v) => (typeof v === 'object' && v !== null ? null : 'expected an object of worker_threads resource limits'),
  /** @param {unknown} v */
  inlineUntilWarm: (v) => (typeof v === 'boolean' ? null : 'expected true or false'),
  /** @param {unknown} v */
  pool: (v) => (v && typeof /** @type {{ open?: unknown }} */ (v).open === 'function' && typeof /** @type {{ warm?: unknown }} */ (v).warm === 'function' ? null : 'expected a pool from createWorkerPool()'),
};
const KNOWN = ['engine', 'model', 'simulation', 'workers', ...Object.keys(OPTION_RULES)];
// options that belong to the pool's threads, not to one run on them
const POOL_ONLY = ['workers', 'startupTimeout', 'resourceLimits'];

/** @param {unknown} e  whatever a worker died of: an Error, or anything thrown */
const firstLine = (e) => String(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e).split('\n')[0];
const nextTurn = () => new Promise((resolve) => setImmediate(resolve));

/**
 * @param {object} options
 * @param {import('../../simulation/physics-adapter.js').Engine & { specifier?: string }} [options.engine]  loaded with
 *   loadEngine(name or path); with `pool`, the pool's (default)
 * @param {import('../../creature/skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation  simulation options (from the run config)
 * @param {number} [options.workers]   default os.availableParallelism(); at most maxWorkers()
 * @param {number} [options.evaluationTimeout]
 * @param {number} [options.retries]
 * @param {number} [options.startupTimeout]
 * @param {object} [options.resourceLimits]  worker_threads resource limits
 * @param {boolean} [options.inlineUntilWarm]  evaluate on the calling thread too, with `engine`,
 *   until every worker has loaded its engine (default false): start-up then costs no time, but
 *   those evaluations have no time limit, and a trap there stops that help (the individual is
 *   re-run on a worker) rather than the run
 * @param {ReturnType<typeof createWorkerPool>} [options.pool]  run on these threads (kept warm by
 *   the caller, who closes them) instead of starting a pool of its own
 * @returns {import('../../run/evaluator.js').Evaluator & { workers: number, stats: { inline: number }, readonly warm: boolean }}
 */
export function createPoolEvaluator(options) {
  for (const k of Object.keys(options)) {
    if (!KNOWN.includes(k)) throw new ConfigError(`unknown option (known: ${KNOWN.join(', ')})`, { path: k });
  }
  const { model, simulation } = options;
  const layout = layoutFor(simulation);
  /** @type {typeof POOL_DEFAULTS & { resourceLimits?: import('node:worker_threads').ResourceLimits, inlineUntilWarm: boolean, pool?: ReturnType<typeof createWorkerPool> }} */
  const o = { ...POOL_DEFAULTS, inlineUntilWarm: false };
  // by name: the rules have just checked each value
  const given = /** @type {Record<string, unknown>} */ (options);
  for (const [k, rule] of Object.entries(OPTION_RULES)) {
    if (given[k] === undefined) continue;
    const err = rule(given[k]);
    if (err) throw new ConfigError(`${err}, found ${k === 'pool' ? typeof given[k] : JSON.stringify(given[k])}`, { path: k });
    /** @type {Record<string, unknown>} */ (o)[k] = given[k];
  }
  let pool = o.pool;
  const own = !pool;
  if (pool) {
    const clash = POOL_ONLY.find((k) => given[k] !== undefined);
    if (clash) throw new ConfigError('belongs to the pool\'s threads: give it to createWorkerPool(), not to an evaluator on a shared pool', { path: clash });
    if (options.engine && !sameEngine(options.engine, pool.engine)) {
      throw new ConfigError(`the pool's threads run ${describeEngine(pool.engine)}, not ${describeEngine(options.engine)}`, { path: 'engine' });
    }
  } else {
    // (createWorkerPool names a missing engine in its own error)
    pool = createWorkerPool({ engine: /** @type {NonNullable<typeof options.engine>} */ (options.engine), workers: options.workers, startupTimeout: o.startupTimeout, resourceLimits: o.resourceLimits });
  }
  const workers = pool.workers;
  const tries = 1 + o.retries;
  const specId = pool.addSpec({ skeleton: model.document, simulation });
  // the main thread's own way of running an item, for its help at start-up
  let inlineEngine = o.inlineUntilWarm ? options.engine ?? pool.engine : null;
  const inlineSpec = inlineEngine ? prepareSpec({ skeleton: model.document, simulation }) : null;
  let closed = false;
  /** what this evaluator did, for diagnostics and tests: `inline`, individuals tried on the calling thread */
  const stats = { inline: 0 };

  return {
    workers,
    stats,
    /** whether every worker has loaded its engine (the calling thread no longer helps) */
    get warm() { return pool.warm() >= workers; },
    /**
     * @param {number[][]} chromosomes
     * @param {{ signal?: AbortSignal }} [options]  aborting stops, at once, the workers evaluating this generation
     */
    async evaluate(chromosomes, { signal } = {}) {
      if (closed) throw new Error('evaluator is closed');
      if (signal?.aborted) throw signal.reason;
      if (pool.broken) throw pool.broken;
      const n = chromosomes.length;
      if (n === 0) return [];
      // Every item beyond the first tries is a charged failure (at most
      // n × retries) or an innocent victim of a worker stopped for another
      // individual (at most one per stop, one stop per timeout).
      const capacity = 2 * n * tries + 2 * workers + 8;
      const block = createWorkBlock(chromosomes, { capacity, lanes: workers + 1, layout, tries });
      // in index order: see docs/runs.md's "Measured, not adopted" for longest first
      for (let i = 0; i < n; i++) block.post(i);
      const results = new Array(n);
      const done = new Uint8Array(capacity); // items this thread has dealt with
      let resolved = 0;
      let wake = () => {};

      /** @param {number} i @param {import('../../run/evaluator.js').EvaluationResult} result */
      const resolve = (i, result) => {
        if (results[i] !== undefined) return;
        results[i] = result;
        resolved += 1;
      };
      // Individual i's try on item t failed by its own fault: again on
      // another worker while it has tries left, else failed.
      /** @param {number} t @param {string} why */
      const charge = (t, why) => {
        const i = block.individualOf(t);
        if (block.triesLeft(i) > 0) {
          block.post(i);
          pool.posted();
        } else {
          resolve(i, failedResult(/** @type {SimulationOptions} */ (simulation), why));
        }
      };
      const scan = () => {
        const posted = block.posted();
        for (let t = 0; t < posted; t++) {
          if (done[t]) continue;
          const { kind } = block.state(t);
          const i = block.individualOf(t);
          if (kind === 'evaluated') resolve(i, block.result(i));
          else if (kind === 'threw') resolve(i, failedResult(/** @type {SimulationOptions} */ (simulation), block.text(i)));
          else if (kind === 'trapped') charge(t, block.text(i));
          else continue;
          done[t] = 1;
        }
      };

      /** @type {import('./worker-pool.js').BlockOwner & { wake: () => void }} */
      const owner = {
        block,
        specId,
        wake: () => wake(),
        onLaneDeath(k, error, stoppedFor) {
          wake();
          const t = block.runningItemOf(k);
          if (t < 0) return block.trappedOn(k); // a trap is charged by scan(), from its text
          block.settle(t);
          done[t] = 1;
          const i = block.individualOf(t);
          const why = /** @type {any} */ (stoppedFor);
          if (why?.owner === owner && why.item === t) {
            charge(t, `timeout: evaluation took longer than ${o.evaluationTimeout} ms`);
          } else if (why !== undefined) {
            // stopped for another individual's sake, or for an abort: not its fault
            block.refund(i);
            block.post(i);
            pool.posted();
          } else {
            charge(t, `worker-error: ${firstLine(error)}`.slice(0, 300));
          }
          return true;
        },
      };
      const stopClocks = watchTimeLimits(block, workers, o.evaluationTimeout, (k, t) => pool.stop(k, { owner, item: t }));
      const onAbort = () => wake();
      signal?.addEventListener('abort', onAbort, { once: true });
      pool.open(owner);
      try {
        // While the workers load their engine, this thread evaluates too.
        if (inlineEngine && pool.warm() < workers) {
          const lane = openWorkBlock(block.buffer, block.shape, workers);
          while (inlineEngine && pool.warm() < workers && !signal?.aborted && !pool.broken) {
            const t = lane.claim();
            if (t < 0) break;
            stats.inline += 1;
            // A trapped engine here cannot be replaced (see the inline
            // evaluator): this thread stops helping, and the individual goes
            // back to the workers as a failed try.
            // (inlineSpec is made whenever inlineEngine is)
            if (runItem(inlineEngine, /** @type {NonNullable<typeof inlineSpec>} */ (inlineSpec), lane, t) === 'trapped') inlineEngine = null;
            scan();
            await nextTurn(); // a signal, a dead worker or a timer can come in
          }
        }
        for (;;) {
          const seen = block.progress();
          scan();
          if (resolved === n) return results;
          if (signal?.aborted) {
            for (let k = 0; k < workers; k++) if (block.runningItemOf(k) >= 0) pool.stop(k, { owner, abort: true });
            throw signal.reason;
          }
          if (pool.broken) throw pool.broken;
          await new Promise((r) => {
            wake = () => r(undefined);
            block.nextProgress(seen).then(r);
          });
        }
      } finally {
        stopClocks();
        signal?.removeEventListener('abort', onAbort);
        block.close();
        pool.release(owner);
      }
    },
    async close() {
      if (closed) return;
      closed = true;
      if (own) await pool.close();
      else pool.removeSpec(specId);
    },
  };
}
