// Behaviour measures computed from an evaluation's gait metrics: what places
// an individual in MAP-Elites' archive. They are computed where the
// simulation runs (any thread, any machine), from lib/gait/metrics.js's metrics, and
// travel back in the result's `descriptor`. Each is dimensionless and in
// [0, 1], so one range fits every creature whatever its size or mass.

/**
 * @typedef {object} GaitMeasure
 * @property {string} description
 * @property {[number, number]} range
 * @property {(gait: import('./metrics.js').GaitMetrics, model: import('../creature/skeleton.js').SkeletonModel) => number} measure
 */

/** @type {Readonly<Record<string, GaitMeasure>>} */
export const GAIT_MEASURES = Object.freeze({
  upright: {
    description: 'share of the steps with the head at least 60% of its starting height (lib/gait/metrics.js upright)',
    range: [0, 1],
    measure: (g) => g.upright,
  },
  contact: {
    description: "share of the body on the ground: the mean over all bones of each bone's duty factor (0: airborne, 1: every bone drags all the time)",
    range: [0, 1],
    measure: (g, model) => {
      let sum = 0;
      for (const id of Object.keys(g.dutyFactors)) sum += g.dutyFactors[id];
      return model.bones.length ? sum / model.bones.length : 0;
    },
  },
  tilt: {
    description: "the torso's largest rotation from its start, as a share of a full turn (1: a cartwheel or more)",
    range: [0, 1],
    measure: (g) => Math.min(1, g.maxTilt / 360),
  },
});


/**
 * The descriptor of one evaluation: each name's gait measure, NaN for a name
 * that is not one (the main thread computes those: lib/run/descriptors.js).
 * @param {readonly string[]} names
 * @param {import('./metrics.js').GaitMetrics} gait
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @returns {number[]}
 */
export function gaitDescriptor(names, gait, model) {
  return names.map((n) => (Object.hasOwn(GAIT_MEASURES, n) ? GAIT_MEASURES[n].measure(gait, model) : NaN));
}
