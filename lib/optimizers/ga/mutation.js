import { sampleGene } from '../../genome/gene.js';

/**
 * Uniform resampling mutation, as in the reference report: each gene, with
 * probability `rate`, is replaced by a fresh draw over its whole range.
 * Returns a new array; the parent is not modified.
 * @param {ArrayLike<number>} chromosome
 * @param {number} rate  per-gene probability in [0, 1]
 * @param {import('../../support/random.js').Random} random
 * @param {readonly import('../../genome/gene.js').Gene[]} genes  the gene of each position
 * @returns {number[]}
 */
export function mutateUniform(chromosome, rate, random, genes) {
  const out = Array.from(chromosome);
  for (let i = 0; i < out.length; i++) {
    if (random.next() < rate) out[i] = sampleGene(genes[i], random);
  }
  return out;
}
