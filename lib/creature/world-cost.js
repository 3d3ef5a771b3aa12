// What the creature on its ground asks of the physics before its first step
// (lib/terrain/broad-phase.js): how many segments of ground a body may meet
// at one place, and how many pairs of boxes the engine builds at once. Both
// bound work that no other limit does: a polyline of 20,000 points within the
// coordinates, or hills of the smallest wavelength, stack thousands of
// segments over one x, and the engine's first step then pairs each with every
// other (quadratic in the points, and a trap past its memory).
import { segmentBoxes, extentBoxes, allBoxes, overlaps, BOX_MARGIN } from '../terrain/broad-phase.js';
import { whose, shown } from '../support/limits.js';
import { cos, sin } from '../math/index.js';

/**
 * @typedef {object} WorldCost
 * @property {number} deepest  the most segments of ground (obstacles included) within BOX_MARGIN of one x
 * @property {number} at       that x
 * @property {number} pairs    pairs of shapes (segments, bodies) whose fattened boxes overlap in x
 */

/** x-extents of the creature's bodies: its bones' boxes and its head. @param {import('./skeleton.js').SkeletonModel} model */
function bodyExtents(model) {
  const out = model.bones.map((b) => {
    const half = Math.abs(cos(b.angle)) * b.halfLength + Math.abs(sin(b.angle)) * b.halfWidth;
    return /** @type {[number, number]} */ ([b.x - half, b.x + half]);
  });
  out.push([model.head.x - model.head.radius, model.head.x + model.head.radius]);
  return out;
}

/**
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {import('../terrain/index.js').Terrain} terrain
 * @returns {WorldCost}
 */
export function worldCost(model, terrain) {
  const ground = allBoxes([segmentBoxes(terrain.ground), ...terrain.obstacles.map(segmentBoxes)]);
  const { deepest, at } = overlaps(ground);
  const { pairs } = overlaps(allBoxes([ground, extentBoxes(bodyExtents(model))]));
  return { deepest, at, pairs };
}

/**
 * Why the creature on this terrain would cost the physics more than the
 * limits allow, or null.
 * @param {WorldCost} cost
 * @param {{ groundDensity: number, worldPairs: number, profile?: string } | import('../support/limits.js').Limits} limits  BUILD_COST's (skeleton.js) or a profile's
 * @param {{ what: string, path: string, user: boolean }} where  the ground as the message names it
 * @returns {{ message: string, path: string } | null}
 */
export function worldCostProblem(cost, limits, { what, path, user }) {
  const of = limits.profile ? ` (${whose(/** @type {any} */ (limits))})` : '';
  if (cost.deepest > limits.groundDensity) {
    const fix = user ? 'spread its points out in x, or stack fewer walls at one x' : 'make its features larger (wavelength, step depth, widths) or fewer';
    return {
      path,
      message: `expected at most ${shown(limits.groundDensity)} segments of ground within ${BOX_MARGIN} m of one x${of}: a body there meets each of them every step, `
        + `found ${shown(cost.deepest)} at x = ${+cost.at.toFixed(3)} in ${what}; ${fix}`,
    };
  }
  if (cost.pairs > limits.worldPairs) {
    return {
      path,
      message: `expected at most ${shown(limits.worldPairs)} pairs of shapes whose boxes overlap in x${of}: the physics pairs every one of them as it builds the world, `
        + `found ${shown(cost.pairs)} in ${what} and the creature's bodies; use fewer points, or smaller bones`,
    };
  }
  return null;
}
