// @ts-check
// Editing operations on a skeleton document (the JSON the CLI reads). Pure
// functions: each returns a new document, so undo/redo is a list of them.
// The editor also holds documents that are not skeletons yet (typed or
// opened JSON); the drawing helpers below draw what can be drawn of them and
// never throw, so that the library's message is what the user gets.
import { isUserGround } from '../lib/terrain/kinds.js';

/** @typedef {[number, number]} Point  world m */
/**
 * A bone as the editor edits it: the skeleton format's fields (schemas/skeleton.schema.json), any others kept as they are.
 * @typedef {{ id: string, parent?: string, from: Point, to: Point, width: number } & Record<string, unknown>} Bone
 */
/**
 * A document the mouse can edit: an object with a list of bone objects (the rest as typed or opened).
 * @typedef {{ bones: Bone[], goal?: unknown, head?: unknown, world?: unknown } & Record<string, unknown>} EditableDoc
 */

/** @param {number} [goal]  the goal distance, m */
export const emptyDoc = (goal = 8) => ({ version: 1, name: 'my-creature', head: { radius: 0.15 }, bones: [], goal: { distance: goal } });

const round = (/** @type {number} */ v) => Math.round(v * 1000) / 1000;
/** @type {(p: number[]) => Point} */
const pt = ([x, y]) => [round(x), round(y)];
/** @type {(p: unknown) => p is Point} */
const isPoint = (p) => Array.isArray(p) && p.length === 2 && p.every(Number.isFinite);
/** @type {(v: unknown) => v is Record<string, unknown>} */
const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/**
 * Whether the mouse can edit this document: an object with a list of bone objects.
 * @type {(doc: unknown) => doc is EditableDoc}
 */
export const isEditable = (doc) => isObject(doc) && Array.isArray(doc.bones) && doc.bones.every(isObject);

/**
 * Whether a bone can be drawn as a box: finite ends apart, and a width above 0.
 * @type {(b: unknown) => b is Bone}
 */
export const isDrawable = (b) => isObject(b) && isPoint(b.from) && isPoint(b.to) && typeof b.width === 'number' && Number.isFinite(b.width) && b.width > 0
  && Math.hypot(b.to[0] - b.from[0], b.to[1] - b.from[1]) > 0;

/**
 * Whether a bone has two finite ends, so that where it is can be shown even if it cannot be drawn.
 * @type {(b: unknown) => b is { from: Point, to: Point } & Record<string, unknown>}
 */
export const hasEnds = (b) => isObject(b) && isPoint(b.from) && isPoint(b.to);

/**
 * The bone list of any value, as far as it is one.
 * @type {(doc: unknown) => unknown[]}
 */
const bonesOf = (doc) => (isObject(doc) && Array.isArray(doc.bones) ? doc.bones : []);

/**
 * The goal distance of any value, or NaN.
 * @param {unknown} doc
 * @returns {number}
 */
export const goalOf = (doc) => {
  const d = isObject(doc) && isObject(doc.goal) ? doc.goal.distance : NaN;
  return typeof d === 'number' && Number.isFinite(d) && d > 0 ? d : NaN;
};

/**
 * Length of a bone, m.
 * @param {{ from: Point, to: Point }} b
 */
export const boneLength = (b) => Math.hypot(b.to[0] - b.from[0], b.to[1] - b.from[1]);

/**
 * The drawable bone whose box contains the world point p, topmost (last drawn) first; its index in doc.bones.
 * @param {unknown} doc
 * @param {Point | number[]} p
 */
export function boneAt(doc, p) {
  const bones = bonesOf(doc);
  for (let i = bones.length - 1; i >= 0; i--) {
    const b = bones[i];
    if (!isDrawable(b)) continue;
    const len = boneLength(b);
    const ux = (b.to[0] - b.from[0]) / len, uy = (b.to[1] - b.from[1]) / len;
    const rx = p[0] - (b.from[0] + b.to[0]) / 2, ry = p[1] - (b.from[1] + b.to[1]) / 2;
    if (Math.abs(rx * ux + ry * uy) <= len / 2 && Math.abs(-rx * uy + ry * ux) <= b.width / 2) return i;
  }
  return -1;
}

