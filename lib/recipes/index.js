// Recipes: named sets of run settings that are known to work, so that a
// user asks for "walk" rather than guessing four flags. A recipe's settings
// are defaults: whatever the user sets (a flag, a settings file, a config
// key) wins. resolveConfig applies a recipe once, as a run is resolved, and
// records its name as `fromRecipe`, information only: a resolved config
// already holds every setting, so a file that records a recipe replays and
// resumes from its own settings, never from what the recipe says today.
// Each recipe here was measured (docs/benchmarks.md, "Recipes", has the runs
// and their commands); a goal no setting reaches yet (running) is not offered.
import { findLegs } from '../creature/legs.js';
import { ConfigError } from '../support/errors.js';
import { closestName } from '../support/options.js';
import { brief } from '../support/brief.js';

/**
 * @typedef {object} Recipe
 * @property {string} name
 * @property {string} label  the goal in a few words, for a picker ("climb stairs")
 * @property {string} summary  what a run of it asks of the creature, in one plain line (no setting named)
 * @property {string} description  what a run of it evolves, with the settings it uses
 * @property {Readonly<Record<string, unknown>>} settings  the run settings it sets (a user's own override each)
 * @property {Readonly<Record<string, { choose: (model: import('../creature/skeleton.js').SkeletonModel) => unknown, rule: string }>>} [byCreature]
 *   settings it picks from the creature, for a run that does not set them (`rule`: how, in words)
 * @property {string} [terrain]  the ground kind it is meant for: a run that gives no ground, of a
 *   creature drawn on flat ground, is put on it (prepareRun)
 */

/** @type {Readonly<Record<string, Readonly<Recipe>>>} */
export const RECIPES = Object.freeze({
  walk: Object.freeze({
    name: 'walk',
    label: 'walk',
    summary: 'walk upright on its legs at a natural pace, for a fixed time, as far as it can',
    description: 'walk upright at a natural speed (the locomotion profile, CMA-ES, 6,000 evaluations; the simbicon controller on two or more legs, else cpg)',
    settings: Object.freeze({ fitness: 'locomotion', optimizer: 'cmaes', evaluations: 6000 }),
    byCreature: Object.freeze({
      // simbicon steps on legs and refuses a creature without two; the cpg walks the others
      controller: Object.freeze({ choose: (model) => (findLegs(model).legs.length >= 2 ? 'simbicon' : 'cpg'), rule: 'simbicon on two or more legs, else cpg' }),
    }),
  }),
  reach: Object.freeze({
    name: 'reach',
    label: 'reach the goal',
    summary: "get its head past the goal line by any means, crawling and tumbling included (the original report's task)",
    description: "reach the goal line by any means: the report's settings, the defaults (the GA, the open loop, 300 generations)",
    settings: Object.freeze({}),
  }),
  explore: Object.freeze({
    name: 'explore',
    label: 'explore many gaits',
    summary: 'find many different ways of moving, each kept beside the others in a map of gaits',
    description: 'many different gaits in one archive (MAP-Elites, 6,000 evaluations; archive.png, gallery.gif)',
    settings: Object.freeze({ optimizer: 'map-elites', evaluations: 6000 }),
  }),
  jump: Object.freeze({
    name: 'jump',
    label: 'jump',
    summary: 'jump as high as it can, every part of it off the ground',
    description: 'jump, every body off the ground, as high as it can (the jump task, CMA-ES, 2,000 evaluations)',
    settings: Object.freeze({ task: 'jump', optimizer: 'cmaes', evaluations: 2000 }),
  }),
  climb: Object.freeze({
    name: 'climb',
    label: 'climb stairs',
    summary: 'climb to the top of a flight of stairs',
    description: 'climb to the top of the stairs (the climb task on stairs, CMA-ES, 2,000 evaluations)',
    settings: Object.freeze({ task: 'climb', optimizer: 'cmaes', evaluations: 2000 }),
    terrain: 'stairs',
  }),
});

export const RECIPE_NAMES = Object.freeze(Object.keys(RECIPES));

/**
 * The recipe a config names.
 * @param {unknown} name
 * @param {{ file?: string }} [where]
 * @returns {Readonly<Recipe>}
 */
export function resolveRecipe(name, { file } = {}) {
  if (typeof name === 'string' && Object.hasOwn(RECIPES, name)) return RECIPES[name];
  const near = typeof name === 'string' ? closestName(name, RECIPE_NAMES) : null;
  throw new ConfigError(`unknown recipe ${brief(name, 42)} (${near ? `did you mean "${near}"? ` : ''}recipes: ${RECIPE_NAMES.join(', ')})`, { path: 'recipe', file });
}

const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/**
 * A run's options with its recipe's settings under them: each setting the
 * options leave out taken from the recipe, `recipe` replaced by `fromRecipe`.
 * Options without a recipe come back as they are.
 * @param {Record<string, any>} options
 * @param {{ model?: import('../creature/skeleton.js').SkeletonModel | null, file?: string }} [where]  model: the
 *   creature, for a recipe that picks a setting from it; null: not known yet (a settings file checked on its
 *   own), and what the recipe would pick is left out
 * @returns {Record<string, any>}
 */
export function applyRecipe(options, { model, file } = {}) {
  if (!isObject(options) || options.recipe === undefined) return options;
  const { recipe: name, ...given } = options;
  const recipe = resolveRecipe(name, { file });
  if (given.fromRecipe !== undefined) {
    throw new ConfigError('records the recipe a resolved config came from: give "recipe" alone', { path: 'fromRecipe', file });
  }
  /** @type {Record<string, any>} */
  const out = { ...given };
  // a recipe sets whole settings (none nested): one the user gives is theirs, all of it
  for (const [k, v] of Object.entries(recipe.settings)) if (out[k] === undefined) out[k] = v;
  for (const [k, { choose, rule }] of Object.entries(recipe.byCreature ?? {})) {
    if (out[k] !== undefined || model === null) continue;
    if (!model) throw new ConfigError(`the ${recipe.name} recipe picks the ${k} from the creature (${rule}): give the creature, or the ${k}`, { path: 'recipe', file });
    out[k] = choose(model);
  }
  out.fromRecipe = recipe.name;
  return out;
}

/**
 * The settings a recipe gives a creature (its own and those it picks from
 * the creature), for a form to show.
 * @param {string} name
 * @param {import('../creature/skeleton.js').SkeletonModel} [model]  without one, the settings it picks are left out
 * @returns {Record<string, unknown>}
 */
export function recipeSettings(name, model) {
  const recipe = resolveRecipe(name);
  const picked = model ? Object.fromEntries(Object.entries(recipe.byCreature ?? {}).map(([k, { choose }]) => [k, choose(model)])) : {};
  return { ...recipe.settings, ...picked };
}
