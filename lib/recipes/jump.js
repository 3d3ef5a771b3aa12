// The jump recipe: the jump task under CMA-ES.

/** @type {Readonly<import('./index.js').Recipe>} */
export const jump = Object.freeze({
  name: 'jump',
  label: 'jump',
  summary: 'jump as high as it can, every part of it off the ground',
  description: 'jump, every body off the ground, as high as it can (the jump task, CMA-ES, 2,000 evaluations)',
  settings: Object.freeze({ task: 'jump', optimizer: 'cmaes', evaluations: 2000 }),
});
