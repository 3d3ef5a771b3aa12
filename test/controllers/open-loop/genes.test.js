import { describe, it, expect } from 'vitest';
import { GENES, GENES_PER_JOINT, GENE, geneAt, sampleGene, isValidGene } from '../../../lib/controllers/open-loop/genes.js';
import { createRandom } from '../../../lib/support/random.js';

describe('gene table', () => {
  it("has the report's seven genes, in the report's order and ranges", () => {
    expect(GENES.map((g) => [g.name, g.min, g.max, g.kind])).toEqual([
      ['maxRotation', 0, 3, 'real'],
      ['minRotation', -3, 0, 'real'],
      ['rotationSpeed', 0, 6, 'real'],
      ['activeTime', 0, 30, 'integer'],
      ['restTime', 0, 30, 'integer'],
      ['stuckTime', 0, 30, 'integer'],
      ['activeStart', 0, 1, 'boolean'],
    ]);
    expect(GENES_PER_JOINT).toBe(7);
    expect(GENE.activeStart).toBe(6);
  });

  it('maps a flat chromosome position to its gene', () => {
    expect(geneAt(0).name).toBe('maxRotation');
    expect(geneAt(7 * 3 + 4).name).toBe('restTime');
  });

  it('samples every gene within its range, integers as integers, and reaches both ends of integer ranges', () => {
    const r = createRandom(7);
    for (const g of GENES) {
      const seen = new Set();
      for (let i = 0; i < 2000; i++) {
        const v = sampleGene(g, r);
        expect(isValidGene(g, v)).toBe(true);
        seen.add(v);
      }
      if (g.kind !== 'real') {
        expect(seen.has(g.min)).toBe(true);
        expect(seen.has(g.max)).toBe(true);
      }
    }
  });

  it('rejects values out of range, non-integers for integer genes, and non-numbers', () => {
    const [maxRot, , , active, , , start] = GENES;
    expect(isValidGene(maxRot, 3.01)).toBe(false);
    expect(isValidGene(maxRot, -0.1)).toBe(false);
    expect(isValidGene(active, 2.5)).toBe(false);
    expect(isValidGene(start, 2)).toBe(false);
    expect(isValidGene(maxRot, NaN)).toBe(false);
    expect(isValidGene(maxRot, '1')).toBe(false);
    expect(isValidGene(maxRot, 1.5)).toBe(true);
  });
});
