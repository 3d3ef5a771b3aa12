import { describe, it, expect } from 'vitest';
import { percentiles, generationSpread } from '../../lib/run/spread.js';

describe('a generation\'s spread', () => {
  it('interpolates percentiles between closest ranks, whatever order the values come in', () => {
    expect(percentiles([4, 0, 3, 1, 2])).toEqual([0.4, 1, 2, 3, 3.6]);
    expect(percentiles([2, 1, 0, 4, 3])).toEqual(percentiles([0, 1, 2, 3, 4]));
    expect(percentiles([7])).toEqual([7, 7, 7, 7, 7]);
    expect(percentiles([])).toBeNull();
  });

  it("takes champions.jsonl's nearest rank on asking, a value some individual had", () => {
    expect(percentiles([4, 0, 3, 1, 2], [0, 10, 50, 90, 100], 'nearest')).toEqual([0, 0, 2, 4, 4]);
    expect(percentiles([4, 0, 3, 1, 2], [0, 10, 50, 90, 100])).toEqual([0, 0.4, 2, 3.6, 4]);
    expect(percentiles([5, 1], [25, 75], 'nearest')).toEqual([1, 5]);
  });

  it('measures distance over the evaluations that did not fail, and says null when all did', () => {
    const ok = (distance) => ({ distance });
    const s = generationSpread([1, 2, 3], [ok(0.5), { failed: 'physics-explosion', distance: 99 }, ok(1.5)]);
    expect(s.score[2]).toBe(2);
    expect(s.distance).toEqual([0.6, 0.75, 1, 1.25, 1.4]);
    expect(generationSpread([0], [{ failed: 'physics-explosion' }]).distance).toBeNull();
  });
});
