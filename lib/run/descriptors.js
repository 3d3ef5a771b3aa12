// Behaviour descriptors for MAP-Elites: which numbers place an individual in
// the archive. A descriptor spec names the measures, their ranges and bins
// (configuration, not code: `config.mapElites.descriptor`). The archive
// (lib/optimizers/map-elites/) sees only the spec's shape and the numbers;
// what each name measures is the run's, here.
//
// Two kinds of measure. Gait measures (lib/gait/descriptors.js: upright,
// contact, tilt) are behaviour: they are computed during the simulation,
// wherever it runs, from the gait metrics of lib/gait/metrics.js, and travel back in
// the result's `descriptor` (worker threads and Redis workers carry it:
// lib/node/evaluation/result-packing.js). Main-thread measures (time,
// progress) are computed here from what every result carries; a controller's
// own (the open loop's drive) from its genes, by the kind that owns them
// (lib/controllers/). They describe outcome and controller rather than
// motion, and stay for runs that want them. Body measures (lib/creature/body.js: legRatio, massRatio)
// describe an evolving body; the simulation, which builds that body,
// computes them too.
import { CONTROLLER_MEASURES } from '../controllers/index.js';
import { GAIT_MEASURES } from '../gait/descriptors.js';
import { BODY_MEASURES } from '../creature/body.js';
import { checkDescriptorSpec } from '../optimizers/map-elites/descriptor-spec.js';

/**
 * @typedef {object} Measure
 * @property {string} description
 * @property {[number, number]} range  its natural span (the default range in a spec)
 * @property {(chromosome: ArrayLike<number>, result: import('./evaluator.js').EvaluationResult,
 *   context: { maxSteps: number, fitnessWeights: Record<string, number> }) => number} [measure]
 *   computes it on the main thread; absent: only the simulation can (the result's `descriptor`)
 * @property {boolean} [fromResult]  computed during the simulation and delivered in `descriptor`
 */

/** @type {Readonly<Record<string, Measure>>} */
const MAIN_THREAD_MEASURES = Object.freeze({
  time: {
    description: 'share of the simulation the individual used: its time to the goal, to a fall of the head, or all of it',
    range: [0, 1],
    measure: (c, r, ctx) => r.steps / ctx.maxSteps,
  },
  progress: {
    description: "furthest head progress as a share of the goal distance (the report's distance term over its goal weight)",
    range: [0, 1],
    measure: (c, r, ctx) => (typeof r.fitness.distance === 'number' && ctx.fitnessWeights.goal > 0 ? r.fitness.distance / ctx.fitnessWeights.goal : NaN),
  },
});

/** Every measure a spec may name. */
/** @type {Readonly<Record<string, Measure>>} */
export const MEASURES = Object.freeze({
  ...Object.fromEntries(Object.entries(GAIT_MEASURES).map(([name, m]) => [name, { description: m.description, range: m.range, fromResult: true }])),
  ...Object.fromEntries(Object.entries(BODY_MEASURES).map(([name, m]) => [name, { description: m.description, range: m.range, fromResult: true }])),
  ...MAIN_THREAD_MEASURES,
  ...Object.fromEntries(Object.entries(CONTROLLER_MEASURES).map(([name, m]) => [name, { description: m.description, range: m.range, measure: m.measure }])),
});

/**
 * The default behaviour space: how much of the time the creature stays up
 * against how far its torso turns. Walking (up, little turn), lunging (up
 * part of the time, a half turn), crawling (low, little turn) and tumbling
 * (a full turn) land in different places, and both are shares, so the same
 * grid fits every creature. (A creature whose head starts on the ground is
 * always "upright": its archive is one column; give it tilt × contact.)
 * @type {import('../optimizers/map-elites/archive.js').DescriptorSpec}
 */
export const DEFAULT_DESCRIPTOR = Object.freeze({ names: ['upright', 'tilt'], ranges: [[0, 1], [0, 1]], bins: [10, 10] });

/**
 * Checks a descriptor spec against the measures a run can name, filling
 * `ranges` from the measures' own when it is left out. Throws a ConfigError
 * naming the field.
 * @param {unknown} spec
 * @param {{ prefix?: string, file?: string }} [where]
 * @returns {import('../optimizers/map-elites/archive.js').DescriptorSpec}
 */
export const resolveDescriptorSpec = (spec, where = {}) => checkDescriptorSpec(spec, { ...where, measures: MEASURES });

/**
 * The function that places an individual: the result's own `descriptor`
 * when the simulation supplied one, else the spec's measures computed here.
 * @param {import('../optimizers/map-elites/archive.js').DescriptorSpec} spec
 * @param {{ maxSteps: number, fitnessWeights: Record<string, number> }} context
 * @returns {(chromosome: ArrayLike<number>, result: import('./evaluator.js').EvaluationResult) => number[]}
 */
export function createDescriber(spec, context) {
  const measures = spec.names.map((name) => MEASURES[name]);
  return (chromosome, result) => {
    const given = result?.descriptor;
    return measures.map((m, i) => {
      if (m.measure) return m.measure(chromosome, result, context);
      // a gait measure: the simulation's (NaN when it did not supply one,
      // e.g. a failed evaluation, which the archive then leaves out)
      return Array.isArray(given) && Number.isFinite(given[i]) ? given[i] : NaN;
    });
  };
}
