// The explore recipe: many gaits in one MAP-Elites archive.

/** @type {Readonly<import('./index.js').Recipe>} */
export const explore = Object.freeze({
  name: 'explore',
  label: 'explore many gaits',
  summary: 'find many different ways of moving, each kept beside the others in a map of gaits',
  description: 'many different gaits in one archive (MAP-Elites, 6,000 evaluations; archive.png, gallery.gif)',
  settings: Object.freeze({ optimizer: 'map-elites', evaluations: 6000 }),
});
