// The walk recipe: a natural walk on the creature's legs, measured in
// docs/benchmarks.md ("Recipes").
import { findLegs } from '../creature/legs.js';

/** @type {Readonly<import('./index.js').Recipe>} */
export const walk = Object.freeze({
  name: 'walk',
  label: 'walk',
  summary: 'walk upright on its legs at a natural pace, for a fixed time, as far as it can',
  description: 'walk upright at a natural speed (the locomotion profile, CMA-ES, 6,000 evaluations; the simbicon controller on two or more legs, else cpg)',
  settings: Object.freeze({ fitness: 'locomotion', optimizer: 'cmaes', evaluations: 6000 }),
  byCreature: Object.freeze({
    // simbicon steps on legs and refuses a creature without two; the cpg walks the others
    controller: Object.freeze({ choose: (/** @type {import('../creature/skeleton.js').SkeletonModel} */ model) => (findLegs(model).legs.length >= 2 ? 'simbicon' : 'cpg'), rule: 'simbicon on two or more legs, else cpg' }),
  }),
});
