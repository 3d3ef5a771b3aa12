// Run configuration: one defaults object, one merge, one validation with
// exact messages. Numbers are the reference report's where it gives them.
import { ConfigError } from '../support/errors.js';
import { SIMULATION_DEFAULTS } from '../simulation/simulate.js';
import { DEFAULT_FITNESS_WEIGHTS, resolveProfile, reportProfile, TERMS, PROFILES, LEGACY_PROFILES } from '../fitness/index.js';
import { TASK_NAMES, DEFAULT_TASK, resolveTask } from '../fitness/tasks.js';
import { GA_DEFAULTS, GA_RUN_SETTINGS } from '../optimizers/ga/genetic-algorithm.js';
import { OPTIMIZERS, OPTIMIZER_NAMES } from '../optimizers/index.js';
import { checkOptions, integerIn, numberIn, boolean, oneOf, plainObject, seedRule, isPlainObject } from '../support/options.js';
import { GAIT_MEASURES } from '../gait/descriptors.js';
import { CONTROLLERS, CONTROLLER_NAMES, CONTROLLER_MEASURES, DEFAULT_CONTROLLER, resolveControllerConfig, controllerSpec } from '../controllers/index.js';
import { LIBRARY_LIMITS as LIB, LIMITS } from '../support/limits.js';
import { checkConfigLimits } from '../support/limit-checks.js';
import { isResolvedConfig, markResolved } from '../support/resolved.js';
import { BODY_MODES, MAX_BODY_RANGE, DEFAULT_BODY_RANGE, BODY_MEASURES, bodySpec } from '../creature/body.js';
import { applyRecipe } from '../recipes/index.js';
import { MEASURES, DEFAULT_DESCRIPTOR } from './descriptors.js';

/** What the problem names for an optimizer's settings: an archive's measures, and its behaviour space by default. */
const OPTIMIZER_PROBLEM = Object.freeze({ measures: MEASURES, descriptor: DEFAULT_DESCRIPTOR });

/** The GA's own settings, at the top level of a config. */
const GA_SETTING_KEYS = Object.freeze(Object.keys(GA_RUN_SETTINGS.rules));

/**
 * The config keys where a registry's kinds keep their settings, each an
 * object that its kind's own rules check once the kind is known (and that
 * another kind's run refuses): taken from the registries, so that a new kind
 * with settings needs no line here.
 * @param {Iterable<string | null | undefined>} keys
 */
const settingsObjects = (keys) => Object.fromEntries([...new Set(keys)].filter(Boolean).map((k) => [k, plainObject]));

/**
 * A value as a user may give it: a default's literal type (Object.freeze
 * keeps 0.3 as 0.3) widened to its primitive.
 * @template V
 * @typedef {V extends number ? number : V extends string ? string : V extends boolean ? boolean : V} Widened
 */

/**
 * Some of a kind's settings, typed from its frozen defaults.
 * @template T
 * @typedef {{ [K in keyof T]?: Widened<T[K]> }} GivenSettings
 */

/**
 * A registry entry's key for its settings as RunConfig names it: none for a
 * kind with none (null), or for one that types its key as any string, which
 * would let any key through.
 * @template K
 * @typedef {K extends string ? (string extends K ? never : K) : never} OwnKey
 */

/** @typedef {import('../optimizers/index.js').OptimizerRegistry} Optimizers */
/** @typedef {import('../controllers/index.js').ControllerRegistry} Controllers */
/** @typedef {typeof import('../fitness/index.js').PROFILES} Profiles  the offered ones: a legacy profile keeps an offered one's key */

/**
 * Each entry of a registry, under its name: the key RunConfig keeps its settings under, and their type.
 * @typedef {{ [N in keyof Optimizers]: { key: OwnKey<Optimizers[N]['settingsKey']>,
 *   settings: Partial<ReturnType<NonNullable<Optimizers[N]['resolveSettings']>>> } }} OptimizerSettings
 * @typedef {{ [N in keyof Controllers]: { key: OwnKey<Controllers[N]['settingsKey']>, settings: GivenSettings<Controllers[N]['defaults']> } }} ControllerSettings
 * @typedef {{ [N in keyof Profiles]: { key: OwnKey<NonNullable<Profiles[N]['settings']>['key']>,
 *   settings: GivenSettings<NonNullable<Profiles[N]['settings']>['defaults']> } }} ProfileSettings
 */

