// Smooth seeded hills: crests and troughs alternate at a random spacing
// around half a wavelength, each of a random height up to the amplitude,
// joined by half cosines (level at every crest and trough, so the slope is
// continuous). The first hill rises from the level runway.

import { cos } from '../math/index.js';

export const name = 'hills';

/** Defaults, in body lengths L (bodyLength(model)). */
export const DEFAULTS = Object.freeze({ amplitude: 0.1, wavelength: 2 });

export const DESCRIPTION = 'smooth seeded hills: crest and trough heights up to `amplitude`, about `wavelength` apart';

/** What the skeleton schema says of it, and of each size (m; its default is DEFAULTS' in body lengths). */
export const SUMMARY = 'smooth seeded hills';
export const PARAMS = Object.freeze({
  amplitude: 'the largest crest or trough height, m',
  wavelength: 'about twice the crest-to-trough spacing, m',
});

/** Segments per metre of hill are chosen so that a segment is at most this share of L. */
const RESOLUTION = 1 / 8;

/**
 * @param {{ amplitude: number, wavelength: number }} params  m
 * @param {import('./index.js').Frame} frame
 * @param {import('../support/random.js').Random} random
 * @param {ReturnType<import('./path.js').createPath>} path  a path at (start, 0)
 */
export function generate({ amplitude, wavelength }, frame, random, path) {
  const p = path;
  let sign = random.next() < 0.5 ? 1 : -1;
  while (p.x < frame.end) {
    const span = (wavelength / 2) * random.uniform(0.75, 1.25);
    const last = p.x + span >= frame.end;
    const h1 = last ? 0 : sign * amplitude * random.uniform(0.5, 1);
    hump(p, span, h1, frame.L * RESOLUTION);
    sign = -sign;
  }
  return { obstacles: [] };
}

/**
 * A half cosine from the path's height to h1 over `span`.
 * @param {ReturnType<import('./path.js').createPath>} p
 * @param {number} span
 * @param {number} h1
 * @param {number} maxSegment
 */
export function hump(p, span, h1, maxSegment) {
  const x0 = p.x, h0 = p.y;
  const n = Math.max(4, Math.ceil(span / maxSegment));
  for (let i = 1; i <= n; i++) {
    const t = i / n;
    p.lineTo(x0 + span * t, h0 + (h1 - h0) * (1 - cos(Math.PI * t)) / 2);
  }
}
