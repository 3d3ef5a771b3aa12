// A run's parts composed into the pair it evolves, and a run the page asks
// for (POST /api/runs: { skeleton, options }) read into those parts. One
// composition for every door: Node's prepareRun() (the CLI, the studio's
// server, the library) and the page's own runs call runParts(), so a
// creature, a ground and settings make the same run wherever they are given.
import { withTerrain } from '../creature/ground.js';
import { isFlat, hasSeed } from '../terrain/index.js';
import { checkRun } from './check-run.js';
import { checkRunLimits } from './run-limits.js';
import { resolveConfig } from './config.js';
import { SkelevoError, ConfigError } from '../support/errors.js';
import { isPlainObject } from '../support/options.js';
import { RECIPES, resolveRecipe } from '../recipes/index.js';
import { OPTIMIZERS } from '../optimizers/index.js';
import { studioSkeleton, STUDIO_LIMITS } from './studio-limits.js';

/**
 * The ground a run goes on: what it asks for, with the kind its recipe is
 * meant for (climb: stairs) when it names no kind and the creature was drawn
 * on flat ground (a ground the user drew or named is theirs).
 * @param {Partial<import('./config.js').RunConfig> | undefined} options
 * @param {import('../creature/skeleton.js').SkeletonModel} drawn
 * @param {{ kind?: string, seed?: number } | undefined} terrain
 */
function recipeGround(options, drawn, terrain) {
  const name = /** @type {any} */ (options)?.recipe;
  if (name === undefined || terrain?.kind !== undefined || !isFlat(drawn.world.terrain.kind)) return terrain;
  const kind = resolveRecipe(name).terrain;
  return kind ? { ...terrain, kind } : terrain;
}

/**
 * A new run's creature on its ground and its settings resolved, the pair
 * checked: the one place a run's config is resolved (everything downstream
 * takes it as it is).
 * @param {{ model: import('../creature/skeleton.js').SkeletonModel, terrain?: { kind?: string, seed?: number },
 *   config?: Partial<import('./config.js').RunConfig>, limits?: import('../support/limits.js').Limits }} parts
 *   limits: a profile tighter than the library's the run must keep (the studio's)
 * @returns {{ model: import('../creature/skeleton.js').SkeletonModel, config: import('./config.js').RunConfig }}
 */
export function runParts({ model: drawn, terrain, config: options, limits }) {
  const ground = recipeGround(options, drawn, terrain);
  const model = ground ? withTerrain(drawn, ground, limits ? { limits } : {}) : drawn;
  const config = resolveConfig(options, limits ? { model, limits } : { model });
  // the library's checks, once (the run takes the pair as checked), then a tighter profile's
  checkRun(model, config);
  if (limits) checkRunLimits(model, config, { limits });
  return { model, config };
}

/**
 * Run options from the page. `terrain` and `terrainSeed` are the CLI's
 * --terrain and --terrain-seed: they set the skeleton's ground (a seed only
 * where the kind has one).
 * @param {unknown} o
 */
function runOptions(o) {
  if (o === null || typeof o !== 'object' || Array.isArray(o)) throw new SkelevoError('expected an object', { path: 'options' });
  const { workers, terrain, terrainSeed, ...config } = /** @type {any} */ (o);
  if (workers !== undefined) {
    throw new SkelevoError('the studio\'s runs share its pool of worker threads (skelevo studio --workers N): a run cannot ask for threads of its own', { path: 'options.workers' });
  }
  return { config: optimizerPopulation(config), terrain: terrain === '' ? undefined : terrain, terrainSeed };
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
 * The ground the page asks for, as a run request's terrain: a seed only where
 * the kind has one, and "as drawn" meaning the drawn ground even under a
 * recipe that is meant for another (the page shows that recipe's ground in
 * its menu: what it sends is the user's choice).
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {{ terrain?: string, terrainSeed?: number }} options
 */
function pageGround(model, { terrain, terrainSeed }) {
  const kind = terrain ?? model.world.terrain.kind;
  const seed = hasSeed(kind) ? terrainSeed : undefined;
  if (terrain === undefined && seed === undefined) return isFlat(kind) ? { kind } : undefined;
  return { kind: terrain, seed };
}

/**
 * The page's fields that set the ground are its options' (options.terrain,
 * options.terrainSeed): an error at one names it there.
 * @param {unknown} e
 */
export function atPageField(e) {
  if (e instanceof SkelevoError && (e.path === 'terrain' || e.path === 'terrainSeed')) e.path = `options.${e.path}`;
  return e;
}

/**
 * A posted run read into a run request's parts, checked as far as the page's
 * own fields go (the skeleton within the studio's limits, the options'
 * shape); the parts are resolved and checked by runParts() or prepareRun(),
 * within STUDIO_LIMITS.
 * @param {unknown} body  the request's JSON; `watch: true` starts the run in watch mode, waiting
 *   for the page's view from its first generation (a page that asked once the run had started
 *   would miss the generations bred meanwhile); it is the page's, and changes nothing the run computes
 * @returns {{ request: { model: import('../creature/skeleton.js').SkeletonModel, terrain?: { kind?: string, seed?: number },
 *   config: Partial<import('./config.js').RunConfig> }, watch: boolean }}
 * @throws {SkelevoError}  the one line the page shows, at the field its path names
 */
export function readRunRequest(body) {
  const b = /** @type {any} */ (body);
  const watch = b?.watch ?? false;
  if (typeof watch !== 'boolean') throw new ConfigError(`expected true or false, found ${JSON.stringify(watch)?.slice(0, 40)}`, { path: 'watch' });
  const model = studioSkeleton(b?.skeleton);
  const { config, ...ground } = runOptions(b?.options ?? {});
  return { request: { model, terrain: pageGround(model, ground), config }, watch };
}

/**
 * A posted run composed and checked within the studio's limits, before
 * anything starts (where no prepareRun() is: the page's own runs, a shared
 * link, an estimate).
 * @param {unknown} body  see readRunRequest
 * @returns {{ model: import('../creature/skeleton.js').SkeletonModel, config: import('./config.js').RunConfig, watch: boolean }}
 * @throws {SkelevoError}  the one line the page shows, at the field its path names
 */
export function checkRunRequest(body) {
  const { request, watch } = readRunRequest(body);
  try {
    return { ...runParts({ ...request, limits: STUDIO_LIMITS }), watch };
  } catch (e) {
    throw atPageField(e);
  }
}
