// The reach recipe: the report's own task and settings, the defaults.

/** @type {Readonly<import('./index.js').Recipe>} */
export const reach = Object.freeze({
  name: 'reach',
  label: 'reach the goal',
  summary: "get its head past the goal line by any means, crawling and tumbling included (the original report's task)",
  description: "reach the goal line by any means: the report's settings, the defaults (the GA, the open loop, 300 generations)",
  settings: Object.freeze({}),
});
