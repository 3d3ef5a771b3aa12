// A chromosome over any gene table: a flat array of numbers, one per gene,
// kept as a plain array (not a typed array) so that values round-trip
// through JSON exactly.
import { sampleGene, isValidGene } from './gene.js';
import { ChromosomeError } from '../support/errors.js';
import { brief } from '../support/brief.js';

/**
 * A chromosome drawn over a gene table, one draw per position in order (so
 * that a seed gives the same chromosome wherever it is drawn).
 * @param {readonly import('./gene.js').Gene[]} genes  the gene of each position
 * @param {import('../support/random.js').Random} random
 * @returns {number[]}
 */
export function randomGenes(genes, random) {
  const c = new Array(genes.length);
  for (let i = 0; i < c.length; i++) c[i] = sampleGene(genes[i], random);
  return c;
}

/**
 * Throws a ChromosomeError naming the first bad gene of a chromosome.
 * @param {unknown} chromosome
 * @param {readonly import('./gene.js').Gene[]} genes
 * @param {{ file?: string, path?: string }} [where]
 * @returns {number[]}
 */
export function validateGenes(chromosome, genes, { file, path = 'chromosome' } = {}) {
  if (!Array.isArray(chromosome)) throw new ChromosomeError(`expected an array of ${genes.length} numbers`, { file, path });
  if (chromosome.length !== genes.length) {
    throw new ChromosomeError(`expected ${genes.length} genes for this controller and creature, found ${chromosome.length}`, { file, path });
  }
  chromosome.forEach((v, i) => {
    const g = genes[i];
    if (!isValidGene(g, v)) {
      const kind = g.kind === 'real' ? 'a number' : 'an integer';
      throw new ChromosomeError(`${g.name}: expected ${kind} in [${g.min}, ${g.max}], found ${brief(v)}`, { file, path: `${path}[${i}]` });
    }
  });
  return chromosome;
}
