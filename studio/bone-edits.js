// @ts-check
// The editor's bone tools beyond the mouse's drawing: mirror a limb, rename
// a bone, and the keyboard's drawing (cycle the selection, add a child, move
// an end by a step). Pure functions on a skeleton document, like
// skeleton-doc.js: each returns a new document or says in one line why not,
// so that the editor only shows what they return.
import { STUDIO_LIMITS } from '../lib/core-internals.js';
import { moveEnd, isDrawable } from './skeleton-doc.js';

/** @typedef {import('./skeleton-doc.js').EditableDoc} EditableDoc */
/** @typedef {import('./skeleton-doc.js').Bone} Bone */
/** @typedef {import('./skeleton-doc.js').Point} Point */

const round = (/** @type {number} */ v) => Math.round(v * 1000) / 1000 + 0; // + 0: no "-0" in the JSON
/** @type {(p: number[]) => Point} */
const pt = ([x, y]) => [round(x), round(y)];

/**
 * Bone `id` and every bone below it, in document order.
 * @param {Bone[]} bones
 * @param {string} id
 */
function subtreeOf(bones, id) {
  const ids = new Set([id]);
  for (let grew = true; grew;) {
    grew = false;
    for (const b of bones) if (typeof b.parent === 'string' && ids.has(b.parent) && !ids.has(b.id)) { ids.add(b.id); grew = true; }
  }
  return bones.filter((b) => ids.has(b.id));
}

// Sides a name can carry, each with its mirror image.
/** @type {Record<string, string>} */
const SIDES = { left: 'right', right: 'left', front: 'back', back: 'front', fore: 'hind', hind: 'fore' };
/** words as a name is written: leg-left, leftLeg, LEFT_ARM (a word inside another, as back in backbone, is not one) */
const WORDS = /[A-Z]?[a-z]+|[A-Z]+(?![a-z])|\d+|[^A-Za-z\d]+/g;

/** @type {(word: string, model: string) => string} */
const likeCase = (word, model) => (model === model.toUpperCase() ? word.toUpperCase()
  : model[0] === model[0].toUpperCase() ? word[0].toUpperCase() + word.slice(1) : word);

/**
 * A name with each side word swapped (leg-left → leg-right, foreLeg → hindLeg); the name itself if it has none.
 * @param {string} id
 */
export function mirroredName(id) {
  return id.replace(WORDS, (w) => (Object.hasOwn(SIDES, w.toLowerCase()) ? likeCase(SIDES[w.toLowerCase()], w) : w));
}

/**
 * `base` if no bone has it, else base-2, base-3, …: the first free one.
 * @param {string} base
 * @param {Set<string>} taken
 */
function freeName(base, taken) {
  if (!taken.has(base)) return base;
  let n = 2;
  while (taken.has(`${base}-${n}`)) n += 1;
  return `${base}-${n}`;
}

/**
 * Copies bone `index` and every bone below it, reflected about the vertical
 * line through its joint (x ↦ 2·x_joint − x). The copy hangs from the same
 * parent at the same point, so it is as valid as the original: a leg drawn
 * forward from the hips gets a twin drawn backward, which is what a second
 * leg or arm looks like from the side. (The parent's own axis would be no
 * better: for a level torso it sends a leg over the back.)
 * @param {EditableDoc} doc
 * @param {number} index
 * @returns {{ doc: EditableDoc, ids: string[] } | { problem: string }}  ids: the copies', root first
 */
export function mirrorBone(doc, index) {
  const bone = doc.bones[index];
  if (!bone) return { problem: 'mirror: select a limb first ([ and ] or a click in the select tool)' };
  if (index === 0) return { problem: 'mirror: the torso has no joint to mirror about; select a limb' };
  if (!Array.isArray(bone.from) || !Number.isFinite(bone.from[0])) return { problem: `mirror: bone "${bone.id}" has no joint point ("from") to mirror about` };
  const axis = bone.from[0];
  const flip = (/** @type {Point} */ p) => (Array.isArray(p) && p.length === 2 ? pt([2 * axis - p[0], p[1]]) : p);
  const taken = new Set(doc.bones.map((b) => b.id));
  /** @type {Map<string, string>} */
  const renamed = new Map();
  for (const b of subtreeOf(doc.bones, bone.id)) {
    const id = freeName(mirroredName(String(b.id)), taken);
    taken.add(id);
    renamed.set(b.id, id);
  }
  const copies = subtreeOf(doc.bones, bone.id).map((b) => ({
    ...b, id: String(renamed.get(b.id)), parent: b === bone ? b.parent : renamed.get(String(b.parent)), from: flip(b.from), to: flip(b.to),
  }));
  return { doc: { ...doc, bones: [...doc.bones, ...copies] }, ids: copies.map((b) => b.id) };
}

/**
 * Why `name` cannot be bone `index`'s id, or null: the skeleton's rules (a
 * non-empty string, unique) and the studio's length limit.
 * @param {EditableDoc} doc
 * @param {number} index
 * @param {string} name
 */