/**
 * Adds a bone from→to: the first is the torso; a later one is a child of `parent` (an index).
 * @param {EditableDoc} doc
 * @param {number[]} from
 * @param {number[]} to
 * @param {number} parent
 * @param {number} width
 * @returns {EditableDoc}
 */
export function addBone(doc, from, to, parent, width) {
  const bones = doc.bones.map((b) => ({ ...b }));
  if (bones.length === 0) {
    bones.push({ id: 'torso', from: pt(from), to: pt(to), width });
  } else {
    let n = bones.length;
    while (bones.some((b) => b.id === `bone${n}`)) n += 1;
    bones.push({ id: `bone${n}`, parent: bones[parent].id, from: pt(from), to: pt(to), width });
  }
  return { ...doc, bones };
}

/**
 * The ids of bone `id` and of every bone below it.
 * @param {Bone[]} bones
 * @param {string} id
 */
function subtree(bones, id) {
  const ids = new Set([id]);
  let grew = true;
  while (grew) {
    grew = false;
    for (const b of bones) if (b.parent && ids.has(b.parent) && !ids.has(b.id)) { ids.add(b.id); grew = true; }
  }
  return ids;
}

/**
 * Removes a bone and every bone below it.
 * @param {EditableDoc} doc
 * @param {number} index
 * @returns {EditableDoc}
 */
export function deleteBone(doc, index) {
  const gone = subtree(doc.bones, doc.bones[index].id);
  return { ...doc, bones: doc.bones.filter((b) => !gone.has(b.id)) };
}

/**
 * Moves one end ('from' or 'to') of a bone, and carries the bones jointed
 * to it: a joint must stay inside its parent, so each child's joint keeps
 * its place along the bone (and across it, in proportion) and the child,
 * with every bone below it, moves with that point, keeping its shape.
 * @param {EditableDoc} doc
 * @param {number} index
 * @param {'from' | 'to'} end
 * @param {number[]} p
 * @returns {EditableDoc}
 */
export function moveEnd(doc, index, end, p) {
  const old = doc.bones[index];
  const moved = { ...old, [end]: pt(p) };
  const bones = doc.bones.map((b, i) => (i === index ? moved : b));
  if (!hasEnds(old) || typeof old.id !== 'string') return { ...doc, bones };
  // the similarity that takes the old bone onto the new one, as complex numbers: z' = A' + (z − A)(B' − A')/(B − A)
  const [ax, ay] = old.from;
  const ux = old.to[0] - ax, uy = old.to[1] - ay;
  const vx = moved.to[0] - moved.from[0], vy = moved.to[1] - moved.from[1];
  const n = ux * ux + uy * uy;
  if (n === 0) return { ...doc, bones };
  const rx = (vx * ux + vy * uy) / n, ry = (vy * ux - vx * uy) / n;
  const map = (/** @type {Point} */ [x, y]) => [moved.from[0] + (x - ax) * rx - (y - ay) * ry, moved.from[1] + (x - ax) * ry + (y - ay) * rx];
  for (const child of doc.bones) {
    if (child === old || child.parent !== old.id || !hasEnds(child)) continue;
    const [jx, jy] = map(child.from);
    const dx = jx - child.from[0], dy = jy - child.from[1];
    const carried = subtree(doc.bones, child.id);
    bones.forEach((b, i) => {
      if (carried.has(b.id) && hasEnds(b)) bones[i] = { ...b, from: pt([b.from[0] + dx, b.from[1] + dy]), to: pt([b.to[0] + dx, b.to[1] + dy]) };
    });
  }
  return { ...doc, bones };
}

/**
 * The points of the document's own ground, when it is the user's own (a polyline)
 * (world.terrain.points), that the editor can drag; [] otherwise.
 * @param {unknown} doc
 * @returns {Point[]}
 */
export function groundPoints(doc) {
  const t = isObject(doc) && isObject(doc.world) && isObject(doc.world.terrain) ? doc.world.terrain : null;
  return isUserGround(typeof t?.kind === 'string' ? t.kind : undefined) && Array.isArray(t?.points) ? t.points.filter(isPoint) : [];
}

/**
 * Moves ground point i to p, its x kept between its neighbours' (the ground
 * is a height over x: x never decreases along it).
 * @template {Record<string, unknown>} D
 * @param {D} doc
 * @param {number} i
 * @param {number[]} p
 * @returns {D}
 */
