// The skeleton model: validates a skeleton document (structure by JSON
// Schema, then the physics-shaped rules a schema cannot say) and derives the
// engine-agnostic model the simulation builds from.
import { SkeletonError } from '../support/errors.js';
import { checkDocumentDeferring } from '../support/documents.js';
import { resolveTerrainSpec, buildTerrain, GENERATORS, RUNWAY as RUNWAY_SHARE, FLAT, isFlat, isUserGround } from '../terrain/index.js';
import { boxOverlap, circleOverlaps } from '../terrain/geometry.js';
import { LIBRARY_LIMITS, whose } from '../support/limits.js';
import { checkBoneCount, checkSkeletonLimits } from '../support/limit-checks.js';
import { worldCost, worldCostProblem } from './world-cost.js';
import { atan2, cos, sin } from '../math/index.js';

export const SKELETON_DEFAULTS = Object.freeze({
  density: 1,          // kg/m², for bones and head alike
  friction: 0.8,
  groundFriction: 0.8,
  gravity: Object.freeze([0, -10]),
});

// Tolerance for "the joint lies on the parent bone": hand-drawn and rounded
// coordinates put joints exactly on an edge or corner.
const ON_BONE_EPS = 1e-6;


/**
 * @typedef {object} BoneModel
 * @property {string} id
 * @property {number} parent  index of the parent bone, -1 for the torso
 * @property {[number, number]} from
 * @property {[number, number]} to
 * @property {number} width
 * @property {number} density
 * @property {number} friction
 * @property {number} x        centre
 * @property {number} y
 * @property {number} angle    of from→to
 * @property {number} halfLength
 * @property {number} halfWidth
 * @property {number} mass
 */

/**
 * @typedef {object} SkeletonModel
 * @property {string} name
 * @property {BoneModel[]} bones   torso first, then the document's order
 * @property {{ radius: number, density: number, friction: number, x: number, y: number, mass: number }} head
 * @property {{ child: number, parent: number, x: number, y: number, name: string }[]} joints
 *   one per non-torso bone, in bone order: joint j drives bone j + 1
 * @property {{ distance: number }} goal
 * @property {{ gravity: [number, number], groundFriction: number, terrain: import('../terrain/index.js').TerrainSpec }} world
 *   terrain: the ground (lib/terrain/), its sizes resolved for this creature; flat ground (FLAT) is the plane y = 0
 * @property {number} mass   total, kg
 * @property {object} document  the validated document, as given
 */

/**
 * A bone of a schema-valid skeleton document, as drawn.
 * @typedef {{ id: string, parent?: string, from: number[], to: number[], width: number, density?: number, friction?: number }} BoneDocument
 */



const fmt = /** @param {number} n */ (n) => String(Math.round(n * 1000) / 1000);

/**
 * Validates a skeleton document and returns its model.
 * @param {unknown} doc
 * @param {{ file?: string, path?: string, limits?: import('../support/limits.js').Limits }} [options]  file name to put
 *   in error messages, the skeleton's own path when it sits inside another document (e.g. "skeleton"), and
 *   the limits it must keep (lib/support/limits.js; default the library's)
 * @returns {SkeletonModel}
 */
export function validateSkeleton(doc, { file, path: prefix = '', limits = LIBRARY_LIMITS } = {}) {
  /** @param {string} message @param {string} [path] @returns {never} */
  const fail = (message, path) => {
    throw new SkeletonError(message, { path: prefix && path ? `${prefix}.${path}` : prefix || path, file });
  };
  return buildModel(doc, file, fail, limits);
}

// A skeleton of one bone is checked as fully as any other before it is
// refused for its count: the missing joint is rarely its only fault.
const oneBone = /** @param {import('../support/schema-errors.js').SchemaError} e */ (e) => e.keyword === 'minItems' && e.instancePath === '/bones' && e.params.limit === 2;

