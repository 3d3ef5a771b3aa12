// The evaluator seam: `evaluate(chromosomes) → results`. The GA loop does not
// know whether individuals run here, on worker threads or elsewhere; every
// implementation returns results in the order of its input.
import { simulate } from './simulate.js';

/**
 * @typedef {object} EvaluationResult
 * @property {import('./fitness.js').FitnessTerms} fitness
 * @property {number} steps
 * @property {boolean} goalReached
 * @property {boolean} headTouched
 * @property {string} [failed]
 */

/**
 * @typedef {object} Evaluator
 * @property {(chromosomes: number[][], options?: { signal?: AbortSignal }) => Promise<EvaluationResult[]>} evaluate
 *   results in input order; may reject early when the signal aborts
 * @property {() => Promise<void>} close
 */

/**
 * Evaluates on the calling thread, one after another. It cannot be stopped
 * mid-generation (the simulation is synchronous) and has no time limit.
 * @param {import('./physics-adapter.js').Engine} engine
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {object} simulationOptions
 * @returns {Evaluator}
 */
export function createInlineEvaluator(engine, model, simulationOptions) {
  return {
    async evaluate(chromosomes) {
      return chromosomes.map((c) => {
        const { fitness, steps, goalReached, headTouched, failed } = simulate(engine, model, c, simulationOptions);
        return failed ? { fitness, steps, goalReached, headTouched, failed } : { fitness, steps, goalReached, headTouched };
      });
    },
    async close() {},
  };
}
