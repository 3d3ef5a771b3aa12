// Stumps on level ground: blocks `height` tall and `width` wide, 1–2 body
// lengths apart (seeded). Each is an obstacle of its own, so that contact
// with it can be told from contact with the ground (the obstacles task).

export const name = 'stumps';

export const DEFAULTS = Object.freeze({ height: 0.1, width: 0.1 });

export const DESCRIPTION = 'stumps (obstacles) `height` tall and `width` wide, 1–2 L apart';

/** What the skeleton schema says of it, and of each size (m; its default is DEFAULTS' in body lengths). */
export const SUMMARY = 'obstacles on level ground, 1-2 body lengths apart';
export const PARAMS = Object.freeze({
  height: 'm',
  width: 'm',
});

/**
 * @param {{ height: number, width: number }} params
 * @param {import('./index.js').Frame} frame
 * @param {import('../support/random.js').Random} random
 * @param {ReturnType<import('./path.js').createPath>} p
 */
export function generate({ height, width }, frame, random, p) {
  const obstacles = [];
  while (p.x < frame.end) {
    obstacles.push(stump(p, height, width));
    p.flat(frame.L * random.uniform(1, 2));
  }
  return { obstacles };
}

/**
 * A stump standing on the path where it is, and the level ground under it.
 * @param {ReturnType<import('./path.js').createPath>} p
 * @param {number} height
 * @param {number} width
 * @returns {number[]} the stump's outline, left to right, feet on the ground
 */
export function stump(p, height, width) {
  const x = p.x, y = p.y;
  p.flat(width);
  return [x, y, x, y + height, x + width, y + height, x + width, y];
}
