// `workers: 'auto'`: evaluation that never lets start-up make a run slower.
//
// Starting worker threads costs time before it saves any: each loads its own
// engine (a third of a second of a core for box2d-wasm), on the cores the
// run would otherwise use. A short run is over before that pays. So a run
// starts inline, on the calling thread, and measures its generations; once
// the generations still to come would take longer inline than START_AFTER_MS,
// it starts the workers, and the calling thread keeps evaluating alongside
// them (inlineUntilWarm) until every worker has loaded its engine. No
// generation waits for a worker to start.
//
// And if the workers, once warm, turn out slower than the calling thread
// alone (a machine whose cores other work keeps busy, or whose threads do
// not scale), the run goes back to inline for good: it compares the physics
// steps per second of its first warm generations with those of its inline
// ones.
import { createInlineEvaluator, isEngineTrap } from '../../run/evaluator.js';
import { createPoolEvaluator } from './pool-evaluator.js';

/**
 * Inline time still to come, in ms, above which a run starts its workers.
 * The price of starting them on a machine whose cores the run already uses
 * is the loading's share of those cores, measured at 0.1-0.3 s on the 2-core
 * VM; at the 1.5× two workers give there, a second of inline work saves a
 * third of a second.
 */
export const START_AFTER_MS = 1000;

/** Warm generations, and at least this many ms of them, measured before the workers are judged. */
const TRIAL_GENERATIONS = 5;
const TRIAL_MS = 200;
/** Workers slower than this share of the inline rate are given up. */
const KEEP_ABOVE = 0.9;
/** A world's set-up and tear-down in steps' worth of time (measured 3-7 on the presets): short evaluations are not free. */
const SETUP_STEPS = 5;

/** @param {import('../../run/evaluator.js').EvaluationResult[]} results */
const work = (results) => results.reduce((n, r) => n + r.steps + SETUP_STEPS, 0);

/**
 * @param {object} options
 * @param {import('../../simulation/physics-adapter.js').Engine & { specifier?: string }} options.engine
 * @param {import('../../creature/skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation
 * @param {number} options.workers     workers to start when it pays
 * @param {number} options.generations generations this evaluator is expected to evaluate
 * @param {number} [options.evaluationTimeout]
 * @param {number} [options.retries]
 * @param {number} [options.startAfterMs]
 * @returns {import('../../run/evaluator.js').Evaluator & { workers: number, readonly started: boolean, readonly mode: 'inline' | 'workers' | 'inline again' }}
 */
export function createAutoEvaluator({ engine, model, simulation, workers, generations, evaluationTimeout, retries, startAfterMs = START_AFTER_MS }) {
  const inline = createInlineEvaluator(engine, model, simulation, { retries });
  /** @typedef {ReturnType<typeof createPoolEvaluator>} PoolEvaluator */
  /** @type {PoolEvaluator | null} */
  let pool = null;
  let started = false;
  let gaveUp = false;
  const inlineRate = { work: 0, ms: 0, calls: 0 };
  const trial = { work: 0, ms: 0, calls: 0 };
  /** @param {boolean} help */
  const start = (help) => {
    started = true;
    pool = createPoolEvaluator({ engine, model, simulation, workers, evaluationTimeout, retries, inlineUntilWarm: help });
    return pool;
  };

  /**
   * Only called while there is a pool.
   * @param {number[][]} chromosomes
   * @param {{ signal?: AbortSignal }} [options]
   */
  async function onPool(chromosomes, options) {
    // warm before the generation: it ran on workers alone
    const warm = /** @type {PoolEvaluator} */ (pool).warm;
    const t0 = performance.now();
    const results = await /** @type {PoolEvaluator} */ (pool).evaluate(chromosomes, options);
    if (warm && inlineRate.ms > 0) {
      trial.work += work(results);
      trial.ms += performance.now() - t0;
      trial.calls += 1;
      if (trial.calls >= TRIAL_GENERATIONS && trial.ms >= TRIAL_MS) {
        const slower = trial.work / trial.ms < KEEP_ABOVE * (inlineRate.work / inlineRate.ms);
        if (slower) {
          gaveUp = true;
          const p = /** @type {PoolEvaluator} */ (pool);
          pool = null;
          await p.close();
        }
        inlineRate.ms = 0; // judged once
      }
    }
    return results;
  }

  return {
    workers,
    get started() { return started; },
    get mode() { return pool ? 'workers' : gaveUp ? 'inline again' : 'inline'; },
    async evaluate(chromosomes, options) {
      if (pool) return onPool(chromosomes, options);
      const t0 = performance.now();
      let results;
      try {
        results = await inline.evaluate(chromosomes);
      } catch (e) {
        // A trap: this thread's engine may be corrupt, and only a worker can
        // start a clean one. The generation goes to the workers, which
        // re-run the individual that trapped (and fail it if it traps again).
        if (!isEngineTrap(/** @type {any} */ (e)?.cause)) throw e;
        gaveUp = false;
        const fresh = start(false);
        inlineRate.ms = 0; // no comparison: inline is no longer an option
        return fresh.evaluate(chromosomes, options);
      }
      const ms = performance.now() - t0;
      inlineRate.work += work(results);
      inlineRate.ms += ms;
      inlineRate.calls += 1;
      if (!started && (generations - inlineRate.calls) * (inlineRate.ms / inlineRate.calls) > startAfterMs) start(true);
      return results;
    },
    async close() {
      await pool?.close();
    },
  };
}
