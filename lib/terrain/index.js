// Terrain: the ground a creature moves on, from the skeleton document's
// `world.terrain`. One generator per kind (this folder), each a pure
// function of its parameters, the creature's frame and its own seeded
// random source (sfc32, lib/support/random.js; never Math.random), so the same seed
// gives the same ground on every machine and every thread.
//
// Sizes default to multiples of the creature's own size L = bodyLength(model)
// (DEFAULTS of each kind), never per preset. Generated ground is level from
// far behind the creature to `start` (0.5 L ahead of its front by default),
// so that no seed can put a creature inside a hill; features run from there
// to END_MARGIN past the goal line, then the ground stays level.
import { createRandom } from '../support/random.js';
import { createPath, MIN_SEGMENT } from './path.js';
import { heightAt } from './geometry.js';
import { FLAT, GENERATORS, isFlat, isUserGround } from './kinds.js';
import { SkeletonError } from '../support/errors.js';
import { LIBRARY_LIMITS } from '../support/limits.js';

export { FLAT, GENERATORS, TERRAIN_KINDS, SEEDED_KINDS, OFFERED_KINDS, isFlat, isUserGround, hasSeed, groundWords, groundOfDocument } from './kinds.js';

/** A setting of a kind that scales its features rather than sizing them, and so is not in body lengths. @param {string} key */
export const isFactor = (key) => key === 'difficulty';

/**
 * What a kind's world.terrain may hold beyond its kind, seed and start, as
 * JSON-Schema-like specs (the skeleton schema's, generated from these): a
 * size in m, whose default is DEFAULTS' in body lengths, a factor, or a
 * generator's own schema (polyline's points).
 * @param {string} kind
 * @returns {Record<string, Record<string, unknown>>}
 */
export function terrainParamSpecs(kind) {
  const gen = /** @type {Record<string, any> | undefined} */ (/** @type {Record<string, Generator | undefined>} */ (GENERATORS)[kind]);
  return Object.fromEntries(Object.entries(gen?.PARAMS ?? {}).map(([k, p]) => {
    if (typeof p !== 'string') return [k, p];
    const v = gen?.DEFAULTS[k];
    return [k, { type: 'number', exclusiveMinimum: 0, description: isFactor(k) ? `${p} (default ${v})` : `${p}; default ${v} body lengths` }];
  }));
}

/** Default `start`: this many L ahead of the creature's front. */
export const RUNWAY = 0.5;
/** Features run this many L past the goal line. */
export const END_MARGIN = 2;
/** m: how far the ground reaches either way (as the flat ground's edge does). */
export const FAR = 1e4;
/** The seed of a seeded kind that names none. */
export const DEFAULT_TERRAIN_SEED = 1;
/**
 * Points a terrain may ask for when built for a simulation: twice the
 * library's limit, since validation checked the document's own seed against
 * the limit and another seed's features differ in size by a quarter at most.
 */
const BUILD_POINTS = 2 * LIBRARY_LIMITS.terrainPoints;

/**
 * @typedef {object} Frame  where the terrain's features go, m (world x)
 * @property {number} start  features begin here (the ground is level at y = 0 before it)
 * @property {number} end    they end here
 * @property {number} goalX  the goal line
 * @property {number} L      the creature's size, bodyLength(model)
 */

/**
 * @typedef {object} TerrainSpec  a skeleton's terrain, with every default filled in
 * @property {string} kind
 * @property {number} [seed]   seeded kinds
 * @property {number} [start]  generated kinds: m
 * @property {Record<string, any>} params  the kind's sizes, m (polyline: points)
 */

/**
 * @typedef {object} Terrain  the ground itself
 * @property {string} kind
 * @property {number | null} seed
 * @property {Float64Array} ground       x0, y0, x1, y1, …: one polyline, x never decreasing, FAR either way
 * @property {Float64Array[]} obstacles  each an outline standing on the ground, left to right
 * @property {Float64Array} surface      the ground with the obstacles on it: what a height is measured from
 */

/**
 * A generated kind's module (GENERATORS), as this file calls it: DEFAULTS, its sizes in L (a factor as it
 * is); generate, on the kind's own params (a method, so each module's narrower params fit), polyline's on
 * its points alone, giving the ground, the others drawing theirs on the path from the frame and the random source.
 * @typedef {{ DEFAULTS: Readonly<Record<string, number>>, generate(params: Record<string, any>, frame?: Frame,
 *   random?: import('../support/random.js').Random, path?: import('./path.js').Path): { ground?: number[], obstacles: number[][] } }} Generator
 */

/**
 * Fills in a terrain's defaults for a creature of size L.
 * @param {any} doc  world.terrain as the schema checked it
 * @param {{ L: number, front: number }} creature  its size and its front (largest x)
 * @returns {TerrainSpec}
 */
