// The climb recipe: the climb task on stairs under CMA-ES.

/** @type {Readonly<import('./index.js').Recipe>} */
export const climb = Object.freeze({
  name: 'climb',
  label: 'climb stairs',
  summary: 'climb to the top of a flight of stairs',
  description: 'climb to the top of the stairs (the climb task on stairs, CMA-ES, 2,000 evaluations)',
  settings: Object.freeze({ task: 'climb', optimizer: 'cmaes', evaluations: 2000 }),
  terrain: 'stairs',
});
