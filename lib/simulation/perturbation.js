// Seeded disturbances, for measuring how robust a gait is and for breeding
// robust ones. Each trial draws:
// - a push on the torso at a uniform time in [pushFrom, pushTo] s (0.5–3 s:
//   the calibration walkers cover the course in 2.3–3.6 s, so the push
//   lands while they walk), forwards or backwards with equal odds, of an
//   impulse that would change the whole creature's speed by
//   push × √(g × size) (its own speed scale: a size-s pendulum's), horizontal;
// - the ground's friction scaled by a uniform factor in [1 − friction,
//   1 + friction] (±30%). Both engines mix friction as √(f_ground × f_bone),
//   so the ground's coefficient is scaled by the factor squared: every
//   contact's friction then changes by the factor itself.
// Unevenness of the ground is left to the terrain work (issue 16).
import { createRandom } from '../support/random.js';
import { creatureSize, gravityOf } from '../creature/scale.js';
import { ConfigError } from '../support/errors.js';
import { LIBRARY_LIMITS, whose, shown } from '../support/limits.js';
import { brief } from '../support/brief.js';

/**
 * @typedef {object} Perturbation  one trial's disturbances (plain data)
 * @property {number} pushStep      the step before which the push is applied
 * @property {[number, number]} pushImpulse  N·s on the torso, at its centre
 * @property {number} frictionScale  factor on every contact's friction
 */

export const PERTURBATION_DEFAULTS = Object.freeze({
  /** s: the earliest and latest time of the push */
  pushFrom: 0.5,
  pushTo: 3,
  /** the push's change of the whole creature's speed, in units of √(g × size) */
  push: 0.1,
  /** the largest relative change of the contact friction */
  friction: 0.3,
});

/** Streams of disturbances: training (--perturb-train) and replay (--perturb) never share draws. */
const STREAMS = Object.freeze({ train: 0x7a1e5eed, replay: 0x0bad5eed });

/**
 * Draws `trials` disturbances for a creature.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {{ trials: number, seed: number, timeStep: number, stream?: 'train' | 'replay' }} options
 * @returns {Perturbation[]}
 */
export function drawPerturbations(model, { trials, seed, timeStep, stream = 'train' }) {
  // every entry point but simulate()'s own options held this, and a billion trials is a billion objects
  const most = LIBRARY_LIMITS.perturbTrain;
  if (!(Number.isInteger(trials) && trials >= 0 && trials <= most)) {
    throw new ConfigError(`expected an integer in [0, ${shown(most)}] trials (${whose(LIBRARY_LIMITS)}), found ${brief(trials)}`, { path: stream === 'train' ? 'perturbTrain.trials' : 'trials' });
  }
  const random = createRandom((seed ^ STREAMS[stream]) >>> 0);
  const { pushFrom, pushTo, push, friction } = PERTURBATION_DEFAULTS;
  const dv = push * Math.sqrt(gravityOf(model) * creatureSize(model));
  /** @type {Perturbation[]} */
  const out = [];
  for (let t = 0; t < trials; t++) {
    const time = random.uniform(pushFrom, pushTo);
    const direction = random.next() < 0.5 ? -1 : 1;
    const frictionScale = random.uniform(1 - friction, 1 + friction);
    out.push({ pushStep: Math.round(time / timeStep), pushImpulse: [direction * model.mass * dv, 0], frictionScale });
  }
  return out;
}
