// The estimate of what a world costs the physics to build: pairs of boxes
// that overlap in x, and the most boxes over one x, found by one sweep over
// sorted edges. Checked against counting every pair.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { segmentBoxes, extentBoxes, allBoxes, overlaps, BOX_MARGIN } from '../../lib/terrain/broad-phase.js';

/** Every pair, and the deepest point, by brute force. */
function bruteForce(intervals) {
  let pairs = 0;
  for (let i = 0; i < intervals.length; i++) {
    for (let j = i + 1; j < intervals.length; j++) if (intervals[i][0] <= intervals[j][1] && intervals[j][0] <= intervals[i][1]) pairs += 1;
  }
  let deepest = 0;
  for (const [x] of intervals) deepest = Math.max(deepest, intervals.filter(([a, b]) => a <= x && x <= b).length);
  return { pairs, deepest };
}

const fattened = (p) => Array.from({ length: p.length / 2 - 1 }, (_, i) => [p[2 * i] - BOX_MARGIN, p[2 * i + 2] + BOX_MARGIN]);
/** A polyline whose x never decreases: its steps in x (zero for a wall). */
const polyline = fc.array(fc.oneof(fc.constant(0), fc.double({ min: 0, max: 0.5, noNaN: true })), { minLength: 1, maxLength: 60 })
  .map((steps) => { let x = -3; return [x, 0, ...steps.flatMap((d, i) => { x += d; return [x, i % 3]; })]; });
const extents = fc.array(fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: 0, max: 2, noNaN: true })).map(([x, w]) => [x, x + w]), { maxLength: 20 });

describe('the broad-phase estimate', () => {
  it('counts exactly the pairs of fattened boxes that overlap in x, and the most over one x, on random polylines and bodies', () => {
    fc.assert(fc.property(polyline, polyline, extents, (ground, obstacle, bodies) => {
      const got = overlaps(allBoxes([segmentBoxes(ground), segmentBoxes(obstacle), extentBoxes(bodies)]));
      const want = bruteForce([...fattened(ground), ...fattened(obstacle), ...bodies.map(([a, b]) => [a - BOX_MARGIN, b + BOX_MARGIN])]);
      expect({ pairs: got.pairs, deepest: got.deepest }).toEqual(want);
    }), { numRuns: 300, seed: 32 });
  });

  it('finds N walls stacked at one x as N boxes over that x and N(N-1)/2 pairs', () => {
    const n = 1000;
    const walls = Array.from({ length: n + 1 }, (_, i) => [5, i % 2 ? 1000 : 0]).flat();
    expect(overlaps(segmentBoxes(walls))).toEqual({ boxes: n, pairs: (n * (n - 1)) / 2, deepest: n, at: 5 });
  });

  it('finds a level polyline of segments longer than the margins as neighbours only', () => {
    const level = Array.from({ length: 101 }, (_, i) => [i, 0]).flat();
    expect(overlaps(segmentBoxes(level))).toMatchObject({ boxes: 100, pairs: 99, deepest: 2 });
  });
});
