import { describe, it, expect } from 'vitest';
import { GENES, GENES_PER_JOINT, GENE, geneAt, genesFor } from '../../../lib/controllers/open-loop/genes.js';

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

  it('builds the table of a creature of n joints: seven genes a joint, joint by joint', () => {
    const genes = genesFor(3);
    expect(genes).toHaveLength(21);
    genes.forEach((g, i) => expect(g).toBe(geneAt(i)));
  });
});
