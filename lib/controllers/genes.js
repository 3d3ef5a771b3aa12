// A chromosome is a flat array of numbers, seven genes per joint in the gene
// table's order. It is kept as a plain array (not a typed array) so that
// values round-trip through JSON exactly.
import { GENES, GENES_PER_JOINT, geneAt, sampleGene, isValidGene } from './open-loop/genes.js';
import { ChromosomeError } from '../support/errors.js';
import { brief } from '../support/brief.js';

/**
 * @param {number} jointCount
 * @param {import('../support/random.js').Random} random
 * @returns {number[]}
 */
export function randomChromosome(jointCount, random) {
  const c = new Array(jointCount * GENES_PER_JOINT);
  for (let i = 0; i < c.length; i++) c[i] = sampleGene(geneAt(i), random);
  return c;
}

/**
 * A chromosome drawn over any gene table (a controller's), one draw per
 * position in order: over the report's table it is randomChromosome's.
 * @param {readonly import('./open-loop/genes.js').Gene[]} genes  the gene of each position
 * @param {import('../support/random.js').Random} random
 * @returns {number[]}
 */
export function randomGenes(genes, random) {
  const c = new Array(genes.length);
  for (let i = 0; i < c.length; i++) c[i] = sampleGene(genes[i], random);
  return c;
}

/**
 * Throws a ChromosomeError naming the first bad gene of a chromosome for any
 * gene table (a controller's).
 * @param {unknown} chromosome
 * @param {readonly import('./open-loop/genes.js').Gene[]} genes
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

/**
 * Throws a ChromosomeError naming the first bad gene.
 * @param {unknown} chromosome
 * @param {number} jointCount
 * @param {{ file?: string, path?: string }} [where]
 * @returns {number[]}
 */
export function validateChromosome(chromosome, jointCount, { file, path = 'chromosome' } = {}) {
  if (!Array.isArray(chromosome)) {
    throw new ChromosomeError(`expected an array of ${jointCount * GENES_PER_JOINT} numbers`, { file, path });
  }
  if (chromosome.length !== jointCount * GENES_PER_JOINT) {
    throw new ChromosomeError(
      `expected ${jointCount * GENES_PER_JOINT} genes (${GENES_PER_JOINT} for each of ${jointCount} joint${jointCount === 1 ? '' : 's'}), found ${chromosome.length}`,
      { file, path });
  }
  chromosome.forEach((v, i) => {
    const g = geneAt(i);
    if (!isValidGene(g, v)) {
      const kind = g.kind === 'real' ? 'a number' : 'an integer';
      throw new ChromosomeError(
        `joint ${Math.floor(i / GENES_PER_JOINT)} ${g.name}: expected ${kind} in [${g.min}, ${g.max}], found ${brief(v)}`,
        { file, path: `${path}[${i}]` });
    }
  });
  return chromosome;
}

/**
 * The readable form of a chromosome: one object per joint, keyed by gene name.
 * @param {ArrayLike<number>} chromosome
 * @param {string[]} [jointNames]
 */
export function describeChromosome(chromosome, jointNames = []) {
  const joints = [];
  for (let j = 0; j * GENES_PER_JOINT < chromosome.length; j++) {
    const o = { joint: jointNames[j] ?? j };
    GENES.forEach((g, k) => { o[g.name] = chromosome[j * GENES_PER_JOINT + k]; });
    joints.push(o);
  }
  return joints;
}