export function nameProblem(doc, index, name) {
  if (name.trim() === '') return 'bone name: expected at least one character, found nothing';
  if (name !== name.trim()) return `bone name: expected no spaces at either end, found "${name}"`;
  if (name.length > STUDIO_LIMITS.nameLength) return `bone name: expected at most ${STUDIO_LIMITS.nameLength} characters, found ${name.length}`;
  const other = doc.bones.findIndex((b, i) => i !== index && b.id === name);
  if (other >= 0) return `bone name: expected a name no other bone has, found "${name}" (bones[${other}])`;
  return null;
}

/**
 * Bone `index` renamed, and its children's `parent` with it.
 * @param {EditableDoc} doc
 * @param {number} index
 * @param {string} name
 * @returns {{ doc: EditableDoc } | { problem: string }}
 */
export function renameBone(doc, index, name) {
  const problem = nameProblem(doc, index, name);
  if (problem) return { problem };
  const old = doc.bones[index].id;
  return { doc: { ...doc, bones: doc.bones.map((b, i) => (i === index ? { ...b, id: name } : b.parent === old ? { ...b, parent: name } : b)) } };
}

/**
 * The bone after (step 1) or before (step −1) `selected` among those drawn, round the end; -1 when none is drawn.
 * @param {EditableDoc} doc
 * @param {number} selected
 * @param {1 | -1} step
 */
export function cycleBone(doc, selected, step) {
  const drawn = doc.bones.map((b, i) => (isDrawable(b) ? i : -1)).filter((i) => i >= 0);
  if (drawn.length === 0) return -1;
  const at = drawn.indexOf(selected);
  if (at < 0) return step > 0 ? drawn[0] : drawn[drawn.length - 1];
  return drawn[(at + step + drawn.length) % drawn.length];
}

/** A new bone's length from the keyboard, m: the arrows then shape it. */
export const KEY_BONE = 0.3;
/** The torso the keyboard draws on an empty canvas: upright, its head on top, its hips 0.5 m up. */
export const KEY_TORSO = Object.freeze({ from: [0, 0.5], to: [0, 1] });

/**
 * A bone added from the keyboard: on an empty drawing the torso; else a
 * child of bone `index` at its free end (the torso's hips, the end away from
 * its head; a limb's far end), carrying the bone on in its direction, and
 * kept off the ground (shortened, or turned forward when there is no room).
 * @param {EditableDoc} doc
 * @param {number} index
 * @param {number} width  the new bone's, m
 * @returns {{ doc: EditableDoc, index: number } | { problem: string }}  index: the new bone's
 */
export function addChild(doc, index, width) {
  if (doc.bones.length === 0) {
    return { doc: { ...doc, bones: [{ id: 'torso', from: pt(KEY_TORSO.from), to: pt(KEY_TORSO.to), width }] }, index: 0 };
  }
  const parent = doc.bones[index];
  if (!isDrawable(parent)) return { problem: 'add: select the bone to add a child to first ([ and ] choose one)' };
  const [start, end] = index === 0 ? [parent.to, parent.from] : [parent.from, parent.to];
  const len = Math.hypot(end[0] - start[0], end[1] - start[1]);
  let dir = [(end[0] - start[0]) / len, (end[1] - start[1]) / len];
  let length = KEY_BONE;
  // a bone's lowest point is its far end less half its width across: keep it a width above the ground
  const floor = width;
  if (end[1] + dir[1] * length < floor) {
    if (dir[1] < 0 && end[1] - floor >= KEY_BONE / 3) length = (end[1] - floor) / -dir[1];
    else dir = [1, 0];
  }
  let n = doc.bones.length;
  while (doc.bones.some((b) => b.id === `bone${n}`)) n += 1;
  const bone = { id: `bone${n}`, parent: parent.id, from: pt(end), to: pt([end[0] + dir[0] * length, end[1] + dir[1] * length]), width };
  return { doc: { ...doc, bones: [...doc.bones, bone] }, index: doc.bones.length };
}

/**
 * Bone `index`'s far end ("to") moved by (dx, dy) m, carrying the bones jointed to it (moveEnd).
 * @param {EditableDoc} doc
 * @param {number} index
 * @param {number} dx
 * @param {number} dy
 */
export function nudgeEnd(doc, index, dx, dy) {
  const b = doc.bones[index];
  return moveEnd(doc, index, 'to', [b.to[0] + dx, b.to[1] + dy]);
}

/**
 * Every joint's pivot: [child index, parent index, point]; joints whose parent is not drawn are left out.
 * @param {EditableDoc} doc
 * @returns {[number, number, Point][]}
 */
export function jointsOf(doc) {
  const at = new Map(doc.bones.map((b, i) => [b.id, i]));
  return doc.bones.flatMap((b, i) => {
    const p = typeof b.parent === 'string' ? at.get(b.parent) : undefined;
    return i > 0 && p !== undefined && isDrawable(b) && isDrawable(doc.bones[p]) ? [/** @type {[number, number, Point]} */ ([i, p, b.from])] : [];
  });
}
