// The gene table: the one place that says what a joint's seven genes are.
// Random initialisation, mutation, validation and the JSON form all read it.
// Order and ranges are the reference report's (Dunham 2014, "The Chromosome").

/** @typedef {import('../../genome/gene.js').Gene} Gene */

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
 * The report's gene table for a creature of `jointCount` joints: seven
 * genes per joint, joint by joint.
 * @param {number} jointCount
 * @returns {Gene[]}
 */
export const genesFor = (jointCount) => Array.from({ length: jointCount * GENES_PER_JOINT }, (_, i) => geneAt(i));