/**
 * One registry's keys of RunConfig: each entry's settings under its key. A
 * key that is its entry's name is kept by a filter, which is what lets the
 * entry's description in its registry reach the key's tooltip in an editor:
 * TypeScript links a mapped property to the one it came from only when the
 * key is kept, never when renamed (checked with tsc 5.9's quickinfo), so a
 * key renamed from its entry's name (map-elites' mapElites) comes from the
 * second half, with no description. -readonly: the registries are frozen,
 * and a config's keys are not.
 * @template {Record<string, { key: string, settings: unknown }>} M
 * @typedef {{ -readonly [N in keyof M as N & M[N]['key']]?: M[N]['settings'] }
 *   & { -readonly [N in keyof M as N extends M[N]['key'] ? never : M[N]['key']]?: M[N]['settings'] }} KeysOf
 */

/**
 * The settings each kind keeps under its own key of a config (its registry
 * entry's `settingsKey`, or a fitness profile's `settings.key`), each given
 * in part and filled from the kind's defaults (with that kind only: another
 * kind's are refused). Derived from the registries, each entry typed with its
 * own key and settings: a new kind's key appears here with its entry.
 * @typedef {KeysOf<OptimizerSettings> & KeysOf<ControllerSettings> & KeysOf<ProfileSettings>} KindSettings
 */

/**
 * @typedef {RunSettings & KindSettings} RunConfig
 */

/**
 * Every setting of a run but those a kind keeps under its own key (KindSettings).
 * @typedef {object} RunSettings
 * @property {number} seed            random seed, integer in [0, 2^32)
 * @property {number} generations     generations to run (generation 0 is the random one)
 * @property {number} populationSize  individuals per generation, elites included (20)
 * @property {number} mutationRate    per-gene resampling probability (0.35)
 * @property {number} elites          best-of-run individuals carried over unchanged (1)
 * @property {number} crossoverRate   probability a selected pair is crossed (1)
 * @property {'roulette' | 'rank' | 'tournament'} selection  how the GA picks parents ('roulette', the report's)
 * @property {number} timeStep        s (1/60)
 * @property {number} velocityIterations (8)
 * @property {number} positionIterations (3)
 * @property {number} maxSteps        steps per evaluation (1200 = 20 s)
 * @property {number} motorStrength   motor torque scale (see motorTorques)
 * @property {number} [jointSpeed]    the motors' top speed, radians per natural time √(size/g), whatever the
 *   controller asks (absent or 0: the controller's own limits only; the locomotion profile sets one)
 * @property {string | { name: string, terms: Record<string, number>, endWhenFallen?: boolean }} fitness
 *   the fitness profile: 'report' (the default, the reference report's), 'natural', or a definition
 * @property {Record<string, number>} fitnessWeights  the profile's term weights, over its defaults
 * @property {boolean} stopAtGoal     end the run at the first generation whose elite reaches the goal
 * @property {string} task  what the creature is asked to do, a name in TASKS ('distance',
 *   the goal line); the task's terms are added to the profile's (lib/fitness/tasks.js, docs/tasks.md)
 * @property {number} terrainSamples  terrain seeds each individual is scored over (1): the skeleton's
 *   terrain seed and the ones after it, so that the search breeds for a kind of ground, not one track
 * @property {string} optimizer  the search, a name in OPTIMIZERS (default: the report's GA)
 * @property {number} [evaluations]  a budget of evaluations, for every optimizer: the run ends after the
 *   first generation that brings the total to it (given without `generations`, only the budget binds)
 * @property {string} controller  what drives the joints, a name in CONTROLLERS (default: the report's open loop;
 *   lib/controllers/, docs/controllers.md)
 * @property {number} [perturbTrain]  score each individual by the worst of this many disturbed trials
 *   (lib/simulation/perturbation.js); absent or 0: one undisturbed trial, the report's
 * @property {'fixed' | 'proportions' | 'symmetric-proportions'} [body]  whether the body evolves with the
 *   controller (lib/creature/body.js, docs/morphology.md); absent: 'fixed', the drawn body
 * @property {number} [bodyRange]  how far an evolving body's sizes may stray from the drawn ones, as a share
 *   (0.5: ±50%; filled in when the body evolves)
 * @property {string} [recipe]  a recipe's name (lib/recipes/): its settings fill those the options leave out;
 *   options only, a resolved config records it as fromRecipe
 * @property {string} [fromRecipe]  the recipe the settings came from, information only: resolving the config
 *   again applies nothing from it
 */

