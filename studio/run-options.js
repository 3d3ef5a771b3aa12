// @ts-check
// The Evolve form: one entry per field, rendered and read from this list,
// so that a new run option (a fitness profile, an optimizer, a controller,
// terrain) is one more entry. The form opens on the goal (a recipe); every
// other field sits in the "advanced" group, under what it is about. `key` is the run option (a dotted path for a
// nested one, e.g. 'fitnessWeights.goal'); errors the library reports for
// that path are shown under the field's own label, never the option's name.
import { within } from './dom.js';
import {
  resolveConfig, SkelevoError, limitsFor, DEFAULT_CONFIG, OPTIMIZERS, PROFILES,
  BODY_MODES, DEFAULT_BODY_RANGE, MAX_BODY_RANGE, RECIPES, RECIPE_NAMES, recipeSettings, validateSkeleton, registryDescriptors, settingOwner, OFFERED_KINDS,
} from '../lib/core-internals.js';

const STUDIO = limitsFor('studio');

// The kinds and their settings are the registries' own, words included
// (registryDescriptors: each kind's label and description, each setting's
// bounds, default and description): a new optimizer, controller, profile,
// task or terrain appears here by itself, saying what it is.
const KINDS = registryDescriptors();
/** @typedef {ReturnType<typeof registryDescriptors>} Kinds */
/** @typedef {Kinds[keyof Kinds][number]} Kind */

/** A label longer than this would widen the form's selects: the kind shows by its name, its label on hover. */
export const CHOICE_LABEL_MAX = 32;
const bare = (/** @type {string} */ t) => t.toLowerCase().replace(/[^a-z0-9]/g, '');

/**
 * What a select shows for a kind: its label when that is its name written
 * out ("CMA-ES" for cmaes, "jump" for "a jump"), else its name with the
 * label beside it ("cpg (a central pattern generator)"), or the name alone
 * where the label is too long for a select.
 * @param {{ name: string, label: string }} kind
 */
export function kindLabel({ name, label }) {
  const plain = label.replace(/^(the|an?) /, '');
  if (bare(plain) === bare(name)) return plain;
  return label.length <= CHOICE_LABEL_MAX ? `${name} (${label})` : name;
}

/**
 * A select's choices for a registry's kinds, each saying on hover what it is.
 * @param {{ name: string, label: string, description: string }[]} kinds
 */
const kindChoices = (kinds) => kinds.map((k) => ({ value: k.name, label: kindLabel(k), title: k.label === k.description ? k.label : `${k.label}: ${k.description}` }));

/**
 * A select's hover text: what it chooses (and where the docs say more), then each kind's own words.
 * @param {string} purpose
 * @param {{ name: string, description: string }[]} kinds
 */
const kindsTitle = (purpose, kinds) => [purpose, ...kinds.map((k) => `• ${k.name}: ${k.description}`)].join('\n');

/**
 * A kind's setting as its registry states it: its words, default and bounds.
 * @param {keyof Kinds} registry
 * @param {string} kind
 * @param {string} key
 * @returns {{ title: string, value: number | string, min?: number, max?: number, choices?: { value: string, label: string }[] }}
 */
function settingOf(registry, kind, key) {
  const entry = /** @type {Kind[]} */ (KINDS[registry]).find((k) => k.name === kind);
  const spec = entry?.settings[key];
  if (!spec) throw new Error(`studio: the ${registry} registry's ${kind} has no setting ${key}`);
  // a setting that takes a number or a list of them (Froude targets) is asked for as one number
  const alternatives = /** @type {import('../lib/support/options.js').RuleSpec[] | undefined} */ (spec.oneOf);
  const number = alternatives?.find((s) => s.type === 'number') ?? spec;
  return {
    title: spec.description ?? key,
    value: /** @type {number | string} */ (spec.default),
    ...(number.minimum !== undefined ? { min: number.minimum } : {}),
    ...(number.maximum !== undefined ? { max: number.maximum } : {}),
    ...(spec.enum ? { choices: spec.enum.map((v) => ({ value: String(v), label: String(v) })) } : {}),
  };
}

const GROUNDS = KINDS.terrain.filter((k) => OFFERED_KINDS.includes(k.name));
const RECIPE_CHOICES = RECIPE_NAMES.map((n) => ({ value: n, label: RECIPES[n].label }));
// the body modes are not a registry: the page's words for them
const BODY_CHOICES = [{ value: 'fixed', label: 'as drawn' }, { value: 'proportions', label: 'proportions' }, { value: 'symmetric-proportions', label: 'mirrored' }]
  .filter((c) => BODY_MODES.includes(c.value));
