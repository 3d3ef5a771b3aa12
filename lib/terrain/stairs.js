// Stairs up and down: a flight of 3–5 steps up, a landing, 3–5 steps
// down, a landing, and again. The step height and depth are fixed; the
// seed chooses the number of steps of each flight and the landings' lengths.

export const name = 'stairs';

export const DEFAULTS = Object.freeze({ stepHeight: 0.1, stepDepth: 0.3 });

export const DESCRIPTION = 'flights of 3–5 steps up and down (`stepHeight` × `stepDepth`), landings between';

/** What the skeleton schema says of it, and of each size (m; its default is DEFAULTS' in body lengths). */
export const SUMMARY = 'flights of 3-5 steps up, a landing, 3-5 down, a landing (so the ground may go below where it started)';
export const PARAMS = Object.freeze({
  stepHeight: 'm',
  stepDepth: 'm',
});

/**
 * @param {{ stepHeight: number, stepDepth: number }} params
 * @param {import('./index.js').Frame} frame
 * @param {import('../support/random.js').Random} random
 * @param {ReturnType<import('./path.js').createPath>} p
 */
export function generate({ stepHeight, stepDepth }, frame, random, p) {
  let up = true;
  while (p.x < frame.end) {
    flight(p, 3 + random.int(3), up ? stepHeight : -stepHeight, stepDepth);
    p.flat(frame.L * random.uniform(0.5, 1));
    up = !up;
  }
  return { obstacles: [] };
}

/**
 * `n` steps, each a wall of `dy` then a tread of `depth`.
 * @param {ReturnType<import('./path.js').createPath>} p
 * @param {number} n
 * @param {number} dy
 * @param {number} depth
 */
export function flight(p, n, dy, depth) {
  for (let i = 0; i < n; i++) p.wall(dy).flat(depth);
}