/**
 * @param {unknown} doc
 * @param {string | undefined} file
 * @param {(message: string, path?: string) => never} fail
 * @param {import('../support/limits.js').Limits} limits
 * @returns {SkeletonModel}
 */
function buildModel(doc, file, fail, limits) {
  checkBoneCount(doc, limits, fail);
  let deferred = null;
  try {
    const d = /** @type {any} */ (doc);
    deferred = checkDocumentDeferring('skeleton', doc, { file, ErrorClass: SkeletonError, defer: (e) => oneBone(e) && d.bones.length === 1 });
  } catch (e) {
    // checkDocumentDeferring throws SkeletonErrors only (its ErrorClass)
    const err = /** @type {SkeletonError} */ (e);
    fail(err.message, err.path);
  }
  const d = /** @type {any} */ (doc);
  checkSkeletonLimits(d, limits, fail);
  const index = new Map();
  d.bones.forEach(/** @param {BoneDocument} b @param {number} i */ (b, i) => {
    if (index.has(b.id)) fail(`duplicate bone id "${b.id}" (also bones[${index.get(b.id)}])`, `bones[${i}].id`);
    index.set(b.id, i);
  });
  if (d.bones[0].parent !== undefined) {
    fail('the first bone is the torso and has no parent', 'bones[0].parent');
  }

  /** @type {BoneModel[]} */
  const bones = d.bones.map(/** @param {BoneDocument} b @param {number} i @returns {BoneModel} */ (b, i) => {
    const [fx, fy] = b.from;
    const [tx, ty] = b.to;
    for (const [k, v] of /** @type {[string, number[]][]} */ ([['from', b.from], ['to', b.to]])) {
      if (!v.every(Number.isFinite)) fail('expected two finite numbers', `bones[${i}].${k}`);
    }
    const length = Math.hypot(tx - fx, ty - fy);
    if (!(length > 0)) fail('bone has zero length (from equals to)', `bones[${i}].to`);
    const density = b.density ?? SKELETON_DEFAULTS.density;
    let parent = -1;
    if (i > 0) {
      if (b.parent === undefined) fail('every bone but the first (the torso) needs a parent', `bones[${i}].parent`);
      if (!index.has(b.parent)) fail(`unknown bone "${b.parent}"`, `bones[${i}].parent`);
      parent = index.get(b.parent);
      if (parent === i) fail(`bone "${b.id}" cannot be its own parent`, `bones[${i}].parent`);
    }
    return {
      id: b.id, parent, from: [fx, fy], to: [tx, ty], width: b.width, density,
      friction: b.friction ?? SKELETON_DEFAULTS.friction,
      x: (fx + tx) / 2, y: (fy + ty) / 2, angle: atan2(ty - fy, tx - fx),
      halfLength: length / 2, halfWidth: b.width / 2, mass: density * length * b.width,
    };
  });

  // One tree rooted at the torso: following parents from any bone must reach
  // bone 0 without revisiting a bone. Each bone is walked once: a walk stops
  // at a bone already known to reach the torso, and marks its own path so.
  const ON_PATH = 1, REACHES = 2;
  const state = new Uint8Array(bones.length);
  bones.forEach((b, i) => {
    if (state[i]) return;
    const path = [i];
    state[i] = ON_PATH;
    for (let p = b.parent; p > 0 && state[p] !== REACHES; p = bones[p].parent) {
      if (state[p] === ON_PATH) {
        const loop = [...path, p].map((k) => bones[k].id).join(' → ');
        fail(`parents form a cycle (${loop}) instead of leading to the torso`, `bones[${i}].parent`);
      }
      state[p] = ON_PATH;
      path.push(p);
    }
    for (const k of path) state[k] = REACHES;
  });

  bones.forEach((b, i) => {
    if (i === 0) return;
    const p = bones[b.parent];
    const dx = b.from[0] - p.x;
    const dy = b.from[1] - p.y;
    const along = dx * cos(p.angle) + dy * sin(p.angle);
    const across = -dx * sin(p.angle) + dy * cos(p.angle);
    if (Math.abs(along) > p.halfLength + ON_BONE_EPS || Math.abs(across) > p.halfWidth + ON_BONE_EPS) {
      fail(`joint point [${b.from.map(fmt)}] is not on parent bone "${p.id}" (the joint is a child's "from" and must lie inside its parent's box)`,
        `bones[${i}].from`);
    }
  });

  const terrainDoc = d.world?.terrain;
  const flat = isFlat(terrainDoc?.kind);
  if (flat) {
    bones.forEach((b, i) => {
      const lowest = b.y - Math.abs(sin(b.angle)) * b.halfLength - Math.abs(cos(b.angle)) * b.halfWidth;
      if (lowest < -ON_BONE_EPS) {
        fail(`bone starts below the ground (its lowest corner is at y = ${fmt(lowest)}; the ground is y = 0)`, `bones[${i}]`);
      }
    });
  }

  const torso = bones[0];
  const headDensity = d.head.density ?? SKELETON_DEFAULTS.density;
  const head = {
    radius: d.head.radius, density: headDensity, friction: d.head.friction ?? SKELETON_DEFAULTS.friction,
    x: torso.to[0], y: torso.to[1], mass: headDensity * Math.PI * d.head.radius ** 2,
  };
  if (flat && head.y - head.radius <= 0) {
    fail(`head starts touching the ground (its bottom is at y = ${fmt(head.y - head.radius)}); move the torso's "to" end up`, 'head.radius');
  }

  const gravity = d.world?.gravity ?? SKELETON_DEFAULTS.gravity;
  if (!gravity.every(Number.isFinite)) fail('expected two finite numbers', 'world.gravity');

  const model = {
    name: d.name,
    bones,
    head,
    joints: bones.slice(1).map((b, k) => ({ child: k + 1, parent: b.parent, x: b.from[0], y: b.from[1], name: b.id })),
    goal: { distance: d.goal.distance },
    world: {
      gravity: /** @type {[number, number]} */ ([gravity[0], gravity[1]]),
      groundFriction: d.world?.groundFriction ?? SKELETON_DEFAULTS.groundFriction,
      terrain: /** @type {import('../terrain/index.js').TerrainSpec} */ ({ kind: FLAT, params: {} }),
    },
    mass: bones.reduce((m, b) => m + b.mass, 0) + head.mass,
    document: d,
  };
  if (deferred) {
    fail('expected at least 2 bones, found 1: a creature needs a torso and at least one bone jointed to it (its joints are what move)', deferred.path);
  }
  if (!flat) {
    const { L, front } = creatureFrame(model);
    // a kind with points of its own checks them (the schema said only their shape)
    const pointsProblem = /** @type {Record<string, { pointsProblem?: typeof GENERATORS.polyline.pointsProblem }>} */ (GENERATORS)[terrainDoc.kind]?.pointsProblem;
    if (pointsProblem) {
      const problem = pointsProblem(terrainDoc.points);
      if (problem) fail(problem.message, `world.terrain.points[${problem.index}]`);
    }
    model.world.terrain = resolveTerrainSpec(terrainDoc, { L, front });
    let overlap;
    try {
      overlap = startOverlap(model, undefined, { maxPoints: limits.terrainPoints, limits });
    } catch (e) {
      if (!(e instanceof SkeletonError) || e.file) throw e;
      fail(/** @type {any} */ (e).limit ? `${e.message} (${whose(limits)})` : e.message, e.path);
    }
    if (overlap) fail(overlap.message, overlap.path);
  }
  return model;
}