/** An evolving body's modes: every mode but the drawn body. */
const EVOLVING = BODY_MODES.filter((m) => m !== 'fixed');
/** The recipe that stands for none: the defaults (the form's own). */
const NO_RECIPE = 'reach';
// A recipe with a budget of evaluations runs to it; the others to a number of generations.
const BUDGETED = RECIPE_NAMES.filter((n) => RECIPES[n].settings.evaluations !== undefined);
const UNBUDGETED = RECIPE_NAMES.filter((n) => !BUDGETED.includes(n));

/**
 * @typedef {object} RunField
 * @property {string} key     option path in the POST /api/runs options
 * @property {string} id      the input's id
 * @property {string} label   what the page calls it (and its messages)
 * @property {'number' | 'select' | 'checkbox'} type
 * @property {number | string | boolean} value  the default
 * @property {string} title   what it does, shown on hover
 * @property {number} [min]
 * @property {number} [max]
 * @property {number} [step]
 * @property {{ value: string, label: string, title?: string }[]} [choices]  for a select; title: what the choice is, on hover
 * @property {boolean} [config]  false: not part of the run's config (checked by the server alone)
 * @property {{ key: string, value: string | readonly string[] }} [when]  only with this choice (or one of these) of another
 *   field (e.g. a profile's own settings): hidden and left out of the options otherwise
 * @property {string} [omit]  a choice that stands for the option left out (the body as drawn is a config without `body`)
 * @property {boolean} [toolbar]  shown in the form's toolbar, beside its title, rather than among the fields
 * @property {keyof typeof GROUPS} [group]  which of the advanced groups it is in
 * @property {boolean} [optional]  an empty input leaves the option out (its default)
 */

/** The advanced fields' groups, in the form's order: what each is about. */
export const GROUPS = Object.freeze({
  evolved: 'what is evolved',
  how: 'how: the search',
  judged: 'judged by',
  where: 'where: the task and ground',
  run: 'the run',
});

