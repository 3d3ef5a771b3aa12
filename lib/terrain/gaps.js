// Pits in level ground: vertical sides, a flat bottom, `width` wide and
// `depth` deep, with 1–2 body lengths of ground between them (seeded).

export const name = 'gaps';

export const DEFAULTS = Object.freeze({ width: 0.25, depth: 0.25 });

export const DESCRIPTION = 'pits `width` wide and `depth` deep, 1–2 L apart';

/** What the skeleton schema says of it, and of each size (m; its default is DEFAULTS' in body lengths). */
export const SUMMARY = 'pits in level ground, 1-2 body lengths apart';
export const PARAMS = Object.freeze({
  width: 'm',
  depth: 'm',
});

/**
 * @param {{ width: number, depth: number }} params
 * @param {import('./index.js').Frame} frame
 * @param {import('../support/random.js').Random} random
 * @param {ReturnType<import('./path.js').createPath>} p
 */
export function generate({ width, depth }, frame, random, p) {
  while (p.x < frame.end) {
    pit(p, width, depth);
    p.flat(frame.L * random.uniform(1, 2));
  }
  return { obstacles: [] };
}

/** @param {ReturnType<import('./path.js').createPath>} p @param {number} width @param {number} depth */
export function pit(p, width, depth) {
  p.wall(-depth).flat(width).wall(depth);
}
