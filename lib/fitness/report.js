// The reference report's fitness, term by term. Every term is reported on
// its own so that a user sees why an individual scored what it did. This is
// the `report` profile: the default, and bit-identical to the first wave's
// runs (test/golden/determinism.json pins one), so its arithmetic is its own
// rather than a weighted sum of the term library's terms.

/** @typedef {{ goal: number, backtrack: number, headContact: number, time: number }} FitnessWeights */

/** @type {Readonly<FitnessWeights>} */
export const DEFAULT_FITNESS_WEIGHTS = Object.freeze({
  goal: 100000,       // score of a head that reaches the goal line
  backtrack: 0.25,    // times the distance the head ended behind its maximum (same scale)
  headContact: 5000,  // subtracted once when the head touches the ground
  time: 0.01,         // subtracted per physics step taken
});

/**
 * @typedef {object} FitnessTerms
 * @property {number} total
 * @property {number} distance     maximum head progress, scaled: the goal line scores `goal`
 * @property {number} backtrack    <= 0
 * @property {number} headContact  0 or -headContact
 * @property {number} time         <= 0
 */

/**
 * @param {object} outcome
 * @param {number} outcome.maxDistance    furthest head progress towards the goal, m (>= 0)
 * @param {number} outcome.finalDistance  head progress at the end, m
 * @param {boolean} outcome.headTouched
 * @param {number} outcome.steps          physics steps taken
 * @param {number} goalDistance  m
 * @param {FitnessWeights} [weights]
 * @returns {FitnessTerms}
 */
export function computeFitness({ maxDistance, finalDistance, headTouched, steps }, goalDistance, weights = DEFAULT_FITNESS_WEIGHTS) {
  const scale = weights.goal / goalDistance;
  // Progress past the goal line does not score more: the run ends there, and
  // the time term alone separates fast from slow finishers.
  const distance = Math.min(maxDistance, goalDistance) * scale;
  // `0 - x` rather than `-x`: a zero term is +0, never -0, which JSON would
  // silently turn into +0 and so break exact replay comparison.
  const backtrack = 0 - weights.backtrack * (maxDistance - finalDistance) * scale;
  const headContact = headTouched ? 0 - weights.headContact : 0;
  const time = 0 - weights.time * steps;
  return { total: distance + backtrack + headContact + time, distance, backtrack, headContact, time };
}

/**
 * Fitness given to an individual whose evaluation failed (the engine threw,
 * or the simulation blew up): below a creature that hits its head on the last
 * step after backtracking a whole goal length, and finite so that it survives
 * JSON and roulette arithmetic. The run loop also caps it at the worst
 * successful fitness of the generation, so a failure never outranks a success.
 * @param {FitnessWeights} [weights]
 * @param {number} maxSteps
 */
export function failedFitness(maxSteps, weights = DEFAULT_FITNESS_WEIGHTS) {
  const time = -weights.time * maxSteps;
  const headContact = -weights.headContact;
  const backtrack = -2 * weights.backtrack * weights.goal;
  return { total: headContact + time + backtrack, distance: 0, backtrack, headContact, time };
}

/**
 * The `report` profile (see lib/fitness/index.js for the profile contract):
 * head progress towards the goal line, less backtracking, head contact and
 * time. An evaluation ends at head contact or at the goal line.
 * @type {import('./index.js').FitnessProfile}
 */
export const reportProfile = Object.freeze({
  name: 'report',
  label: "the reference report's",
  terms: Object.freeze(['total', 'distance', 'backtrack', 'headContact', 'time']),
  weights: DEFAULT_FITNESS_WEIGHTS,
  needs: Object.freeze({}),
  createScorer(model, w) {
    const goal = model.goal.distance;
    const weights = /** @type {FitnessWeights} */ (/** @type {unknown} */ (w));
    return {
      observe: (m) => m.headTouched || m.goalReached,
      finish: (m) => computeFitness({ maxDistance: m.maxDistance, finalDistance: m.distance, headTouched: m.headTouched, steps: m.step }, goal, weights),
    };
  },
  failed: (w, { maxSteps }) => failedFitness(maxSteps, /** @type {FitnessWeights} */ (/** @type {unknown} */ (w))),
  goalLevel: (weights) => weights.goal,
  goalIsLevel: true,
});
