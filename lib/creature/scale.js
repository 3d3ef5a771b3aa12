// The creature's own length and time scales, so that what reads them (genes,
// inputs, pushes, target speeds) means the same on a 20 cm mudfish and a
// 1.8 m human: no setting is tuned per preset.
import { bodyLength } from './skeleton.js';

/**
 * The creature's size: the larger side of the box around its drawn pose
 * (bones and head), m.
 * @param {import('./skeleton.js').SkeletonModel} model
 */
export const creatureSize = (model) => bodyLength(model);

/**
 * Gravity's magnitude in the creature's world, m/s² (10 in a world without gravity, so times stay finite).
 * @param {import('./skeleton.js').SkeletonModel} model
 */
export function gravityOf(model) {
  const g = Math.hypot(model.world.gravity[0], model.world.gravity[1]);
  return g > 0 ? g : 10;
}

/**
 * The creature's natural time, √(size / g), s: a pendulum of its size swings
 * with a period of 2π of these.
 * @param {import('./skeleton.js').SkeletonModel} model
 */
export function naturalTime(model) {
  return Math.sqrt(creatureSize(model) / gravityOf(model));
}