/** @type {Readonly<RunConfig>} */
export const DEFAULT_CONFIG = Object.freeze({
  seed: GA_DEFAULTS.seed,
  generations: 300,
  populationSize: GA_DEFAULTS.populationSize,
  ...GA_RUN_SETTINGS.defaults,
  timeStep: SIMULATION_DEFAULTS.timeStep,
  velocityIterations: SIMULATION_DEFAULTS.velocityIterations,
  positionIterations: SIMULATION_DEFAULTS.positionIterations,
  maxSteps: SIMULATION_DEFAULTS.maxSteps,
  motorStrength: SIMULATION_DEFAULTS.motorStrength,
  fitness: 'report',
  fitnessWeights: DEFAULT_FITNESS_WEIGHTS,
  stopAtGoal: false,
  task: DEFAULT_TASK,
  terrainSamples: SIMULATION_DEFAULTS.terrainSamples,
  optimizer: 'ga',
  controller: DEFAULT_CONTROLLER,
});

// The library's limits (lib/support/limits.js) are these ranges; a tighter profile
// (the studio's, a queue worker's) is checked after them.
const RULES = {
  seed: seedRule,
  generations: integerIn(1, LIB.generations),
  populationSize: integerIn(2, LIB.populationSize),
  // the top-level settings of the optimizer that keeps them there (the report's GA)
  ...Object.assign({}, ...Object.values(OPTIMIZERS).map((o) => o.topLevelSettings?.rules ?? {})),
  elites: integerIn(0, LIB.populationSize),
  timeStep: numberIn(/** @type {number} */ (LIMITS.timeStep.min), LIB.timeStep),
  velocityIterations: integerIn(1, LIB.iterations),
  positionIterations: integerIn(1, LIB.iterations),
  maxSteps: integerIn(1, LIB.maxSteps),
  motorStrength: numberIn(0, 1e6, { openMin: true }),
  jointSpeed: numberIn(0, 1e3),
  stopAtGoal: boolean,
  task: oneOf(TASK_NAMES),
  terrainSamples: integerIn(1, LIB.terrainSamples),
  fitness: () => null, // checked by resolveProfile, with its own messages
  fitnessWeights: plainObject,
  optimizer: oneOf(OPTIMIZER_NAMES),
  evaluations: integerIn(1, LIB.evaluations),
  ...settingsObjects(Object.values(OPTIMIZERS).map((o) => o.settingsKey)),
  controller: oneOf(CONTROLLER_NAMES),
  ...settingsObjects(Object.values(CONTROLLERS).map((c) => c.settingsKey)),
  perturbTrain: integerIn(0, LIB.perturbTrain),
  ...settingsObjects([...Object.values(PROFILES), ...Object.values(LEGACY_PROFILES)].map((p) => p.settings?.key)),
  body: oneOf(BODY_MODES),
  bodyRange: numberIn(0, MAX_BODY_RANGE, { openMin: true }),
  // a recipe's name as recorded; any name, so that a file keeps validating after its recipe is gone
  fromRecipe: /** @param {unknown} v */ (v) => (typeof v === 'string' && v.length > 0 && v.length <= LIB.nameLength ? null : `expected a recipe's name (at most ${LIB.nameLength} characters)`),
};

/** Where each optimizer beyond the GA keeps its own settings in a config, and their resolver (the registry's). */
const SETTINGS = Object.freeze(Object.fromEntries(Object.values(OPTIMIZERS).filter((o) => o.settingsKey)
  .map((o) => [o.name, { key: /** @type {string} */ (o.settingsKey), resolve: /** @type {any} */ (o).resolveSettings }])));
const WEIGHT = numberIn(0, LIB.fitnessWeight);
const REPORT_WEIGHT_RULES = {
  goal: numberIn(0, LIB.fitnessWeight, { openMin: true }), backtrack: WEIGHT, headContact: WEIGHT, time: WEIGHT,
};
/** The weights a profile accepts: its own terms', each a number >= 0 (the report's goal > 0), and its task's. */
const weightRules = /** @param {import('../fitness/index.js').FitnessProfile} profile @param {import('../fitness/tasks.js').Task} task */ (profile, task) => ({
  ...(profile === reportProfile ? REPORT_WEIGHT_RULES : Object.fromEntries(Object.keys(profile.weights).map((k) => [k, WEIGHT]))),
  ...Object.fromEntries(Object.keys(task.terms).filter((t) => TERMS[t]).map((t) => [t, WEIGHT])),
});

