import { describe, it, expect } from 'vitest';
import { createGeneSpace, BOX } from '../../lib/genome/gene-space.js';

const gene = (name, kind, min, max) => ({ name, min, max, kind, unit: '', description: '' });
const TABLE = [gene('angle', 'real', -3, 0), gene('steps', 'integer', 0, 30), gene('on', 'boolean', 0, 1)];

describe('the gene space: every gene on [0, 10]', () => {
  const space = createGeneSpace(TABLE);

  it('says which genes are integers and how wide each value is', () => {
    expect(space.dimension).toBe(3);
    expect(space.integer).toEqual([false, true, true]);
    expect(space.boolean).toEqual([false, false, true]);
    expect(space.integerCount).toBe(2);
    expect(space.booleanCount).toBe(1);
    expect(space.step).toEqual([0, BOX / 31, BOX / 2]);
  });

  it('maps the box onto the genes linearly (reals) or cell by cell (integers), clamping beyond it', () => {
    expect(space.toChromosome([0, 0, 0])).toEqual([-3, 0, 0]);
    expect(space.toChromosome([BOX, BOX, BOX])).toEqual([0, 30, 1]);
    expect(space.toChromosome([5, 5, 4.99])).toEqual([-1.5, 15, 0]);
    expect(space.toChromosome([-4, 99, 12])).toEqual([-3, 30, 1]);
  });

  it('gives every integer value an equal share of the box', () => {
    const counts = new Array(31).fill(0);
    for (let k = 0; k < 3100; k++) counts[space.toChromosome([0, ((k + 0.5) / 3100) * BOX, 0])[1]]++;
    expect(counts.every((c) => c === 100)).toBe(true);
  });

  it('takes a chromosome back to its point of the box (an integer to its cell centre) and round-trips it', () => {
    const c = [-0.75, 7, 1];
    const y = space.toBox(c);
    expect(y[0]).toBeCloseTo(7.5, 12);
    expect(y[1]).toBeCloseTo((7.5 * BOX) / 31, 12);
    expect(y[2]).toBeCloseTo(7.5, 12);
    expect(space.toChromosome(y)).toEqual(c);
  });
});
