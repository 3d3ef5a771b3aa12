// The registries as plain data: every kind a run can name (optimizers,
// controllers, fitness profiles, tasks, terrain kinds), with its label, its
// help and each of its settings' spec and default. The schemas, the CLI's
// help, the docs' tables and a form's fields are derived from this listing,
// so that a new kind in its registry reaches each of them with no hand copy.
import { OPTIMIZERS } from '../optimizers/index.js';
import { CONTROLLERS } from '../controllers/index.js';
import { PROFILES } from '../fitness/index.js';
import { TASKS } from '../fitness/tasks.js';
import { GENERATORS, TERRAIN_KINDS, SEEDED_KINDS, terrainParamSpecs } from '../terrain/index.js';

/**
 * @typedef {import('../support/options.js').RuleSpec} SettingSpec  a setting's spec, its default included where it has one
 * @typedef {{ name: string, label: string, description: string, settingsKey: string | null,
 *   settings: Readonly<Record<string, SettingSpec>> }} KindDescriptor
 */

/**
 * Each setting's spec with its default, in the rules' order.
 * @param {{ defaults?: Readonly<Record<string, unknown>>, rules?: Readonly<Record<string, import('../support/options.js').Rule>> } | undefined} settings
 * @returns {Record<string, SettingSpec>}
 */
export function settingSpecs(settings) {
  const { defaults = {}, rules = {} } = settings ?? {};
  return Object.fromEntries(Object.entries(rules).map(([k, rule]) => {
    const spec = { ...rule.spec };
    // a default that is the problem's or the run's (CMA-ES's λ, MAP-Elites' descriptor) is stated by its help
    if (defaults[k] !== undefined) spec.default = defaults[k];
    return [k, spec];
  }));
}

/**
 * @param {{ name: string, label?: string, description?: string }} kind
 * @param {string | null} settingsKey
 * @param {Parameters<typeof settingSpecs>[0]} settings
 * @returns {KindDescriptor}
 */
const describeKind = ({ name, label, description }, settingsKey, settings) => ({
  name, label: label ?? name, description: description ?? label ?? '', settingsKey, settings: settingSpecs(settings),
});

/**
 * Every registry's kinds, as JSON-safe data (a deep copy each call: the
 * caller may keep or change it).
 */
export function registryDescriptors() {
  return structuredClone({
    optimizers: Object.values(OPTIMIZERS).map((o) => describeKind(o, o.settingsKey, o.settings)),
    controllers: Object.values(CONTROLLERS).map((c) => describeKind(c, c.settingsKey, c)),
    fitness: Object.values(PROFILES).map((p) => describeKind(p, p.settings?.key ?? null, p.settings)),
    tasks: Object.entries(TASKS).map(([name, t]) => describeKind({ ...t, name }, null, undefined)),
    // a terrain's settings sit in the skeleton's world.terrain, beside its kind; a size's default is in body lengths
    terrain: TERRAIN_KINDS.map((name) => {
      const gen = /** @type {Record<string, any> | undefined} */ (GENERATORS[/** @type {keyof typeof GENERATORS} */ (name)]);
      const specs = terrainParamSpecs(name);
      return {
        name,
        label: /** @type {string} */ (gen?.SUMMARY ?? 'the plane y = 0'),
        description: /** @type {string} */ (gen?.DESCRIPTION ?? 'the plane y = 0'),
        settingsKey: /** @type {string | null} */ (null),
        seeded: SEEDED_KINDS.includes(name),
        required: /** @type {string[]} */ ([...(gen?.REQUIRED ?? [])]),
        settings: /** @type {Record<string, SettingSpec>} */ (Object.fromEntries(Object.entries(specs).map(([k, spec]) => [k, gen?.DEFAULTS[k] === undefined ? spec : { ...spec, default: gen.DEFAULTS[k] }]))),
      };
    }),
  });
}

/** The run option that chooses a kind of each registry whose kinds own settings. */
const CHOSEN_BY = Object.freeze({ optimizers: 'optimizer', controllers: 'controller', fitness: 'fitness' });

/** @type {Map<string, { key: string, value: string }> | undefined} */
let owners;

/**
 * The kind that owns a run option, as the choice a form shows it with: a
 * setting under a kind's settingsKey (`locomotion.seconds`, `cmaes.sigma0`),
 * or one of a kind that keeps its settings at the config's top level (the
 * GA's `mutationRate`). Null: no kind owns it (it applies to every run).
 * @param {string} key  a run option's path
 * @returns {{ key: string, value: string } | null}
 */
export function settingOwner(key) {
  if (!owners) {
    owners = new Map();
    const all = registryDescriptors();
    for (const [registry, chosenBy] of Object.entries(CHOSEN_BY)) {
      for (const kind of /** @type {KindDescriptor[]} */ (all[/** @type {keyof typeof all} */ (registry)])) {
        for (const setting of Object.keys(kind.settings)) {
          owners.set(kind.settingsKey ? `${kind.settingsKey}.${setting}` : setting, Object.freeze({ key: chosenBy, value: kind.name }));
        }
      }
    }
  }
  return owners.get(key) ?? null;
}
