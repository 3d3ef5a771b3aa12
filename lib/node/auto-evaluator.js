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
import { createInlineEvaluator, isEngineTrap } from '../evaluator.js';
import { createPoolEvaluator } from './pool-evaluator.js';

/**
 * Inline time still to come, in ms, above which a run starts its workers.
 * The price of starting them on a machine whose cores the run already uses
 * is the loading's share of those cores, measured at 0.1-0.3 s on the 2-core
 * VM; at the 1.5× two workers give there, a second of inline work saves a
 * third of a second.
 */
export const START_AFTER_MS = 1000;

/**
 * @param {object} options
 * @param {import('../physics-adapter.js').Engine & { specifier?: string }} options.engine
 * @param {import('../skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation
 * @param {number} options.workers     workers to start when it pays
 * @param {number} options.generations generations this evaluator is expected to evaluate
 * @param {number} [options.evaluationTimeout]
 * @param {number} [options.retries]
 * @param {number} [options.startAfterMs]
 * @returns {import('../evaluator.js').Evaluator & { workers: number, readonly started: boolean }}
 */
export function createAutoEvaluator({ engine, model, simulation, workers, generations, evaluationTimeout, retries, startAfterMs = START_AFTER_MS }) {
  const inline = createInlineEvaluator(engine, model, simulation, { retries });
  /** @type {ReturnType<typeof createPoolEvaluator> | null} */
  let pool = null;
  let inlineMs = 0;
  let calls = 0;
  const start = (help) => {
    pool = createPoolEvaluator({ engine, model, simulation, workers, evaluationTimeout, retries, inlineUntilWarm: help });
  };
  return {
    workers,
    get started() { return pool !== null; },
    async evaluate(chromosomes, options) {
      if (pool) return pool.evaluate(chromosomes, options);
      const t0 = performance.now();
      let results;
      try {
        results = await inline.evaluate(chromosomes);
      } catch (e) {
        // A trap: this thread's engine may be corrupt, and only a worker can
        // start a clean one. The generation goes to the workers, which
        // re-run the individual that trapped (and fail it if it traps again).
        if (!isEngineTrap(/** @type {any} */ (e)?.cause)) throw e;
        start(false);
        return pool.evaluate(chromosomes, options);
      }
      inlineMs += performance.now() - t0;
      calls += 1;
      if ((generations - calls) * (inlineMs / calls) > startAfterMs) start(true);
      return results;
    },
    async close() {
      await pool?.close();
    },
  };
}
