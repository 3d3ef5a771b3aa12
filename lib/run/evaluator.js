// The evaluator seam: `evaluate(chromosomes) → results`. The GA loop does not
// know whether individuals run here, on worker threads or elsewhere; every
// implementation returns results in the order of its input.
//
// Faults are handled the same way everywhere, so that a run gives the same
// results on the main thread and on any number of workers: an engine that
// throws fails that individual (the failed fitness and an `engine-error: …`
// text), it is run again up to `retries` times, and the generation goes on.
import { simulate } from '../simulation/simulate.js';
import { failedTerms } from '../fitness/index.js';
import { ConfigError, EngineError } from '../support/errors.js';
import { brief } from '../support/brief.js';

/**
 * @typedef {object} EvaluationResult
 * @property {import('../fitness/index.js').FitnessTerms} fitness
 * @property {number} steps
 * @property {boolean} goalReached
 * @property {boolean} headTouched
 * @property {number} [distance]  m: the head's distance from its start at the end (the simulation's
 *   finalDistance; none when the evaluation failed before it measured one), for the generation's spread
 * @property {string} [failed]
 * @property {unknown} [error]  not enumerable: what an inline evaluation threw, if it did
 * @property {number[]} [descriptor]  the individual's behaviour, for optimizers that keep an archive of them
 */

/**
 * @typedef {object} Evaluator
 * @property {(chromosomes: number[][], options?: { signal?: AbortSignal }) => Promise<EvaluationResult[]>} evaluate
 *   results in input order; may reject early when the signal aborts
 * @property {() => Promise<void>} close
 */

/** Re-runs of a failed individual after its first failure, before it is marked failed. */
export const DEFAULT_RETRIES = 2;

/**
 * Whether an error is a WebAssembly trap: the engine's compiled code failed
 * in the middle of a call, so its memory may hold half-updated state. Any
 * other throw comes from JavaScript between engine calls, and simulate() has
 * destroyed the world it was building, so the engine is as good as before.
 * @param {unknown} e
 */
export function isEngineTrap(e) {
  return typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;
}

/**
 * The `failed` text of an evaluation that threw. Identical on every thread
 * for the same error, which is what makes inline and pooled runs compare.
 * @param {unknown} e
 */
export function engineErrorText(e) {
  const message = e instanceof Error ? e.message : String(e);
  const named = e instanceof Error && e.name && e.name !== 'Error' ? `${e.name}: ${message}` : message;
  return `engine-error: ${named.split('\n')[0]}`.slice(0, 300);
}

/**
 * The result recorded for an individual whose evaluation failed.
 * @param {{ maxSteps: number, fitness?: any, fitnessWeights?: Record<string, number> }} simulation
 * @param {string} failed  why, e.g. `engine-error: …`
 * @returns {EvaluationResult}
 */
export function failedResult(simulation, failed) {
  return { fitness: failedTerms(simulation), steps: 0, goalReached: false, headTouched: false, failed };
}

/**
 * What is wrong with a `retries` value, or null.
 * @param {unknown} retries
 */
export function retriesProblem(retries) {
  return typeof retries === 'number' && Number.isInteger(retries) && retries >= 0 ? null : 'expected an integer >= 0 (re-runs of a failed individual)';
}

/**
 * The distance walked, as a result carries it: only when it is a number of
 * metres (an exploded simulation measures NaN), so that every evaluator,
 * whatever crosses its threads, gives the same result.
 * @param {number | undefined} finalDistance
 */
export const finiteDistance = (finalDistance) => (Number.isFinite(finalDistance) ? { distance: finalDistance } : {});

// A behaviour descriptor, when the simulation measured one, rides along for
// MAP-Elites (as it does across threads in result-packing.js).
/** @param {import('../simulation/simulate.js').SimulationResult & { descriptor?: number[] }} r @returns {EvaluationResult} */
const pick = ({ fitness, steps, goalReached, headTouched, finalDistance, failed, descriptor }) => ({
  fitness, steps, goalReached, headTouched, ...finiteDistance(finalDistance), ...(failed ? { failed } : {}), ...(descriptor ? { descriptor } : {}),
});

/**
 * Evaluates on the calling thread, one after another. It cannot be stopped
 * mid-generation (the simulation is synchronous) and has no time limit.
 *
 * A WebAssembly trap stops it with an EngineError instead of failing the
 * individual: the trapped engine may be corrupt, and a thread cannot load a
 * second, clean copy of an adapter that loads its WASM once per process
 * (box2d-wasm does). Continuing would let a corrupt engine decide the rest of
 * the run. Worker threads survive traps: the pool replaces the thread.
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {object} simulationOptions
 * @param {{ retries?: number }} [options]  re-runs of an individual whose engine threw (DEFAULT_RETRIES)
 * @returns {Evaluator}
 */
export function createInlineEvaluator(engine, model, simulationOptions, { retries = DEFAULT_RETRIES } = {}) {
  const problem = retriesProblem(retries);
  if (problem) throw new ConfigError(`${problem}, found ${brief(retries)}`, { path: 'retries' });
  /** @param {number[]} c @param {number} index */
  const evaluateOne = (c, index) => {
    let error;
    for (let run = 0; run <= retries; run++) {
      try {
        return pick(simulate(engine, model, c, simulationOptions));
      } catch (e) {
        if (isEngineTrap(e)) {
          throw new EngineError(`the engine trapped on individual ${index} (${engineErrorText(e).slice('engine-error: '.length)}) and may be corrupt; `
            + 'the main thread cannot reload it: evaluate on worker threads (workers >= 2), which replace a trapped engine', { path: 'engine', cause: e });
        }
        error = e;
      }
    }
    // The error rides along, not enumerable (it is not part of the result):
    // a caller that must send the result somewhere it cannot go can raise it.
    // every simulation's options carry its maxSteps (simulationOptions in config.js)
    return Object.defineProperty(failedResult(/** @type {{ maxSteps: number }} */ (simulationOptions), engineErrorText(error)), 'error', { value: error });
  };
  return {
    async evaluate(chromosomes) {
      return chromosomes.map(evaluateOne);
    },
    async close() {},
  };
}