/** @type {RunField[]} */
export const RUN_FIELDS = [
  // first: it fills the fields below it, which the user may still change
  { key: 'recipe', id: 'recipe', label: 'goal', type: 'select', value: NO_RECIPE, choices: RECIPE_CHOICES, omit: NO_RECIPE, toolbar: true,
    title: 'what the creature should learn to do; choosing one sets up the run for it (the advanced settings below show how; docs/recipes.md)' },
  { key: 'controller', id: 'controller', label: 'controller', type: 'select', value: DEFAULT_CONFIG.controller, group: 'evolved',
    choices: kindChoices(KINDS.controllers), title: kindsTitle('what drives the joints (docs/controllers.md)', KINDS.controllers) },
  { key: 'body', id: 'body', label: 'body', type: 'select', value: 'fixed', choices: BODY_CHOICES, omit: 'fixed', group: 'evolved',
    title: "whether the body evolves with the gait: as drawn, each bone's length, width and joint place within a range of the drawing, or those with mirrored limbs kept equal (docs/morphology.md; flat ground only)" },
  { key: 'bodyRange', id: 'body-range', label: 'body range', type: 'number', value: DEFAULT_BODY_RANGE, min: 0.05, max: MAX_BODY_RANGE, step: 0.05, when: { key: 'body', value: EVOLVING }, group: 'evolved',
    title: 'how far each size may stray from the drawn one, as a share (0.5: ±50%)' },
  { key: 'optimizer', id: 'optimizer', label: 'optimizer', type: 'select', value: DEFAULT_CONFIG.optimizer, group: 'how',
    choices: kindChoices(KINDS.optimizers), title: kindsTitle("the search; MAP-Elites' archive of different gaits appears below the replay when the run ends (docs/optimizers.md)", KINDS.optimizers) },
  // its label and hover text are the optimizer's own word for it (populationLabel): CMA-ES's is λ
  // empty: the optimizer's own default (CMA-ES's λ grows with the genes, and IPOP doubles it: a fixed 20 could pass the studio's limits)
  { key: 'populationSize', id: 'population', label: 'population', type: 'number', value: DEFAULT_CONFIG.populationSize, min: 2, step: 1, group: 'how', optional: true, title: 'individuals per generation' },
  { key: 'mutationRate', id: 'mutation', label: 'mutation', type: 'number', ...settingOf('optimizers', 'ga', 'mutationRate'), step: 0.05, group: 'how' },
  { key: 'elites', id: 'elites', label: 'elites', type: 'number', ...settingOf('optimizers', 'ga', 'elites'), step: 1, group: 'how' },
  { key: 'selection', id: 'selection', label: 'selection', type: 'select', ...settingOf('optimizers', 'ga', 'selection'), group: 'how' },
  // fewer than a CLI run's 300: a page's run is one to watch
  { key: 'generations', id: 'generations', label: 'generations', type: 'number', value: 100, min: 1, step: 1, when: { key: 'recipe', value: UNBUDGETED }, group: 'how', title: 'generations to run' },
  { key: 'evaluations', id: 'evaluations', label: 'evaluations', type: 'number', value: 6000, min: 1, step: 1, when: { key: 'recipe', value: BUDGETED }, group: 'how',
    title: "the run's budget: it ends after the generation that brings its evaluations to this" },
  { key: 'fitness', id: 'fitness', label: 'fitness', type: 'select', value: /** @type {string} */ (DEFAULT_CONFIG.fitness), group: 'judged',
    choices: kindChoices(KINDS.fitness), title: kindsTitle('what the run rewards (docs/fitness.md)', KINDS.fitness) },
  { key: 'locomotion.seconds', id: 'locomotion-seconds', label: 'seconds', type: 'number', ...settingOf('fitness', 'locomotion', 'seconds'), step: 1, group: 'judged' },
  // above 0, as the profile asks (an input's min is inclusive); the form asks for one target, not a list of them
  { key: 'locomotion.froude', id: 'locomotion-froude', label: 'Froude', type: 'number', ...settingOf('fitness', 'locomotion', 'froude'), min: 0.01, step: 0.05, group: 'judged' },
  { key: 'task', id: 'task', label: 'task', type: 'select', value: DEFAULT_CONFIG.task, group: 'where',
    choices: kindChoices(KINDS.tasks), title: kindsTitle('what the creature is asked to do; its terms are added to the fitness (docs/tasks.md)', KINDS.tasks) },
  { key: 'terrain', id: 'terrain', label: 'terrain', type: 'select', value: '', group: 'where',
    // a polyline is drawn, not chosen: it is the skeleton's own ground ("as drawn")
    choices: [{ value: '', label: 'as drawn', title: "the skeleton's own world.terrain" }, ...kindChoices(GROUNDS)],
    title: kindsTitle("the ground: as drawn (the skeleton's own world.terrain), or a kind whose sizes are in the creature's body lengths (docs/tasks.md)", GROUNDS), config: false },
  { key: 'terrainSeed', id: 'terrain-seed', label: 'terrain seed', type: 'number', value: 1, min: 0, step: 1, group: 'where', title: 'the seed of seeded terrain: the same seed gives the same ground', config: false },
  { key: 'terrainSamples', id: 'terrain-samples', label: 'terrain samples', type: 'number', value: 1, min: 1, max: 16, step: 1, group: 'where', title: 'score each individual over this many seeds of its terrain, to breed for a kind of ground rather than one track' },
  { key: 'seed', id: 'seed', label: 'seed', type: 'number', value: DEFAULT_CONFIG.seed, min: 0, step: 1, group: 'run', title: 'the same seed and settings give the same run' },
];
// a kind's own setting shows only while that kind is chosen: the registry says whose it is
for (const f of RUN_FIELDS) f.when ??= settingOwner(f.key) ?? undefined;

/**
 * A rendered field's input or select (both say their value as text), under
 * the form it was rendered in: every function here that reads or writes the
 * form is given it, so the page's other panels are never searched.
 * @param {HTMLElement} form
 * @param {RunField} f
 */
const inputOf = (form, f) => /** @type {HTMLInputElement} */ (within(form).part(f.id));
/** The field with option `key`, where the list has one (a test's own list of fields may not). */
const fieldWith = (/** @type {string} */ key, fields = RUN_FIELDS) => fields.find((f) => f.key === key);

/** The fields a recipe may fill: every recipe's settings, those it picks from the creature, and the ground. */
const RECIPE_KEYS = new Set([...Object.values(RECIPES).flatMap((r) => [...Object.keys(r.settings), ...Object.keys(r.byCreature ?? {})]), 'terrain']);

/**
 * The creature a skeleton document draws, or undefined while it is not valid.
 * @param {unknown} doc
 */
function modelOf(doc) {
  try {
    return doc ? validateSkeleton(doc) : undefined;
  } catch (e) {
    if (e instanceof SkelevoError) return undefined;
    throw e;
  }
}

