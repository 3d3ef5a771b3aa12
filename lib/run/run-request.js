// A run the page asks for (POST /api/runs: { skeleton, options }), checked
// as strictly as the CLI's and within the studio's limits, before anything
// starts: the skeleton, the options, the ground they put it on, and what the
// whole run would ask for.
import { withTerrain } from '../creature/ground.js';
import { SEEDED_KINDS } from '../terrain/index.js';
import { checkRun } from './check-run.js';
import { SkelevoError } from '../support/errors.js';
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
  return { config: studioConfig(config, model), terrain: terrain === '' ? undefined : terrain, terrainSeed };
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
 * @returns {{ model: import('../creature/skeleton.js').SkeletonModel, config: import('./config.js').RunConfig }}
 * @throws {SkelevoError}  the one line the page shows, at the field its path names
 */
export function checkRunRequest(body) {
  const b = /** @type {any} */ (body);
  const model = studioSkeleton(b?.skeleton);
  const { config, ...ground } = runOptions(b?.options ?? {}, model);
  const onGround = onTerrain(model, ground);
  // the library's checks, once (the run that starts takes the pair as checked), then the studio's tighter limits
  checkRun(onGround, config);
  checkStudioRun(onGround, config);
  return { model: onGround, config };
}
