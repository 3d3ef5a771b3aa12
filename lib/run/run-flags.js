// The run settings a user sets by name — the command line's flags, and the
// names its errors use — in one table. Each row says which config key (or
// run option) a flag sets, what kind of value it takes and what it means;
// choices and defaults come from the registries and DEFAULT_CONFIG, and a
// kind's own setting's help and default from the kind's rules, so a new
// optimizer, controller, profile or task shows up here with nothing to add.
// The bounds are not here: resolveConfig checks every value, once, and its
// errors name the flag through flagForPath.
import { DEFAULT_CONFIG } from './config.js';
import { OPTIMIZERS, OPTIMIZER_NAMES } from '../optimizers/index.js';
import { CONTROLLERS, CONTROLLER_NAMES } from '../controllers/index.js';
import { PROFILES } from '../fitness/index.js';
import { TASK_NAMES } from '../fitness/tasks.js';
import { SELECTIONS } from '../optimizers/ga/selection.js';
import { BODY_MODES, DEFAULT_BODY_RANGE } from '../creature/body.js';
import { OFFERED_KINDS, SEEDED_KINDS } from '../terrain/index.js';
import { RECIPES } from '../recipes/index.js';

/**
 * @typedef {object} RunFlag
 * @property {string} flag    its name on the command line, without the dashes
 * @property {string} [value] the placeholder of its value (none: a switch)
 * @property {'integer' | 'number' | 'numbers' | 'choice' | 'name' | 'switch'} type  numbers: one, or several separated by
 *   commas; name: a registry's name the library checks (with a "did you mean")
 * @property {readonly string[]} [choices]
 * @property {string} [key]     the config key it sets (a dotted path for a nested setting)
 * @property {string} [option]  or the run option (runEvolution's, or the creature's ground)
 * @property {unknown} [default]  what a run has without it (shown in help; never applied by the flag)
 * @property {string} help
 */

// each optimizer's default said with it: CMA-ES sizes its own, so one default for the flag would be wrong for it
const populations = Object.values(OPTIMIZERS).map((o) => `${o.name}: ${o.population}${o.populationKey === 'populationSize' ? ` (default ${DEFAULT_CONFIG.populationSize})` : ''}`).join('; ');

// the optimizer whose settings sit at the config's top level (the report's GA), and the profile that keeps its own
const TOP = /** @type {import('../optimizers/index.js').OptimizerEntry} */ (Object.values(OPTIMIZERS).find((o) => o.topLevelSettings));
const profileWith = /** @param {string} key */ (key) => /** @type {import('../fitness/index.js').FitnessProfile & { settings: NonNullable<import('../fitness/index.js').FitnessProfile['settings']> }} */ (Object.values(PROFILES).find((p) => p.settings?.key === key));

/**
 * A kind's setting as a flag: its help is the setting's own (its rule's
 * spec), said with the kind that has it, and its default the kind's.
 * @param {Omit<RunFlag, 'help'> & { key: string }} row
 * @param {{ defaults: Readonly<Record<string, any>>, rules: Readonly<Record<string, import('../support/options.js').Rule>> }} settings
 * @param {string} whose  e.g. "with --optimizer ga", "with --fitness locomotion"
 * @param {{ extra?: string, inHelp?: boolean }} [how]  extra: said after the setting's help; inHelp: the default
 *   said in the help rather than as the row's default (one that holds only with the kind)
 * @returns {RunFlag}
 */
function settingFlag(row, settings, whose, { extra = '', inHelp = false } = {}) {
  const name = /** @type {string} */ (row.key.split('.').at(-1));
  const given = settings.defaults[name];
  const help = `${whose}: ${settings.rules[name].spec?.description ?? name}${extra}${inHelp ? ` (default ${given})` : ''}`;
  return inHelp ? { ...row, help } : { ...row, default: given, help };
}
const locomotion = profileWith('locomotion');
const withLocomotion = `with --fitness ${locomotion.name}`;
const ga = `with --optimizer ${TOP.name}`;

