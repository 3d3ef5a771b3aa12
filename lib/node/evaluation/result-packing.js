// Evaluation results as fixed-width rows of a Float64Array, so that a
// batch's results cross the thread (or Redis) boundary as numbers: the
// fitness terms in a fixed order, steps, flags, a failure code, the distance
// walked (NaN for none), and the behaviour descriptor if the run has one.
// The width depends on the run's settings (which terms its fitness has, how
// long its descriptor is), so both sides derive the same layout from the
// settings they share.
import { FITNESS_TERMS } from '../../run/replay.js';
import { resolveScoring } from '../../fitness/index.js';

const FAILURES = ['', 'physics-explosion'];

/**
 * @typedef {object} ResultLayout
 * @property {number} width  numbers per result
 * @property {readonly string[]} terms  fitness term names, in packing order (total first)
 * @property {(r: import('../../run/evaluator.js').EvaluationResult, out: Float64Array | number[], o: number) => void} pack
 * @property {(a: Float64Array | number[], o: number) => import('../../run/evaluator.js').EvaluationResult} unpack
 */

/**
 * @param {{ terms?: readonly string[], descriptorLength?: number }} [shape]  the run's fitness terms
 *   (default: the report's) and the length of its behaviour descriptor (default: none)
 * @returns {ResultLayout}
 */
export function resultLayout({ terms = FITNESS_TERMS, descriptorLength = 0 } = {}) {
  const n = terms.length;
  const width = n + 4 + descriptorLength;
  return {
    width,
    terms,
    pack(r, out, o) {
      const f = r.fitness;
      for (let t = 0; t < n; t++) out[o + t] = f[terms[t]];
      out[o + n] = r.steps;
      out[o + n + 1] = (r.goalReached ? 1 : 0) | (r.headTouched ? 2 : 0);
      const code = r.failed ? FAILURES.indexOf(r.failed) : 0;
      // A failure with a text of its own (an engine's error) has no code here.
      // An inline evaluator's result still holds the error it came from: raising
      // that fails the packer's job as the engine's throw itself would have.
      if (code < 0) throw r.error ?? new Error(/** @type {string} */ (r.failed).replace(/^engine-error: /, ''));
      out[o + n + 2] = code;
      // a lane packs simulate()'s own result, which calls it finalDistance
      out[o + n + 3] = r.distance ?? /** @type {any} */ (r).finalDistance ?? NaN;
      for (let d = 0; d < descriptorLength; d++) out[o + n + 4 + d] = r.descriptor?.[d] ?? NaN;
    },
    unpack(a, o) {
      const fitness = /** @type {any} */ ({});
      for (let t = 0; t < n; t++) fitness[terms[t]] = a[o + t];
      /** @type {import('../../run/evaluator.js').EvaluationResult} */
      const r = {
        fitness,
        steps: a[o + n],
        goalReached: (a[o + n + 1] & 1) === 1,
        headTouched: (a[o + n + 1] & 2) === 2,
      };
      if (a[o + n + 2]) r.failed = FAILURES[a[o + n + 2]];
      if (Number.isFinite(a[o + n + 3])) r.distance = a[o + n + 3];
      if (descriptorLength) r.descriptor = Array.from({ length: descriptorLength }, (_, d) => a[o + n + 4 + d]);
      return r;
    },
  };
}

/**
 * The layout of a run with these simulation settings: its fitness
 * profile's terms with its task's, and the behaviour descriptor when the run measures one.
 * @param {{ fitness?: any, task?: string, descriptor?: readonly string[] }} [simulation]
 */
export function layoutFor(simulation) {
  return resultLayout({ terms: resolveScoring(simulation?.fitness, simulation?.task).terms, descriptorLength: simulation?.descriptor?.length ?? 0 });
}