/**
 * Merges options over the defaults and validates the result. Options left
 * undefined take their default; unknown options are refused.
 * A recipe (`options.recipe`) fills the settings the options leave out,
 * before anything else is resolved, so that the user's own always win.
 * @param {Partial<RunConfig>} [given]  the options
 * @param {{ file?: string, limits?: import('../support/limits.js').Limits, run?: boolean,
 *   model?: import('../creature/skeleton.js').SkeletonModel | null }} [where]  limits: a
 *   profile tighter than the library's (lib/support/limits.js) the config must keep too; run: false for the
 *   config of one simulation (an elite's replay), whose population and generations are not run; model: the
 *   creature, for a recipe that picks a setting from it (walk, its controller); null: not known yet, and
 *   what the recipe picks from it is left to the defaults (a settings file checked on its own)
 * @returns {RunConfig}
 */
export function resolveConfig(given = {}, { file, limits = LIB, run = true, model } = {}) {
  // Resolved once, where the run is prepared: what comes back resolved is
  // taken as it is (only a tighter profile of limits checks it again).
  if (isResolvedConfig(given)) {
    if (limits !== LIB) checkConfigLimits(/** @type {RunConfig} */ (given), limits, { file, run });
    return /** @type {RunConfig} */ (given);
  }
  const options = applyRecipe(given, { model, file });
  const config = checkOptions(RULES, DEFAULT_CONFIG, options, { file });
  const profile = resolveProfile(config.fitness, { file });
  const task = resolveTask(config.task, { file });
  resolveProfileSettings(config, options, profile, { file });
  config.fitnessWeights = checkOptions(weightRules(profile, task), { ...profile.weights, ...Object.fromEntries(Object.entries(task.terms).filter(([t]) => !(t in profile.weights))) }, options.fitnessWeights, { prefix: 'fitnessWeights.', file });
  // One nested object per optimizer beyond the GA, filled with its defaults
  // so that the run records every setting it used; another optimizer's
  // settings are refused, since the run would silently ignore them.
  for (const [name, { key, resolve }] of Object.entries(SETTINGS)) {
    if (config.optimizer === name) config[key] = resolve(options[key], { prefix: `${key}.`, file }, OPTIMIZER_PROBLEM);
    else if (options[key] !== undefined) {
      throw new ConfigError(`settings of an optimizer this run does not use (its optimizer is "${config.optimizer}")`, { path: key, file });
    }
  }
  // The GA's settings sit at the top level, where the report put them, so a
  // run of another optimizer would ignore them without a word: one other
  // than the GA's default is refused. (Every config.json records the
  // defaults, so a run of another optimizer still resolves from its file.)
  if (!OPTIMIZERS[config.optimizer].topLevelSettings) {
    for (const k of GA_SETTING_KEYS) {
      if (options[k] !== undefined && options[k] !== GA_RUN_SETTINGS.defaults[/** @type {keyof typeof GA_RUN_SETTINGS.defaults} */ (k)]) {
        throw new ConfigError(`a setting of the GA, which this run does not use (its optimizer is "${config.optimizer}")`, { path: k, file });
      }
    }
  }
  resolveControllerConfig(config, options, { file });
  resolveBodyConfig(config, { file });
  // A profile's own budget, for a run that sets no limit of its own.
  if (profile.budget && options.evaluations === undefined && options.generations === undefined) config.evaluations = profile.budget;
  // A budget given alone is the only limit: no generation evaluates fewer
  // than one individual, so the generation limit cannot bind before it.
  if (config.evaluations !== undefined && options.generations === undefined) config.generations = config.evaluations;
  if (config.elites >= config.populationSize) {
    throw new ConfigError(`expected fewer elites than the population (${config.populationSize}), found ${config.elites}`, { path: 'elites', file });
  }
  if (limits !== LIB) checkConfigLimits(/** @type {RunConfig} */ (config), limits, { file, run });
  return /** @type {RunConfig} */ (markResolved(config));
}

/**
 * Fills in the settings of a profile that has them (under its own key, e.g.
 * `config.locomotion`), and what the profile derives from them unless the
 * user gave it (its evaluation length, its motor strength); refuses the
 * settings of a profile the run does not use.
 * @param {Record<string, any>} config   the merged config, changed in place
 * @param {Record<string, any>} options  as given
 * @param {import('../fitness/index.js').FitnessProfile} profile
 * @param {{ file?: string }} where
 */