/**
 * Fills the fields the chosen recipe sets, and sets every other field a
 * recipe may set back to its default, so that the form is the recipe's
 * settings (the user may change any of them after). `only`: just the fields
 * it picks from the creature (the drawing changed).
 * @param {HTMLElement} form  where the fields were rendered
 * @param {unknown} doc  the skeleton document drawn
 * @param {{ only?: 'picked' }} [which]
 * @param {RunField[]} [fields]
 */
export function fillFromRecipe(form, doc = undefined, { only } = {}, fields = RUN_FIELDS) {
  const field = fieldWith('recipe', fields);
  if (!field) return;
  const recipe = RECIPES[inputOf(form, field).value];
  if (!recipe) return;
  const model = modelOf(doc);
  const settings = recipeSettings(recipe.name, model);
  const picked = Object.keys(recipe.byCreature ?? {});
  for (const f of fields) {
    if (!RECIPE_KEYS.has(f.key) || (only === 'picked' && !picked.includes(f.key))) continue;
    // what it picks from a drawing that is not valid yet stays as it is
    if (picked.includes(f.key) && !model) continue;
    const value = f.key === 'terrain' ? recipe.terrain ?? '' : settings[f.key] ?? f.value;
    const input = inputOf(form, f);
    if (input.value === String(value)) continue;
    input.value = String(value);
    input.dispatchEvent(new Event('change', { bubbles: true })); // a profile's own fields show with it
  }
}

/**
 * Renders the fields into `form`: the advanced ones into its
 * #run-options-fields, a toolbar one beside its title.
 * @param {HTMLElement} form
 * @param {RunField[]} [fields]
 * @param {{ creature?: () => unknown }} [page]  creature: the skeleton document drawn, for a recipe that
 *   picks a setting from it (walk, its controller)
 */
export function renderRunOptions(form, fields = RUN_FIELDS, { creature } = {}) {
  const into = within(form).part('run-options-fields');
  // the groups, in their order, each made when its first field comes
  /** @type {Map<string, HTMLFieldSetElement>} */
  const groups = new Map();
  const groupOf = (/** @type {string} */ name) => {
    if (!groups.has(name)) {
      const set = document.createElement('fieldset');
      set.className = 'group';
      set.dataset.group = name;
      const legend = document.createElement('legend');
      legend.textContent = Object.hasOwn(GROUPS, name) ? GROUPS[/** @type {keyof typeof GROUPS} */ (name)] : name;
      set.append(legend);
      groups.set(name, set);
    }
    return /** @type {HTMLFieldSetElement} */ (groups.get(name));
  };
  for (const name of Object.keys(GROUPS)) if (fields.some((f) => f.group === name && !f.toolbar)) into.append(groupOf(name));
  for (const f of fields) {
    const label = document.createElement('label');
    label.className = f.toolbar ? 'toolbar-field' : `field field-${f.type}`;
    label.title = f.title;
    const select = f.type === 'select' ? document.createElement('select') : null;
    const box = select ? null : document.createElement('input');
    const input = select ?? /** @type {HTMLInputElement} */ (box);
    input.id = f.id;
    input.name = f.key;
    if (select) for (const c of f.choices ?? []) select.append(Object.assign(new Option(c.label, c.value), c.title ? { title: c.title } : {}));
    else if (box) box.type = f.type;
    if (box && f.type === 'checkbox') box.checked = Boolean(f.value);
    else input.value = String(f.value);
    for (const a of /** @type {const} */ (['min', 'max', 'step'])) if (f[a] !== undefined) input.setAttribute(a, String(f[a]));
    input.setAttribute('aria-describedby', 'options-error');
    const text = document.createElement('span');
    text.textContent = f.label;
    label.append(text, input);
    // beside the form's title, where it takes no row of its own (the replay stays on a laptop's first screen)
    const toolbar = f.toolbar ? form.querySelector('.toolbar h2') : null;
    if (toolbar) toolbar.after(label);
    else if (f.group) groupOf(f.group).append(label);
    else into.append(label);
  }
  // the population is what the optimizer calls it (CMA-ES's λ)
  const optimizerField = fieldWith('optimizer', fields);
  const optimizer = optimizerField && inputOf(form, optimizerField);
  const population = fieldWith('populationSize', fields);
  if (optimizer && population) {
    let shownFor = optimizer.value;
    const syncPopulation = () => {
      const words = populationWords(optimizer.value, population);
      const input = inputOf(form, population);
      const label = /** @type {HTMLElement} */ (input.parentElement);
      // an optimizer that sizes its own population starts from its default; the others from the form's
      const own = (/** @type {string} */ name) => OPTIMIZERS[name]?.populationKey !== 'populationSize';
      if (own(optimizer.value) !== own(shownFor)) input.value = own(optimizer.value) ? '' : String(population.value);
      shownFor = optimizer.value;
      input.placeholder = own(optimizer.value) ? 'default' : '';
      label.title = words.title;
      /** @type {HTMLElement} */ (label.firstElementChild).textContent = words.label;
    };
    optimizer.addEventListener('change', syncPopulation);
    syncPopulation();
  }
  // A field that belongs to one choice of another shows only with it.
  for (const f of fields) {
    if (!f.when) continue;
    const owner = fields.find((o) => o.key === f.when?.key);
    const select = owner && inputOf(form, owner);
    const label = /** @type {HTMLElement} */ (inputOf(form, f).parentElement);
    const sync = () => { label.hidden = !applies(form, f, fields); };
    select?.addEventListener('change', sync);
    sync();
  }
  const recipe = fieldWith('recipe', fields);
  if (recipe) inputOf(form, recipe).addEventListener('change', () => fillFromRecipe(form, creature?.(), {}, fields));
}

