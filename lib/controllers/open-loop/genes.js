// The gene table: the one place that says what a joint's seven genes are.
// Random initialisation, mutation, validation and the JSON form all read it.
// Order and ranges are the reference report's (Dunham 2014, "The Chromosome").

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

/** @type {readonly Readonly<Gene>[]} */
export const GENES = Object.freeze(/** @type {Gene[]} */ ([
  { name: 'maxRotation', min: 0, max: 3, kind: 'real', unit: 'rad', description: "upper joint limit, relative to the drawn pose" },
  { name: 'minRotation', min: -3, max: 0, kind: 'real', unit: 'rad', description: 'lower joint limit, relative to the drawn pose' },
  { name: 'rotationSpeed', min: 0, max: 6, kind: 'real', unit: 'rad/s', description: 'motor speed while active' },
  { name: 'activeTime', min: 0, max: 30, kind: 'integer', unit: 'steps', description: 'steps the motor drives before resting' },
  { name: 'restTime', min: 0, max: 30, kind: 'integer', unit: 'steps', description: 'steps the motor holds still before driving again' },
  { name: 'stuckTime', min: 0, max: 30, kind: 'integer', unit: 'steps', description: 'active and motionless steps tolerated before the direction flips' },
  { name: 'activeStart', min: 0, max: 1, kind: 'boolean', unit: '', description: '1 if the motor drives from the first step' },
]).map((g) => Object.freeze(g)));

export const GENES_PER_JOINT = GENES.length;

/** Index of each gene within a joint's block of seven. */
export const GENE = Object.freeze(Object.fromEntries(GENES.map((g, i) => [g.name, i])));

/**
 * The gene at a position of a flat chromosome.
 * @param {number} index
 * @returns {Gene}
 */
export function geneAt(index) {
  return GENES[index % GENES_PER_JOINT];
}

/**
 * Draws a gene's value uniformly over its range (integers and booleans
 * uniformly over their values).
 * @param {Gene} gene
 * @param {import('../../support/random.js').Random} random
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
