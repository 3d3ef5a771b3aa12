// One registry entry (lib/optimizers/index.js), from what its own file says.
// Most optimizers keep the run's population, count their evaluations in
// their state, tag their states with their name and keep no archive: an
// entry states only where it differs, and its shape is checked once, as the
// module loads, so that a misspelt or missing field is a line naming it, not
// an undefined met mid-run.
import { fixedPopulation } from './population.js';

/** @param {{ evaluations: number }} state */
const toldSoFar = (state) => state.evaluations;

/** @typedef {'stateTag' | 'archive' | 'evaluationsOf' | 'largestPopulation'} SharedField */
/**
 * An entry as its file declares it: the fields most optimizers share may be left out.
 * @template {string | null} [Key=string | null]
 * @template [Settings=unknown]
 * @typedef {Omit<import('./index.js').OptimizerEntry<Key, Settings>, SharedField>
 *   & Partial<Pick<import('./index.js').OptimizerEntry<Key, Settings>, SharedField>>} OptimizerDeclaration
 */

const is = {
  string: (/** @type {unknown} */ v) => typeof v === 'string' && v.length > 0,
  function: (/** @type {unknown} */ v) => typeof v === 'function',
  boolean: (/** @type {unknown} */ v) => typeof v === 'boolean',
  object: (/** @type {unknown} */ v) => v !== null && typeof v === 'object' && !Array.isArray(v),
};

/** Each field an entry may hold: what it must be, and whether it may be left out. */
const FIELDS = /** @type {const} */ ({
  name: ['string'], label: ['string'], description: ['string'], population: ['string'], populationKey: ['string'],
  settingsKey: ['string', 'null'], stateTag: ['string', 'null'],
  settings: ['object'], topLevelSettings: ['object', 'absent'], resolveSettings: ['function', 'absent'],
  archive: ['boolean'], needsEigen: ['boolean', 'absent'], maxGenes: ['object', 'absent'],
  evaluationsOf: ['function'], largestPopulation: ['function'], stateSize: ['function'], create: ['function'],
});

/**
 * Throws naming the first field of an entry that is not what the registry
 * reads (a bug in skelevo's code, not a user's file: a TypeError).
 * @param {Record<string, unknown>} entry
 */
function checkEntry(entry) {
  const who = typeof entry.name === 'string' ? `optimizer "${entry.name}"` : 'an optimizer';
  for (const key of Object.keys(entry)) {
    if (!Object.hasOwn(FIELDS, key)) throw new TypeError(`${who}: unknown field "${key}" (known: ${Object.keys(FIELDS).join(', ')})`);
  }
  for (const [key, kinds] of Object.entries(FIELDS)) {
    const v = entry[key];
    /** @type {readonly string[]} */
    const allowed = kinds;
    const fits = allowed.some((k) => (k === 'null' ? v === null : k === 'absent' ? v === undefined : is[/** @type {keyof typeof is} */ (k)](v)));
    if (!fits) throw new TypeError(`${who}: ${key}: expected ${allowed.map((k) => (k === 'absent' ? 'nothing' : k)).join(' or ')}, found ${v === null ? 'null' : v === '' ? 'an empty string' : typeof v}`);
  }
  const settings = /** @type {Record<string, unknown>} */ (entry.settings);
  if (!is.object(settings.defaults) || !is.object(settings.rules)) throw new TypeError(`${who}: settings: expected { defaults, rules }`);
  // settings under a key of their own are resolved by the entry; the config's top level holds those of the one whose key is null
  if (entry.settingsKey === null ? entry.topLevelSettings === undefined : entry.resolveSettings === undefined) {
    throw new TypeError(`${who}: ${entry.settingsKey === null ? 'topLevelSettings: expected its top-level settings, as its settingsKey is null' : 'resolveSettings: expected a function, as it has a settingsKey'}`);
  }
}

/**
 * A registry entry: the declaration's fields, over the ones most optimizers
 * share: its states tagged with its name, no archive, its state's own
 * evaluation count, the run's population every generation. Its settings
 * key and its settings' type are kept: RunConfig's key for them is derived
 * from them (lib/run/config.js).
 * @template {string | null} Key
 * @template Settings
 * @param {OptimizerDeclaration<Key, Settings>} declaration
 * @returns {Readonly<import('./index.js').OptimizerEntry<Key, Settings>>}
 */
export function defineOptimizer(declaration) {
  const entry = {
    stateTag: declaration.name,
    archive: false,
    evaluationsOf: toldSoFar,
    largestPopulation: fixedPopulation,
    ...declaration,
  };
  checkEntry(entry);
  return Object.freeze(entry);
}