/** @type {readonly RunFlag[]} */
export const RUN_FLAGS = Object.freeze([
  { flag: 'recipe', value: 'name', type: 'name', choices: Object.keys(RECIPES), key: 'recipe',
    help: `settings known to work, by goal, which the flags and --config given with it override (docs/recipes.md): ${Object.values(RECIPES).map((r) => `${r.name}: ${r.description}`).join('; ')}` },
  { flag: 'generations', value: 'n', type: 'integer', key: 'generations', default: DEFAULT_CONFIG.generations, help: 'generations to run' },
  { flag: 'population', value: 'n', type: 'integer', key: 'populationSize', help: `individuals per generation (${populations})` },
  settingFlag({ flag: 'mutation-rate', value: 'r', type: 'number', key: 'mutationRate' }, TOP.settings, ga),
  settingFlag({ flag: 'elites', value: 'k', type: 'integer', key: 'elites' }, TOP.settings, ga),
  settingFlag({ flag: 'selection', value: 'kind', type: 'choice', choices: Object.keys(SELECTIONS), key: 'selection' }, TOP.settings, ga,
    { extra: " (roulette is the report's; see docs/fitness.md)" }),
  { flag: 'seed', value: 's', type: 'integer', key: 'seed', default: DEFAULT_CONFIG.seed, help: 'random seed, an integer' },
  { flag: 'optimizer', value: 'name', type: 'choice', choices: OPTIMIZER_NAMES, key: 'optimizer', default: DEFAULT_CONFIG.optimizer, help: `the search: ${Object.values(OPTIMIZERS).map((o) => `${o.name}, ${o.description}`).join('; ')} (see docs/optimizers.md)` },
  { flag: 'controller', value: 'kind', type: 'choice', choices: CONTROLLER_NAMES, key: 'controller', default: DEFAULT_CONFIG.controller, help: `what drives the joints: ${Object.values(CONTROLLERS).map((k) => `${k.name}, ${k.description}`).join('; ')} (see docs/controllers.md); its settings go in --config` },
  { flag: 'body', value: 'mode', type: 'choice', choices: BODY_MODES, key: 'body', default: 'fixed', help: 'whether the body evolves too: the drawn body, each bone\'s length, width and joint place as genes, or those with mirrored limbs kept equal (see docs/morphology.md)' },
  { flag: 'body-range', value: 'r', type: 'number', key: 'bodyRange', help: `with --body proportions or symmetric-proportions: how far its sizes may stray from the drawn ones, as a share (default ${DEFAULT_BODY_RANGE}: ±${DEFAULT_BODY_RANGE * 100}%)` },
  { flag: 'perturb-train', value: 'k', type: 'integer', key: 'perturbTrain', help: 'score each individual by the worst of k disturbed trials (a push on the torso, ground friction ±30%), to breed robust gaits' },
  { flag: 'evaluations', value: 'n', type: 'integer', key: 'evaluations', help: 'a budget of evaluations, for every optimizer: the run ends after the generation that reaches it (given alone, it is the only limit; the locomotion profile sets one of its own)' },
  { flag: 'steps', value: 'n', type: 'integer', key: 'maxSteps', default: DEFAULT_CONFIG.maxSteps, help: 'physics steps per evaluation, 60 per simulated second' },
  { flag: 'motor-strength', value: 'x', type: 'number', key: 'motorStrength', default: DEFAULT_CONFIG.motorStrength, help: 'motor torque scale, times the creature\'s weight and bone length (docs/fitness.md, "Motors")' },
  { flag: 'stop-at-goal', type: 'switch', key: 'stopAtGoal', help: 'stop at the first generation whose elite reaches the goal' },
  { flag: 'fitness', value: 'profile', type: 'choice', choices: Object.keys(PROFILES), key: 'fitness', default: DEFAULT_CONFIG.fitness, help: `fitness profile: ${Object.values(PROFILES).map((p) => `${p.name}, ${p.description ?? 'the reference report\'s'}`).join('; ')} (see docs/fitness.md); a profile of your own goes in --config` },
  settingFlag({ flag: 'seconds', value: 's', type: 'number', key: `${locomotion.settings.key}.seconds` }, locomotion.settings, withLocomotion, { inHelp: true }),
  settingFlag({ flag: 'froude', value: 'F[,F…]', type: 'numbers', key: `${locomotion.settings.key}.froude` }, locomotion.settings, withLocomotion,
    { extra: '; people walk near 0.25 and run from 0.5, several are comma-separated, and going faster than asked costs as going slower does', inHelp: true }),
  { flag: 'task', value: 'kind', type: 'choice', choices: TASK_NAMES, key: 'task', default: DEFAULT_CONFIG.task, help: 'what the creature is asked to do (see docs/tasks.md)' },
  { flag: 'terrain-samples', value: 'k', type: 'integer', key: 'terrainSamples', default: DEFAULT_CONFIG.terrainSamples, help: 'score each individual over k terrain seeds (the terrain\'s seed and the ones after it), to breed for a kind of ground rather than one track' },
  { flag: 'terrain', value: 'kind', type: 'choice', choices: OFFERED_KINDS, option: 'terrain', help: `the ground, over the skeleton's own: ${OFFERED_KINDS.join(', ')} (default: the skeleton's own, flat without one; sizes in the creature's body lengths; a polyline goes in the skeleton, see docs/terrain.md)` },
  { flag: 'terrain-seed', value: 's', type: 'integer', option: 'terrainSeed', help: `the seed of a seeded terrain (${SEEDED_KINDS.join(', ')}; default: the skeleton's, else 1)` },
]);

