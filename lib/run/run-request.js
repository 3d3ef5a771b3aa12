// A run the page asks for (POST /api/runs: { skeleton, options }), checked
// as strictly as the CLI's and within the studio's limits, before anything
// starts: the skeleton, the options, the ground they put it on, and what the
// whole run would ask for.
import { withTerrain } from '../creature/ground.js';
import { SEEDED_KINDS } from '../terrain/index.js';
import { checkRun } from './check-run.js';
import { SkelevoError, ConfigError } from '../support/errors.js';
import { isPlainObject } from '../support/options.js';
import { RECIPES } from '../recipes/index.js';
import { OPTIMIZERS } from '../optimizers/index.js';
import { studioSkeleton, studioConfig, checkStudioRun, STUDIO_LIMITS } from './studio-limits.js';

/**
 * Run options from the page. `terrain` and `terrainSeed` are the CLI's
 * --terrain and --terrain-seed: they set the skeleton's ground (a seed only
 * where the kind has one).
 * @param {unknown} o
 * @param {import('../creature/skeleton.js').SkeletonModel} model  the posted creature, for a recipe that picks from it
 */
function runOptions(o, model) {
  if (o === null || typeof o !== 'object' || Array.isArray(o)) throw new SkelevoError('expected an object', { path: 'options' });
  const { workers, terrain, terrainSeed, ...config } = /** @type {any} */ (o);
  if (workers !== undefined) {
    throw new SkelevoError('the studio\'s runs share its pool of worker threads (skelevo studio --workers N): a run cannot ask for threads of its own', { path: 'options.workers' });
  }
  return { config: studioConfig(optimizerPopulation(config), model), terrain: terrain === '' ? undefined : terrain, terrainSeed };
}

/**
 * An optimizer may keep its population elsewhere than populationSize
 * (CMA-ES reads its λ from cmaes.populationSize): the page's one population
 * field would be ignored under it (the form said 20, the run evaluated 16,
 * config.json recorded 20). The field is that optimizer's population there,
 * so that the run evaluates what the form says and config.json records what
 * ran; the nested setting given as such wins. As the CLI's --population does
 * (configFromFlags).
 * @param {any} config
 */
function optimizerPopulation(config) {
  // the optimizer the run will have: its own, else its recipe's (walk's is CMA-ES)
  const recipe = typeof config.recipe === 'string' && Object.hasOwn(RECIPES, config.recipe) ? RECIPES[config.recipe] : undefined;
  const key = OPTIMIZERS[config.optimizer ?? recipe?.settings.optimizer ?? '']?.populationKey;
  if (!key || key === 'populationSize' || config.populationSize === undefined) return config;
  const [head, tail] = key.split('.');
  const own = isPlainObject(config[head]) ? config[head] : undefined;
  if (config[head] !== undefined && !own) return config; // malformed: the library's message names it
  if (own?.[tail] !== undefined) return config;
  // populationSize kept as well: the form shows the run's own settings again from it
  return { ...config, [head]: { ...own, [tail]: config.populationSize } };
}

/**
 * The posted skeleton on the ground the options ask for.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {{ terrain?: string, terrainSeed?: number }} options
 */
function onTerrain(model, { terrain, terrainSeed }) {
  const kind = terrain ?? model.world.terrain.kind;
  try {
    return withTerrain(model, { kind: terrain, seed: SEEDED_KINDS.includes(kind) ? terrainSeed : undefined }, { limits: STUDIO_LIMITS });
  } catch (e) {
    if (e instanceof SkelevoError && (e.path === 'terrain' || e.path === 'terrainSeed')) e.path = `options.${e.path}`;
    throw e;
  }
}

/**
 * @param {unknown} body  the request's JSON; `watch: true` starts the run in watch mode, waiting
 *   for the page's view from its first generation (a page that asked once the run had started
 *   would miss the generations bred meanwhile); it is the page's, and changes nothing the run computes
 * @returns {{ model: import('../creature/skeleton.js').SkeletonModel, config: import('./config.js').RunConfig, watch: boolean }}
 * @throws {SkelevoError}  the one line the page shows, at the field its path names
 */
export function checkRunRequest(body) {
  const b = /** @type {any} */ (body);
  const watch = b?.watch ?? false;
  if (typeof watch !== 'boolean') throw new ConfigError(`expected true or false, found ${JSON.stringify(watch)?.slice(0, 40)}`, { path: 'watch' });
  const model = studioSkeleton(b?.skeleton);
  const { config, ...ground } = runOptions(b?.options ?? {}, model);
  const onGround = onTerrain(model, ground);
  // the library's checks, once (the run that starts takes the pair as checked), then the studio's tighter limits
  checkRun(onGround, config);
  checkStudioRun(onGround, config);
  return { model: onGround, config, watch };
}