export function resolveTerrainSpec(doc, { L, front }) {
  const kind = doc?.kind ?? FLAT;
  if (isFlat(kind)) return { kind, params: {} };
  if (isUserGround(kind)) return { kind, params: { points: doc.points } };
  const gen = /** @type {Record<string, Generator>} */ (GENERATORS)[kind]; // a generated kind: the schema checked it
  const params = Object.fromEntries(Object.entries(gen.DEFAULTS).map(([k, v]) => [k, doc[k] ?? (isFactor(k) ? v : v * L)]));
  return { kind, seed: doc.seed ?? DEFAULT_TERRAIN_SEED, start: doc.start ?? front + RUNWAY * L, params };
}

/**
 * Builds the ground of a spec, for one seed.
 * @param {TerrainSpec} spec
 * @param {{ goalX: number, L: number, maxPoints?: number }} where  maxPoints: refuse (a SkeletonError
 *   at world.terrain) a terrain that would need more points than this
 * @param {number} [seed]  default: the spec's
 * @returns {Terrain | null}  null for flat ground
 */
export function buildTerrain(spec, { goalX, L, maxPoints = BUILD_POINTS }, seed = spec.seed) {
  if (isFlat(spec.kind)) return null;
  const gen = /** @type {Record<string, Generator>} */ (GENERATORS)[spec.kind]; // not flat: a generated kind
  /** @type {number[]} */
  let ground;
  /** @type {number[][]} */
  let obstacles = [];
  if (isUserGround(spec.kind)) {
    ground = /** @type {number[]} */ (gen.generate(spec.params).ground); // the user's ground is its points: its generator gives the ground itself
  } else {
    // every generated kind's spec has a start, and every one but the user's own ground a seed (resolveTerrainSpec)
    const start = /** @type {number} */ (spec.start);
    const frame = { start, end: Math.max(goalX, start) + END_MARGIN * L, goalX: Math.max(goalX, start + L), L };
    const tooMany = () => {
      const e = new SkeletonError(`the ${spec.kind} would need more than ${maxPoints} points of ground from x = ${+start.toFixed(3)} to ${+frame.end.toFixed(3)} m: `
        + 'begin it nearer the creature (start), bring the goal nearer, or make its features larger', { path: 'world.terrain' });
      throw Object.assign(e, { limit: 'terrainPoints' });
    };
    const path = createPath(start, 0, { maxPoints, tooMany });
    ({ obstacles } = gen.generate(spec.params, frame, createRandom(/** @type {number} */ (seed)), path));
    ground = path.points();
  }
  const far = [-FAR, ground[1], ...ground, FAR, ground[ground.length - 1]];
  // what the engine is handed must pass its own checks (adapters/shared/checks.js): an obstacle of the
  // smallest sizes (a stump 1 mm tall, or a course's at a small difficulty) had an edge no engine builds
  for (const [k, o] of obstacles.entries()) {
    for (let i = 2; i < o.length; i += 2) {
      const edge = Math.hypot(o[i] - o[i - 2], o[i + 1] - o[i - 1]);
      if (edge < MIN_SEGMENT) {
        throw new SkeletonError(`the ${spec.kind} terrain's obstacle ${k + 1} would have an edge of ${+(edge * 1000).toPrecision(6)} mm, shorter than the ${MIN_SEGMENT * 1000} mm a segment of ground needs: `
          + 'make its features larger', { path: 'world.terrain' });
      }
    }
  }
  return {
    kind: spec.kind,
    seed: isUserGround(spec.kind) ? null : /** @type {number} */ (seed),
    ground: Float64Array.from(far),
    obstacles: obstacles.map((o) => Float64Array.from(o)),
    surface: Float64Array.from(withObstacles(far, obstacles)),
  };
}

/**
 * The ground with each obstacle's outline in place of the ground under it.
 * Obstacles stand on level ground whose points include their feet, and do
 * not overlap (the generators make them so).
 * @param {number[]} ground
 * @param {number[][]} obstacles
 * @returns {number[]}
 */
function withObstacles(ground, obstacles) {
  if (!obstacles.length) return ground;
  const out = [];
  let i = 0;
  for (const o of obstacles) {
    const x0 = o[0];
    const x1 = o[o.length - 2];
    while (i < ground.length && ground[i] <= x0) { out.push(ground[i], ground[i + 1]); i += 2; }
    for (let k = 2; k < o.length - 2; k++) out.push(o[k]);
    while (i < ground.length && ground[i] < x1) i += 2;
  }
  for (; i < ground.length; i += 2) out.push(ground[i], ground[i + 1]);
  return out;
}

/**
 * The height of the ground (obstacles included) at x; 0 on flat ground.
 * @param {Terrain | null} terrain
 * @param {number} x
 */
export function surfaceHeight(terrain, x) {
  return terrain ? heightAt(terrain.surface, x) : 0;
}
