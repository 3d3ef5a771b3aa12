// The user's own ground: points [x, y] in the skeleton's coordinates, left
// to right (x never decreasing; equal x is a vertical wall), continued
// level beyond both ends.
import { MIN_SEGMENT } from './path.js';

export const name = 'polyline';

/** The user's own ground: it has no seed, and a run cannot put a creature on it by name (lib/terrain/kinds.js). */
export const USER_GROUND = true;
/** What a message calls it. */
export const WORDS = 'a polyline';

export const DEFAULTS = Object.freeze({});

export const DESCRIPTION = 'your own ground: `points` [[x, y], …] left to right, level beyond the ends';

/** What the skeleton schema says of it. */
export const SUMMARY = 'your own ground, continued level beyond its ends';
export const PARAMS = Object.freeze({
  points: Object.freeze({ type: 'array', minItems: 2, items: { $ref: '#/definitions/point' },
    description: "[x, y] in the skeleton's coordinates, left to right (x never decreasing: equal x makes a vertical wall)" }),
});
/** Fields a polyline must have: its points are all it is. */
export const REQUIRED = Object.freeze(['points']);

/**
 * What is wrong with a polyline's points, or null.
 * @param {number[][]} points  already of the schema's shape
 * @returns {{ index: number, message: string } | null}
 */
export function pointsProblem(points) {
  for (let i = 0; i < points.length; i++) {
    if (!points[i].every(Number.isFinite)) return { index: i, message: 'expected two finite numbers' };
    if (i === 0) continue;
    const [x0, y0] = points[i - 1];
    const [x1, y1] = points[i];
    if (x1 < x0) return { index: i, message: `x must not decrease along the polyline (found ${x1} after ${x0}): the ground is a height over x, with vertical walls allowed` };
    if (Math.hypot(x1 - x0, y1 - y0) < MIN_SEGMENT) return { index: i, message: `too close to the point before (at least ${MIN_SEGMENT * 1000} mm apart)` };
  }
  return null;
}

/** @param {{ points: number[][] }} params */
export function generate({ points }) {
  return { ground: points.flat(), obstacles: [] };
}