/**
 * The population field's words under an optimizer: its registry entry says
 * what "the population" is for it (lib/optimizers: CMA-ES's is λ of its
 * first run).
 * @param {string} name
 * @param {RunField} field
 */
export function populationWords(name, field) {
  const entry = OPTIMIZERS[name];
  if (!entry) return { label: field.label, title: field.title };
  const own = entry.populationKey !== 'populationSize';
  return {
    label: own ? `${field.label} (${entry.population.split(' ')[0]})` : field.label,
    title: `under ${entry.label}: ${entry.population}`,
  };
}

/** @type {Record<string, (v: string) => string | null>} */
const FIELD_WORDS = {
  optimizer: (v) => OPTIMIZERS[v]?.label ?? v,
  fitness: (v) => `${v} fitness`,
  controller: (v) => `the ${v} controller`,
  task: (v) => (v === DEFAULT_CONFIG.task ? null : `the ${v} task`),
};

/**
 * What the chosen goal asks of the creature (its recipe's plain line), and
 * the setup it recommends for the creature drawn: the settings it fills in,
 * those it picks from the creature included.
 * @param {string} chosen  the recipe the goal field names
 * @param {unknown} doc  the skeleton document drawn
 * @param {RunField[]} [fields]
 * @returns {{ summary: string, setup: string } | null}
 */
export function goalSetup(chosen, doc, fields = RUN_FIELDS) {
  const recipe = Object.hasOwn(RECIPES, chosen) ? RECIPES[chosen] : undefined;
  if (!recipe) return null;
  const model = modelOf(doc);
  const settings = recipeSettings(recipe.name, model);
  const valueOf = (/** @type {string} */ key) => settings[key] ?? fields.find((f) => f.key === key)?.value;
  const parts = ['fitness', 'optimizer', 'controller', 'task'].map((k) => (model || !Object.hasOwn(recipe.byCreature ?? {}, k) ? FIELD_WORDS[k](String(valueOf(k))) : null));
  const budget = BUDGETED.includes(recipe.name) ? `${Number(valueOf('evaluations')).toLocaleString('en')} evaluations` : `${valueOf('generations')} generations`;
  const ground = recipe.terrain ? `on ${recipe.terrain}` : null;
  const name = model ? `for ${model.name}` : 'for a valid creature';
  return { summary: recipe.summary, setup: `recommended ${name}: ${[...parts, budget, ground].filter(Boolean).join(', ')}` };
}

/**
 * Whether a field applies with the form's other choices as they are.
 * @param {HTMLElement} form
 * @param {RunField} f
 * @param {RunField[]} fields
 */
function applies(form, f, fields) {
  const when = f.when;
  if (!when) return true;
  const owner = fields.find((o) => o.key === when.key);
  if (!owner) return false;
  const chosen = inputOf(form, owner).value;
  return Array.isArray(when.value) ? when.value.includes(chosen) : chosen === when.value;
}

/**
 * @param {Record<string, any>} obj  the options (or config) being built: plain objects all the way down
 * @param {string} path  dotted
 * @param {unknown} value
 */
const setPath = (obj, path, value) => {
  const keys = path.split('.');
  let o = obj;
  for (const k of keys.slice(0, -1)) o = o[k] ??= {};
  o[keys[keys.length - 1]] = value;
};

