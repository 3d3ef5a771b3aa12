// A run the page asks for (POST /api/runs: { skeleton, options }), checked
// as strictly as the CLI's and within the studio's limits, before anything
// starts: the skeleton, the options, the ground they put it on, and what the
// whole run would ask for.
import { withTerrain } from '../../creature/terrain.js';
import { SEEDED_KINDS } from '../../terrain/index.js';
import { checkRun } from '../../run/check-run.js';
import { SkelevoError } from '../../support/errors.js';
import { studioSkeleton, studioConfig, checkStudioRun, STUDIO_LIMITS } from './limits.js';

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
  return { config: studioConfig(cmaesPopulation(config)), terrain: terrain === '' ? undefined : terrain, terrainSeed };
}

/**
 * CMA-ES reads its λ from cmaes.populationSize, not populationSize: the
 * page's one population field would be ignored under it (the form said 20,
 * the run evaluated 16, config.json recorded 20). The field is λ there, so
 * that the run evaluates what the form says and config.json records what ran;
 * a cmaes.populationSize given as such wins.
 * @param {any} config
 */
function cmaesPopulation(config) {
  if (config.optimizer !== 'cmaes' || config.populationSize === undefined) return config;
  const cmaes = config.cmaes !== null && typeof config.cmaes === 'object' && !Array.isArray(config.cmaes) ? config.cmaes : undefined;
  if (config.cmaes !== undefined && !cmaes) return config; // a malformed cmaes: the library's message names it
  if (cmaes?.populationSize !== undefined) return config;
  return { ...config, cmaes: { ...cmaes, populationSize: config.populationSize } };
}

/** The posted skeleton on the ground the options ask for. */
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
 * @param {unknown} body  the request's JSON
 * @returns {{ model: import('../../creature/skeleton.js').SkeletonModel, config: import('../../run/config.js').RunConfig }}
 * @throws {SkelevoError}  the one line the page shows, at the field its path names
 */
export function checkRunRequest(body) {
  const b = /** @type {any} */ (body);
  const model = studioSkeleton(b?.skeleton);
  const { config, ...ground } = runOptions(b?.options ?? {});
  const onGround = onTerrain(model, ground);
  // the library's checks, once (the run that starts takes the pair as checked), then the studio's tighter limits
  checkRun(onGround, config);
  checkStudioRun(onGround, config);
  return { model: onGround, config };
}
