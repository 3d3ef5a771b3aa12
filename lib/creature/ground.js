// A creature's ground for one seed (its terrain, built by lib/terrain/): built once and kept (every evaluation
// of a run asks for the same few), and checked, for a seed other than the
// document's own, that the creature does not start inside it.
import { buildTerrain, SEEDED_KINDS, TERRAIN_KINDS, FLAT, isFlat, isUserGround, hasSeed, groundWords } from '../terrain/index.js';
import { bodyLength, startOverlap, validateSkeleton } from './skeleton.js';
import { SkeletonError, ConfigError } from '../support/errors.js';
import { brief } from '../support/brief.js';
import { seedRule } from '../support/options.js';

/** Seeds kept per model: a run uses a handful; replays on unseen seeds add one each. */
const KEPT = 64;

/** @type {WeakMap<object, Map<number | undefined, import('../terrain/index.js').Terrain | null>>} */
const built = new WeakMap();

/**
 * The model's terrain with this seed (default: its own), or null on flat ground.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {number} [seed]
 * @returns {import('../terrain/index.js').Terrain | null}
 */
export function terrainFor(model, seed) {
  const spec = model.world.terrain;
  if (isFlat(spec.kind)) return null;
  const key = isUserGround(spec.kind) ? undefined : seed ?? spec.seed;
  let bySeed = built.get(model);
  if (!bySeed) built.set(model, bySeed = new Map());
  if (bySeed.has(key)) return /** @type {any} */ (bySeed.get(key));
  if (key !== spec.seed) {
    const overlap = startOverlap(model, key);
    if (overlap) throw new SkeletonError(overlap.message, { path: overlap.path });
  }
  const terrain = buildTerrain(spec, { goalX: model.head.x + model.goal.distance, L: bodyLength(model) }, key);
  if (bySeed.size >= KEPT) bySeed.delete(bySeed.keys().next().value);
  bySeed.set(key, terrain);
  return terrain;
}

/**
 * The seeds an individual is scored over: `samples` of them from `base`
 * (the terrain's own seed unless given), consecutively.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {number} samples
 * @param {number} [base]
 * @returns {(number | undefined)[]}  undefined: the terrain has no seed
 */
export function sampleSeeds(model, samples, base) {
  const spec = model.world.terrain;
  if (!hasSeed(spec.kind)) {
    if (samples > 1) {
      throw new ConfigError(`expected 1: ${groundWords(spec.kind)} has no seed, so every sample would be the same ground (terrainSamples is for seeded kinds: ${SEEDED_KINDS.join(', ')})`, { path: 'terrainSamples' });
    }
    return [undefined];
  }
  const first = base ?? /** @type {number} */ (spec.seed);
  return Array.from({ length: samples }, (_, k) => (first + k) >>> 0);
}

/**
 * Checks, before a run starts, that its terrain can be sampled this many
 * times and that the creature starts clear of the ground on every seed.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {number} samples
 */
export function checkTerrainSamples(model, samples) {
  for (const seed of sampleSeeds(model, samples)) terrainFor(model, seed);
}

/**
 * The model with its terrain set from run options (the CLI's --terrain and
 * --terrain-seed, the studio's menu): its skeleton document gets that
 * `world.terrain` and is validated again, so that the elite records the
 * ground it was bred on and a creature that would start inside it is
 * refused. A kind the document already has keeps its sizes; another kind
 * starts from its defaults. Nothing given, or flat ground on flat ground:
 * the model itself, so its document stays byte for byte what it was.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {{ kind?: string, seed?: number }} [options]
 * @param {{ limits?: import('../support/limits.js').Limits }} [where]  the limits the skeleton on its new
 *   ground must keep (lib/support/limits.js; default the library's)
 * @returns {import('./skeleton.js').SkeletonModel}
 */
export function withTerrain(model, { kind, seed } = {}, { limits } = {}) {
  if (kind === undefined && seed === undefined) return model;
  const doc = /** @type {any} */ (model.document);
  const current = doc.world?.terrain ?? { kind: FLAT };
  const k = kind ?? current.kind;
  if (!TERRAIN_KINDS.includes(k)) {
    throw new ConfigError(`expected one of ${TERRAIN_KINDS.join(', ')}, found ${brief(k)}`, { path: 'terrain' });
  }
  if (isUserGround(k) && current.kind !== k) {
    throw new ConfigError(`${groundWords(k)} is the user's own points: give it in the skeleton's world.terrain ({ "kind": "${k}", "points": [[x, y], …] })`, { path: 'terrain' });
  }
  if (seed !== undefined && !hasSeed(k)) {
    throw new ConfigError(`${groundWords(k)} has no seed (seeded kinds: ${SEEDED_KINDS.join(', ')})`, { path: 'terrainSeed' });
  }
  if (seed !== undefined && seedRule(seed)) {
    throw new ConfigError(`${seedRule(seed)}, found ${brief(seed)}`, { path: 'terrainSeed' });
  }
  if (isFlat(k) && isFlat(current.kind)) return model;
  const terrain = k === current.kind ? { ...current } : { kind: k };
  if (seed !== undefined) terrain.seed = seed;
  const world = { ...(doc.world ?? {}), terrain };
  if (isFlat(k)) delete world.terrain;
  return validateSkeleton({ ...doc, world }, limits ? { limits } : {});
}