/** The run options (not config keys) whose errors name a flag of their own. */
const OPTION_FLAGS = Object.freeze({
  engine: 'engine', workers: 'workers', evaluationTimeout: 'eval-timeout', queue: 'queue', renderEvery: 'render-every',
  checkpointEvery: 'checkpoint-every', lockDuration: 'lock-duration', maxRuns: 'max-runs', outDir: 'out', resume: 'resume', force: 'force',
});

/**
 * The flag a user typed for the setting an error's path names (`seed`,
 * `locomotion.seconds`, `cmaes.populationSize`, `workers`), or null when no
 * flag sets it (a file's field, a setting only --config gives).
 * @param {string | undefined} path
 * @returns {string | null}
 */
export function flagForPath(path) {
  if (!path) return null;
  const row = RUN_FLAGS.find((r) => r.key === path || r.option === path)
    ?? RUN_FLAGS.find((r) => r.key && Object.values(OPTIMIZERS).some((o) => o.populationKey === path && r.key === 'populationSize'));
  if (row) return `--${row.flag}`;
  return Object.hasOwn(OPTION_FLAGS, path) ? `--${OPTION_FLAGS[/** @type {keyof typeof OPTION_FLAGS} */ (path)]}` : null;
}

/**
 * A config from the run flags a user gave (by flag name, values parsed),
 * laid over `base` (a --config file's settings): each to its key, nested
 * settings merged into the base's, and the population to the optimizer's
 * own (CMA-ES sizes its first run from it; see each optimizer's `population`).
 * @param {Record<string, unknown>} given  flag name → value, only what was given
 * @param {Partial<import('./config.js').RunConfig>} [base]
 * @returns {Partial<import('./config.js').RunConfig>}
 */
export function configFromFlags(given, base = {}) {
  /** @type {Record<string, any>} */
  const config = { ...base };
  for (const row of RUN_FLAGS) {
    if (!row.key || !Object.hasOwn(given, row.flag) || given[row.flag] === undefined) continue;
    const [head, tail] = row.key.split('.');
    if (tail) config[head] = { ...config[head], [tail]: given[row.flag] };
    else config[head] = given[row.flag];
  }
  // the optimizer the run will have: its own, else its recipe's (walk's CMA-ES sizes its first run from it)
  const recipe = typeof config.recipe === 'string' && Object.hasOwn(RECIPES, config.recipe) ? RECIPES[config.recipe] : undefined;
  const optimizer = config.optimizer ?? /** @type {string | undefined} */ (recipe?.settings.optimizer) ?? DEFAULT_CONFIG.optimizer;
  const key = OPTIMIZERS[optimizer]?.populationKey;
  if (Object.hasOwn(given, 'population') && key && key !== 'populationSize') {
    const [head, tail] = key.split('.');
    config[head] = { ...config[head], [tail]: config.populationSize };
    delete config.populationSize;
  }
  return config;
}