function resolveProfileSettings(config, options, profile, { file }) {
  for (const p of Object.values(PROFILES)) {
    if (!p.settings || p === profile || p.settings.key === profile.settings?.key) continue;
    const given = options[p.settings.key];
    if (given !== undefined) {
      // the first setting given, so that the CLI names the flag typed (--seconds, not locomotion)
      const first = isPlainObject(given) ? Object.keys(given)[0] : undefined;
      throw new ConfigError(`settings of a fitness profile this run does not use (its profile is "${profile.name}")`, { path: first ? `${p.settings.key}.${first}` : p.settings.key, file });
    }
  }
  if (!profile.settings) return;
  const { key, defaults, rules } = profile.settings;
  config[key] = checkOptions(rules, defaults, options[key], { prefix: `${key}.`, file });
  if (!profile.derive) return;
  for (const [k, v] of Object.entries(profile.derive(config[key], /** @type {{ timeStep: number }} */ (config)))) {
    if (options[k] === undefined) config[k] = v;
    else if (k === 'maxSteps' && options[k] !== v) {
      throw new ConfigError(`the ${profile.name} profile's evaluations last ${key}.seconds (${config[key].seconds} s = ${v} steps), found ${options[k]} steps: set the seconds instead`, { path: k, file });
    }
  }
}

/**
 * Fills in an evolving body's range (so the run records it) and refuses
 * what only an evolving body has on a run whose body is the drawn one, and
 * what an evolving body would make mean something else.
 * @param {Record<string, any>} config  changed in place
 * @param {{ file?: string }} where
 */
function resolveBodyConfig(config, { file }) {
  const evolving = (config.body ?? 'fixed') !== 'fixed';
  if (evolving) config.bodyRange ??= DEFAULT_BODY_RANGE;
  else if (config.bodyRange !== undefined) {
    throw new ConfigError('a body range is for a body that evolves: set body to "proportions" or "symmetric-proportions"', { path: 'bodyRange', file });
  }
  const names = config.mapElites?.descriptor?.names;
  if (!Array.isArray(names)) return;
  const body = names.find((n) => Object.hasOwn(BODY_MEASURES, n));
  if (body && !evolving) {
    throw new ConfigError(`the "${body}" measure describes an evolving body, and this run's body is the drawn one: set body to "proportions" or "symmetric-proportions"`, { path: 'mapElites.descriptor.names', file });
  }
  // a controller's measure reads a chromosome of its genes only
  const own = names.find((n) => Object.hasOwn(CONTROLLER_MEASURES, n));
  if (evolving && own) {
    throw new ConfigError(`the "${own}" measure reads ${CONTROLLER_MEASURES[own].kind} genes only, and this run's chromosome also holds body genes: name other measures`, { path: 'mapElites.descriptor.names', file });
  }
}

/**
 * The simulation options a config implies (the report's controller, one undisturbed trial, the distance task and one terrain sample add none).
 * @param {RunConfig} config
 */
export function simulationOptions(config) {
  const { timeStep, velocityIterations, positionIterations, maxSteps, motorStrength, fitness, fitnessWeights } = config;
  /** @type {Record<string, any> & { timeStep: number }} */
  const sim = { timeStep, velocityIterations, positionIterations, maxSteps, motorStrength, fitness, fitnessWeights };
  if ((config.jointSpeed ?? 0) > 0) sim.jointSpeed = config.jointSpeed;
  // the distance task on one track adds none either
  if ((config.task ?? DEFAULT_TASK) !== DEFAULT_TASK) sim.task = config.task;
  if ((config.terrainSamples ?? 1) !== 1) sim.terrainSamples = config.terrainSamples;
  // MAP-Elites places individuals by behaviour measured where they are
  // simulated: the names travel with the simulation settings to every worker.
  const optimizer = OPTIMIZERS[config.optimizer];
  // the one optimizer that keeps an archive, MAP-Elites, keeps its settings under mapElites
  const names = optimizer?.archive && optimizer.settingsKey ? config[/** @type {'mapElites'} */ (optimizer.settingsKey)]?.descriptor?.names : undefined;
  if (names?.some((n) => Object.hasOwn(GAIT_MEASURES, n) || Object.hasOwn(BODY_MEASURES, n))) sim.descriptor = [...names];
  if ((config.controller ?? DEFAULT_CONTROLLER) !== DEFAULT_CONTROLLER) sim.controller = controllerSpec(config);
  const body = bodySpec(config);
  if (body) sim.body = body;
  if ((config.perturbTrain ?? 0) > 0) sim.perturbTrain = { trials: config.perturbTrain, seed: config.seed };
  const settingsKey = typeof config.fitness === 'string' ? resolveProfile(config.fitness).settings?.key : undefined;
  if (settingsKey) sim.fitnessSettings = /** @type {Record<string, unknown>} */ (config)[settingsKey];
  return sim;
}