/**
 * The creature's size and its front (the largest x of its bones and head), m.
 * @param {SkeletonModel} model
 */
export function creatureFrame(model) {
  let front = model.head.x + model.head.radius;
  for (const b of model.bones) front = Math.max(front, b.from[0], b.to[0]);
  return { L: bodyLength(model), front };
}

/**
 * The four corners of a bone's box, in order around it.
 * @param {{ x: number, y: number, angle: number, halfLength: number, halfWidth: number }} b
 */
export function boneCorners(b) {
  const c = cos(b.angle), s = sin(b.angle);
  return [[1, 1], [-1, 1], [-1, -1], [1, -1]].map(([u, v]) => [
    b.x + u * b.halfLength * c - v * b.halfWidth * s,
    b.y + u * b.halfLength * s + v * b.halfWidth * c,
  ]);
}

/**
 * What a world may cost the physics when no profile's limits are given (a
 * terrain seed other than the document's, built for a run or a replay):
 * twice the library's, as for its points (lib/terrain/index.js), since
 * another seed's features differ in size by a quarter at most.
 */
const BUILD_COST = Object.freeze({ groundDensity: 2 * LIBRARY_LIMITS.groundDensity, worldPairs: 2 * LIBRARY_LIMITS.worldPairs });

/**
 * Why the creature cannot start on its terrain (with this seed), or null:
 * a world that would cost the physics more than the limits allow
 * (world-cost.js), a bone or the head inside the ground or an obstacle, or
 * the head touching it. The message names the bone, where, and what to change.
 * @param {SkeletonModel} model
 * @param {number} [seed]  default: the terrain's own
 * @param {{ maxPoints?: number, limits?: { groundDensity: number, worldPairs: number, profile?: string } | import('../support/limits.js').Limits }} [limit]
 *   refuse a terrain that needs more points than maxPoints, or costs more than the limits
 * @returns {{ message: string, path: string } | null}
 */
