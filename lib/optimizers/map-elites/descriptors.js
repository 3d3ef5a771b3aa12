// Behaviour descriptors for MAP-Elites: which numbers place an individual in
// the archive. A descriptor spec names the measures, their ranges and bins
// (configuration, not code: `config.mapElites.descriptor`).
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
import { ConfigError } from '../../support/errors.js';
import { CONTROLLER_MEASURES } from '../../controllers/index.js';
import { GAIT_MEASURES } from '../../gait/descriptors.js';
import { brief } from '../../support/brief.js';
import { BODY_MEASURES } from '../../creature/body.js';

/**
 * @typedef {object} Measure
 * @property {string} description
 * @property {[number, number]} range  its natural span (the default range in a spec)
 * @property {(chromosome: ArrayLike<number>, result: import('../../run/evaluator.js').EvaluationResult,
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
 * @type {import('./archive.js').DescriptorSpec}
 */
export const DEFAULT_DESCRIPTOR = Object.freeze({ names: ['upright', 'tilt'], ranges: [[0, 1], [0, 1]], bins: [10, 10] });

/** Largest archive a spec may ask for (cells). */
export const MAX_CELLS = 1_000_000;

/**
 * Checks a descriptor spec, filling `ranges` from the measures' own when it
 * is left out. Throws a ConfigError naming the field.
 * @param {unknown} spec
 * @param {{ prefix?: string, file?: string }} [where]
 * @returns {import('./archive.js').DescriptorSpec}
 */
export function resolveDescriptorSpec(spec, { prefix = 'descriptor', file } = {}) {
  const s = /** @type {any} */ (spec);
  const fail = (path, message) => { throw new ConfigError(message, { path: `${prefix}${path}`, file }); };
  if (!s || typeof s !== 'object' || Array.isArray(s)) fail('', 'expected an object { names, ranges, bins }');
  for (const k of Object.keys(s)) if (!['names', 'ranges', 'bins'].includes(k)) fail(`.${k}`, 'unknown option (known: names, ranges, bins)');
  const { names } = s;
  if (!Array.isArray(names) || names.length === 0 || names.length > 8) fail('.names', 'expected 1 to 8 measure names');
  names.forEach((name, k) => {
    if (typeof name !== 'string' || !MEASURES[name]) {
      fail(`.names[${k}]`, `unknown measure ${brief(name)} (known: ${Object.keys(MEASURES).join(', ')})`);
    }
  });
  const ranges = s.ranges ?? names.map((name) => MEASURES[name].range);
  if (!Array.isArray(ranges) || ranges.length !== names.length) fail('.ranges', `expected ${names.length} ranges, one per name`);
  ranges.forEach((r, k) => {
    if (!Array.isArray(r) || r.length !== 2 || !r.every(Number.isFinite) || !(r[0] < r[1])) fail(`.ranges[${k}]`, `expected [low, high] with low < high, found ${brief(r)}`);
  });
  const { bins } = s;
  if (!Array.isArray(bins) || bins.length !== names.length) fail('.bins', `expected ${names.length} bin counts, one per name`);
  bins.forEach((b, k) => { if (!Number.isInteger(b) || b < 1 || b > 10_000) fail(`.bins[${k}]`, `expected an integer in [1, 10000], found ${brief(b)}`); });
  const cells = bins.reduce((a, b) => a * b, 1);
  if (cells > MAX_CELLS) fail('.bins', `expected at most ${MAX_CELLS} cells in all, found ${cells}`);
  return { names: names.slice(), ranges: ranges.map((r) => [r[0], r[1]]), bins: bins.slice() };
}

/**
 * The function that places an individual: the result's own `descriptor`
 * when the simulation supplied one, else the spec's measures computed here.
 * @param {import('./archive.js').DescriptorSpec} spec
 * @param {{ maxSteps: number, fitnessWeights: Record<string, number> }} context
 * @returns {(chromosome: ArrayLike<number>, result: import('../../run/evaluator.js').EvaluationResult) => number[]}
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
