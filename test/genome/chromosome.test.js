import { describe, it, expect } from 'vitest';
import { randomGenes, validateGenes } from '../../lib/genome/chromosome.js';
import { sampleGene } from '../../lib/genome/gene.js';
import { ChromosomeError } from '../../lib/support/errors.js';
import { createRandom } from '../../lib/support/random.js';

const gene = (name, kind, min, max) => ({ name, min, max, kind, unit: '', description: '' });
const TABLE = [gene('speed', 'real', 0, 6), gene('steps', 'integer', 0, 30), gene('on', 'boolean', 0, 1)];

describe('a chromosome over a gene table', () => {
  it('is drawn one gene at a time in table order, so that a seed gives one chromosome', () => {
    const a = createRandom(5);
    const b = createRandom(5);
    expect(randomGenes(TABLE, a)).toEqual(TABLE.map((g) => sampleGene(g, b)));
    expect(validateGenes(randomGenes(TABLE, createRandom(9)), TABLE)).toHaveLength(3);
  });

  it('is refused with the first bad gene named, by name and position', () => {
    const refusal = (c, where) => { try { validateGenes(c, TABLE, where); } catch (e) { return e; } return null; };
    expect(refusal('x')).toBeInstanceOf(ChromosomeError);
    expect(refusal('x').message).toMatch(/expected an array of 3 numbers/);
    expect(refusal([1, 2])).toMatchObject({ path: 'chromosome', message: expect.stringMatching(/expected 3 genes .*found 2/) });
    expect(refusal([1, 2.5, 0], { file: 'elite.json', path: 'elite.chromosome' }))
      .toMatchObject({ file: 'elite.json', path: 'elite.chromosome[1]', message: expect.stringMatching(/^steps: expected an integer in \[0, 30\], found 2\.5/) });
    expect(refusal([7, 2, 0])).toMatchObject({ path: 'chromosome[0]', message: expect.stringMatching(/^speed: expected a number in \[0, 6\]/) });
    expect(refusal([1, 2, 1])).toBeNull();
  });
});