export function startOverlap(model, seed, { maxPoints, limits = BUILD_COST } = {}) {
  const spec = model.world.terrain;
  if (isFlat(spec.kind)) return null;
  const terrain = /** @type {import('../terrain/index.js').Terrain} */ (buildTerrain(spec, { goalX: model.head.x + model.goal.distance, L: bodyLength(model), maxPoints }, seed));
  const surface = terrain.surface;
  const user = isUserGround(spec.kind);
  const what = user ? 'the ground' : `the ${spec.kind} (seed ${terrain.seed})`;
  const costly = worldCostProblem(worldCost(model, terrain), limits, { what, path: user ? 'world.terrain.points' : 'world.terrain', user });
  if (costly) return costly;
  const fix = user ? 'lower the points under it' : `begin the terrain ahead of the creature's front (leave "start" out for ${fmt(RUNWAY_SHARE)} body lengths ahead)`;
  const path = user ? 'world.terrain.points' : 'world.terrain.start';
  for (const b of model.bones) {
    const o = boxOverlap(surface, boneCorners(b));
    if (o) {
      return { path, message: `the creature would start inside ${what}: bone "${b.id}" reaches y = ${fmt(o.y)} at x = ${fmt(o.x)}, where the ground is at y = ${fmt(o.ground)}; ${fix}` };
    }
  }
  const h = model.head;
  if (circleOverlaps(surface, h.x, h.y, h.radius)) {
    return { path, message: `the creature would start with its head touching ${what} (head at [${fmt(h.x)}, ${fmt(h.y)}], radius ${fmt(h.radius)}); ${fix}` };
  }
  return null;
}

/**
 * The creature's size: the larger side of the box around its bones and head,
 * in metres. Presets put their goal at least five of these ahead.
 * @param {SkeletonModel} model
 */
export function bodyLength(model) {
  let x0 = model.head.x - model.head.radius, x1 = model.head.x + model.head.radius;
  let y0 = model.head.y - model.head.radius, y1 = model.head.y + model.head.radius;
  for (const b of model.bones) {
    for (const [x, y] of [b.from, b.to]) {
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
  }
  return Math.max(x1 - x0, y1 - y0);
}
