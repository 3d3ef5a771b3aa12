import { describe, it, expect } from 'vitest';
import { sampleGene, isValidGene } from '../../lib/genome/gene.js';
import { createRandom } from '../../lib/support/random.js';

const gene = (kind, min, max) => ({ name: `${kind}-gene`, min, max, kind, unit: '', description: '' });
const TABLE = [gene('real', -3, 0), gene('real', 0, 6), gene('integer', 0, 30), gene('integer', -2, 2), gene('boolean', 0, 1)];

describe('a gene', () => {
  it('samples every gene within its range, integers as integers, and reaches both ends of integer ranges', () => {
    const r = createRandom(7);
    for (const g of TABLE) {
      const seen = new Set();
      for (let i = 0; i < 2000; i++) {
        const v = sampleGene(g, r);
        expect(isValidGene(g, v)).toBe(true);
        seen.add(v);
      }
      if (g.kind !== 'real') {
        expect(seen.has(g.min)).toBe(true);
        expect(seen.has(g.max)).toBe(true);
      } else {
        expect(seen.size).toBe(2000);
      }
    }
  });

  it('draws the same values from the same seed', () => {
    const draw = (seed) => { const r = createRandom(seed); return TABLE.map((g) => sampleGene(g, r)); };
    expect(draw(3)).toEqual(draw(3));
    expect(draw(3)).not.toEqual(draw(4));
  });

  it('rejects values out of range, non-integers for integer genes, and non-numbers', () => {
    const [real, , int, , bool] = TABLE;
    expect(isValidGene(real, 0.01)).toBe(false);
    expect(isValidGene(real, -3.1)).toBe(false);
    expect(isValidGene(int, 2.5)).toBe(false);
    expect(isValidGene(bool, 2)).toBe(false);
    expect(isValidGene(real, NaN)).toBe(false);
    expect(isValidGene(real, Infinity)).toBe(false);
    expect(isValidGene(real, '-1')).toBe(false);
    expect(isValidGene(real, -1.5)).toBe(true);
    expect(isValidGene(int, 30)).toBe(true);
  });
});