/**
 * The field an error's path names: `populationSize`, or the server's `options.terrainSeed`.
 * @param {string} path
 */
export const fieldOf = (path, fields = RUN_FIELDS) => fields.find((f) => path === f.key || path === `options.${f.key}`);

/**
 * The options the form asks for, checked in the page by the library (as
 * the server will check them), or the first problem, in the form's words.
 * @param {HTMLElement} form
 * @returns {{ options: object, problem: null } | { options: null, problem: { field: RunField | undefined, message: string } }}
 */
export function readRunOptions(form, fields = RUN_FIELDS) {
  const options = {};
  const config = {};
  for (const f of fields) {
    if (!applies(form, f, fields)) continue;
    const input = inputOf(form, f);
    let value;
    if (f.type === 'checkbox') value = input.checked;
    else if (f.type === 'select') value = input.value;
    else {
      if (input.value.trim() === '' && f.optional) continue; // the library's default
      if (input.value.trim() === '') return { options: null, problem: { field: f, message: `${f.label}: enter a number` } };
      value = Number(input.value);
    }
    if (f.omit !== undefined && value === f.omit) continue;
    setPath(options, f.key, value);
    if (f.config !== false) setPath(config, f.key, value);
    if (f.key === 'terrainSeed' && !(typeof value === 'number' && Number.isInteger(value) && value >= 0 && value <= 0xffffffff)) {
      return { options: null, problem: { field: f, message: `${f.label}: expected an integer in [0, 4294967295], found ${input.value}` } };
    }
  }
  try {
    // the studio's limits, as the server will hold them (lib/support/limits.js)
    resolveConfig(config, { limits: STUDIO });
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e;
    return { options: null, problem: describeProblem(e.path, e.message, fields) };
  }
  return { options, problem: null };
}

/**
 * A library message about `path`, under the form's name for it.
 * @param {string | null | undefined} path
 * @param {string} message
 * @returns {{ field: RunField | undefined, message: string }}
 */
export function describeProblem(path, message, fields = RUN_FIELDS) {
  const field = fieldOf(path ?? '', fields);
  return { field, message: field ? `${field.label}: ${message}` : message };
}

/**
 * Shows a problem at its field, or clears every field's.
 * @param {HTMLElement} form
 * @param {{ field: RunField | undefined, message: string } | null} problem
 */
export function showProblem(form, problem, fields = RUN_FIELDS) {
  for (const f of fields) inputOf(form, f).setAttribute('aria-invalid', String(problem?.field === f));
  within(form).part('options-error').textContent = problem?.message ?? '';
}

/** @type {(obj: unknown, path: string) => unknown} */
const getPath = (obj, path) => path.split('.').reduce((o, k) => (o === null || typeof o !== 'object' ? undefined : /** @type {Record<string, unknown>} */ (o)[k]), obj);

/**
 * Fills the form with a run's own settings (its resolved config, and the
 * ground it runs on), so that what the form says is the run on screen and
 * start runs it again. A setting the form has no field for stays as it is.
 * @param {HTMLElement} form
 * @param {{ optimizer?: string, fromRecipe?: string } & Record<string, unknown>} config
 * @param {{ kind: string, seed?: number } | null} terrain
 */
export function showRunOptions(form, config, terrain, fields = RUN_FIELDS) {
  for (const f of fields) {
    const input = inputOf(form, f);
    let value = getPath(config, f.key);
    if (f.key === 'terrain') value = terrain && f.choices?.some((c) => c.value === terrain.kind) ? terrain.kind : '';
    if (f.key === 'terrainSeed') value = terrain?.seed;
    // an optimizer that keeps its population elsewhere (CMA-ES's λ) shows that one, or its default
    const key = OPTIMIZERS[String(config.optimizer)]?.populationKey;
    if (f.key === 'populationSize' && key && key !== 'populationSize') value = getPath(config, key) ?? '';
    // a run records the recipe it came from; the goal shows it, before the settings it fills are set from the run's own
    if (f.key === 'recipe') value = f.choices?.some((c) => c.value === config.fromRecipe) ? config.fromRecipe : f.omit;
    if (value === undefined && f.omit !== undefined) value = f.omit;
    if (value === undefined) continue;
    if (f.type === 'checkbox') input.checked = Boolean(value);
    else input.value = String(value);
    input.dispatchEvent(new Event('change', { bubbles: true })); // a profile's own fields show with it
  }
  showProblem(form, null, fields);
}
