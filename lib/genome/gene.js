// One gene: a named range of values and its kind. Every gene table (a
// controller's, a body's, a run's both together) is an array of these, and
// everything that draws, checks or searches chromosomes reads only these
// fields, never what a gene means.

/**
 * @typedef {object} Gene
 * @property {string} name
 * @property {number} min
 * @property {number} max
 * @property {'real' | 'integer' | 'boolean'} kind
 * @property {string} unit
 * @property {string} description
 * @property {number} [initial]  where a search that starts from one point
 *   starts this gene (CMA-ES's first mean): a body gene's drawn value, so
 *   that the search begins at the body the user drew. Without it the start
 *   is drawn uniformly over the range.
 * @property {number} [spread]  how far such a search first looks from the start, as a share of the range
 *   (CMA-ES's initial std of this gene, pycma's CMA_stds); absent: the optimizer's own first step
 */

/**
 * Draws a gene's value uniformly over its range (integers and booleans
 * uniformly over their values).
 * @param {Gene} gene
 * @param {import('../support/random.js').Random} random
 * @returns {number}
 */
export function sampleGene(gene, random) {
  if (gene.kind === 'real') return random.uniform(gene.min, gene.max);
  return gene.min + random.int(gene.max - gene.min + 1);
}

/**
 * Whether a value is a legal value of the gene.
 * @param {Gene} gene
 * @param {unknown} value
 */
export function isValidGene(gene, value) {
  if (typeof value !== 'number' || !Number.isFinite(value)) return false;
  if (value < gene.min || value > gene.max) return false;
  return gene.kind === 'real' || Number.isInteger(value);
}