export function moveGroundPoint(doc, i, p) {
  const pts = groundPoints(doc);
  const lo = i > 0 ? pts[i - 1][0] : -Infinity;
  const hi = i < pts.length - 1 ? pts[i + 1][0] : Infinity;
  const points = pts.map((q, k) => (k === i ? pt([Math.min(hi, Math.max(lo, p[0])), p[1]]) : q));
  const world = isObject(doc.world) ? doc.world : {};
  return { ...doc, world: { ...world, terrain: { ...(isObject(world.terrain) ? world.terrain : {}), points } } };
}

/**
 * @param {EditableDoc} doc
 * @param {number} index
 * @param {number} width
 * @returns {EditableDoc}
 */
export function setWidth(doc, index, width) {
  return { ...doc, bones: doc.bones.map((b, i) => (i === index ? { ...b, width } : b)) };
}

/**
 * @template {Record<string, unknown>} D
 * @param {D} doc
 * @param {number} distance
 * @returns {D}
 */
export function setGoal(doc, distance) {
  return { ...doc, goal: { ...(isObject(doc.goal) ? doc.goal : {}), distance: round(distance) } };
}

/**
 * Every draggable end: [bone index, 'from' | 'to', point].
 * @param {unknown} doc
 * @returns {[number, 'from' | 'to', Point][]}
 */
export function ends(doc) {
  /** @type {[number, 'from' | 'to', Point][]} */
  const found = [];
  bonesOf(doc).forEach((b, i) => {
    if (!isObject(b)) return;
    if (isPoint(b.from)) found.push([i, 'from', b.from]);
    if (isPoint(b.to)) found.push([i, 'to', b.to]);
  });
  return found;
}

/**
 * A one-frame trajectory of the drawn pose, for the shared drawing code.
 * Bones that cannot be drawn (a bad width, a missing end) are left out; the
 * validation message says what is wrong with them.
 * @param {unknown} doc
 * @returns {Omit<import('../lib/simulation/trajectory.js').Trajectory, 'terrain'>}
 */
export function poseOf(doc) {
  const all = bonesOf(doc);
  const bones = all.filter(isDrawable);
  const index = new Map(bones.map((b, i) => [b.id, i]));
  /** @type {import('../lib/simulation/trajectory.js').Trajectory['bodies']} */
  const bodies = bones.map((b) => ({ kind: 'box', id: String(b.id), parent: b === all[0] ? -1 : (typeof b.parent === 'string' ? index.get(b.parent) : undefined) ?? 0,
    halfLength: boneLength(b) / 2, halfWidth: b.width / 2 }));
  const poses = bones.flatMap((b) => [(b.from[0] + b.to[0]) / 2, (b.from[1] + b.to[1]) / 2, Math.atan2(b.to[1] - b.from[1], b.to[0] - b.from[0])]);
  const torso = isDrawable(all[0]) ? all[0] : null;
  const r = isObject(doc) && isObject(doc.head) ? doc.head.radius : 0;
  const radius = typeof r === 'number' && Number.isFinite(r) && r > 0 ? r : 0;
  if (torso && radius) {
    bodies.push({ kind: 'circle', id: 'head', parent: 0, radius });
    poses.push(torso.to[0], torso.to[1], 0);
  }
  const startX = torso ? torso.to[0] : 0;
  return { timeStep: 1 / 60, every: 1, frameCount: 1, steps: Int32Array.of(0), bodies, poses: Float64Array.from(poses), headContact: Uint8Array.of(0), startX, goalX: startX + goalOf(doc) };
}

/**
 * What a parsed JSON value gives the editor: a skeleton document as it is,
 * or the skeleton inside an elite document (opened by mistake, or on purpose
 * to edit the creature of a run).
 * @param {unknown} value
 * @returns {{ doc: unknown, elite?: { generation: unknown } }}
 */
export function documentOf(value) {
  if (isObject(value) && value.skeleton !== undefined && (value.chromosome !== undefined || value.fitness !== undefined)) {
    return { doc: value.skeleton, elite: { generation: value.generation } };
  }
  return { doc: value };
}

/**
 * The index of the bone a library message names (its path starts `bones[i]`), or -1.
 * @param {string | null | undefined} path
 */
export function boneOfPath(path) {
  const m = /^(?:skeleton\.)?bones\[(\d+)\]/.exec(path ?? '');
  return m ? Number(m[1]) : -1;
}
