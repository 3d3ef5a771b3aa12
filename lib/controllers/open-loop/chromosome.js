// The open loop's chromosome: seven genes per joint in the gene table's
// order, checked and shown joint by joint (its errors name the joint).
import { GENES, GENES_PER_JOINT, geneAt, genesFor } from './genes.js';
import { randomGenes } from '../../genome/chromosome.js';
import { isValidGene } from '../../genome/gene.js';
import { ChromosomeError } from '../../support/errors.js';
import { brief } from '../../support/brief.js';

/**
 * @param {number} jointCount
 * @param {import('../../support/random.js').Random} random
 * @returns {number[]}
 */
export const randomChromosome = (jointCount, random) => randomGenes(genesFor(jointCount), random);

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
    /** @type {Record<string, string | number>} */
    const o = { joint: jointNames[j] ?? j };
    GENES.forEach((g, k) => { o[g.name] = chromosome[j * GENES_PER_JOINT + k]; });
    joints.push(o);
  }
  return joints;
}
