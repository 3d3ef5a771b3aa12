// What a controller may know of a creature beyond its drawn model: its scales
// and its limbs. The run works these out here and hands them to the
// controller it creates, so that controllers import no creature code and a
// new kind reads the body through one documented object.
import { creatureSize, gravityOf, naturalTime } from './scale.js';
import { findLegs, mirroredLimbs } from './legs.js';

/**
 * @typedef {object} BodyFacts
 * @property {number} size  m: the larger side of the box around the drawn pose (scale.js)
 * @property {number} gravity  m/s²: gravity's magnitude (10 without gravity)
 * @property {number} naturalTime  s: √(size / g)
 * @property {import('./legs.js').Legs} legs  its legs and girdles, found by shape (legs.js)
 * @property {[number[], number[]][]} mirroredLimbs  the mirrored limbs outside the legs
 */

const cache = new WeakMap();

/**
 * A creature's facts for its controller, cached: every evaluation creates one.
 * Legs are found only when a controller reads them.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @returns {BodyFacts}
 */
export function bodyFacts(model) {
  let facts = cache.get(model);
  if (!facts) {
    facts = Object.freeze({
      size: creatureSize(model),
      gravity: gravityOf(model),
      naturalTime: naturalTime(model),
      get legs() { return findLegs(model); },
      get mirroredLimbs() { return mirroredLimbs(model); },
    });
    cache.set(model, facts);
  }
  return facts;
}
