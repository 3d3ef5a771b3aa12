// A creature's legs, found by shape in its drawn pose, never by name: a leg
// is a chain of bones (each with one child, the last with none) that hangs
// from a branching bone and reaches the ground. Legs that hang from the same
// point of the same bone form a girdle (a hip, or a shoulder girdle): the
// human's two legs are one girdle, the strider's four legs two. The gait
// measures (lib/gait/feet.js) read each leg's foot, and the simbicon
// controller (lib/controllers/simbicon.js) drives each girdle's legs half a
// stride apart.
import { boneCorners } from './skeleton.js';
import { cos, sin } from '../math/index.js';

/** A chain reaches the ground when its lowest point is within this share of its own length of the creature's lowest point. */
export const REACH_SHARE = 0.25;
/** Hips closer than this share of the mean leg length are one girdle. */
export const GIRDLE_SHARE = 0.05;
/** The parts of a leg that count as its foot: within this share of the leg's length of its lowest point in the drawn pose. */
export const SOLE_SHARE = 0.05;
/** A contact counts as the foot's within this share of a bone's length beyond its sole. */
export const SOLE_MARGIN = 0.25;

/**
 * @typedef {object} Leg
 * @property {number} index       0, 1, …: legs in girdle order, then in bone order within a girdle
 * @property {string} id          the id of the leg's first bone (its thigh)
 * @property {number[]} bones     bone indices from the hip down; the last is the foot bone
 * @property {number[]} joints    the joint driving each of those bones (joint j drives bone j + 1)
 * @property {number} foot        the foot bone's index
 * @property {number} girdle      index into Legs.girdles
 * @property {number} parent      the bone the leg hangs from
 * @property {[number, number]} hip  the hip joint's drawn position, m
 * @property {number} hipHeight   m: the hip's drawn height above the leg's lowest point
 * @property {number} length      m: the sum of the leg's bone lengths
 * @property {Sole[]} soles     the parts of the leg's bones that touch the ground standing as drawn: its foot
 *   (a human's heel, the shin's lower end, and its foot bone; a strider's shin tip)
 * @property {number} footPoint   the middle of the foot bone's sole, along its axis in units of its half length
 *   (−1 its `from` end, +1 its `to` end); 1 for a foot bone with no sole of its own
 */

/**
 * @typedef {object} Sole  a part of a bone that is a foot
 * @property {number} bone
 * @property {number} from  along the bone's axis, in units of its half length (−1 its `from` end, +1 its `to` end)
 * @property {number} to
 */

/**
 * @typedef {object} Legs
 * @property {Leg[]} legs
 * @property {{ legs: number[], hip: [number, number], parent: number }[]} girdles  rear to front (by hip x)
 * @property {number} hipHeight  m: the mean hip height over the legs (0 without legs)
 * @property {Int8Array} boneLeg  for each bone, the leg it belongs to, or −1
 */

const cache = new WeakMap();

/**
 * The legs of a creature, from its drawn pose.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @returns {Legs}
 */
export function findLegs(model) {
  let legs = cache.get(model);
  if (!legs) cache.set(model, (legs = find(model)));
  return legs;
}

/** The lowest y of a bone's box. @param {import('./skeleton.js').BoneModel} b */
const lowestOf = (b) => Math.min(...boneCorners(b).map((c) => c[1]));

/**
 * A chain of bones that hangs from a branching bone and reaches the ground: a leg.
 * @typedef {{ parent: number, chain: number[], length: number, low: number }} Chain
 */

/**
 * @param {import('./skeleton.js').SkeletonModel} model
 * @returns {Legs}
 */
function find(model) {
  const bones = model.bones;
  const children = bones.map(() => /** @type {number[]} */ ([]));
  bones.forEach((b, i) => { if (i > 0) children[b.parent].push(i); });
  const floor = Math.min(model.head.y - model.head.radius, ...bones.map(lowestOf));
  /** @type {Chain[]} */
  const chains = [];
  for (let p = 0; p < bones.length; p++) {
    if (children[p].length < 2) continue;
    for (const c of children[p]) {
      const chain = [c];
      let at = c;
      while (children[at].length === 1) chain.push((at = children[at][0]));
      if (children[at].length > 1) continue; // it branches again: the legs, if any, hang from that bone
      const length = chain.reduce((s, i) => s + 2 * bones[i].halfLength, 0);
      const low = Math.min(...chain.map((i) => lowestOf(bones[i])));
      if (low - floor <= REACH_SHARE * length) chains.push({ parent: p, chain, length, low });
    }
  }
  const meanLength = chains.length ? chains.reduce((s, c) => s + c.length, 0) / chains.length : 0;
  // girdles: legs hanging from one point of one bone
  /** @type {{ legs: Chain[], hip: [number, number], parent: number }[]} */
  const girdles = [];
  for (const c of chains) {
    const hip = bones[c.chain[0]].from;
    const g = girdles.find((x) => x.parent === c.parent && Math.hypot(x.hip[0] - hip[0], x.hip[1] - hip[1]) <= GIRDLE_SHARE * meanLength);
    if (g) g.legs.push(c); else girdles.push({ legs: [c], hip: [hip[0], hip[1]], parent: c.parent });
  }
  girdles.sort((a, b) => a.hip[0] - b.hip[0]);
  /** @type {Leg[]} */
  const legs = [];
  const boneLeg = new Int8Array(bones.length).fill(-1);
  girdles.forEach((g, gi) => {
    for (const c of g.legs) {
      const footIndex = c.chain[c.chain.length - 1];
      const soles = c.chain.map((b) => soleOf(bones[b], c.low + SOLE_SHARE * c.length)).map((r, k) => (r ? { bone: c.chain[k], from: r[0], to: r[1] } : null)).filter((x) => x !== null);
      const own = soles.find((x) => x.bone === footIndex);
      const hip = bones[c.chain[0]].from;
      const leg = {
        index: legs.length, id: bones[c.chain[0]].id, bones: c.chain, joints: c.chain.map((i) => i - 1), foot: footIndex, girdle: gi,
        parent: c.parent, hip: /** @type {[number, number]} */ ([hip[0], hip[1]]), hipHeight: hip[1] - c.low, length: c.length,
        soles, footPoint: own ? (own.from + own.to) / 2 : 1,
      };
      for (const i of c.chain) boneLeg[i] = leg.index;
      legs.push(leg);
    }
  });
  return {
    legs,
    girdles: girdles.map((g, gi) => ({ legs: legs.filter((l) => l.girdle === gi).map((l) => l.index), hip: g.hip, parent: g.parent })),
    hipHeight: legs.length ? legs.reduce((s, l) => s + l.hipHeight, 0) / legs.length : 0,
    boneLeg,
  };
}

/**
 * The part of a bone whose underside lies at or below `level`, as [from, to]
 * along its axis in units of its half length, or null.
 * @param {import('./skeleton.js').BoneModel} b
 * @param {number} level  m
 * @returns {[number, number] | null}
 */
function soleOf(b, level) {
  const c = cos(b.angle), s = sin(b.angle);
  // the lower edge's height along the axis: the axis point less half the width across
  const low = /** @param {number} u */ (u) => b.y + u * b.halfLength * s - b.halfWidth * Math.abs(c);
  const h0 = low(-1), h1 = low(1);
  if (Math.min(h0, h1) > level) return null;
  if (Math.max(h0, h1) <= level) return [-1, 1];
  // linear along the axis: where it crosses the level
  const u = -1 + (2 * (level - h0)) / (h1 - h0);
  return h0 < h1 ? [-1, u] : [u, 1];
}

/**
 * Where a contact point lies along a bone, in units of its half length
 * (−1 its `from` end, +1 its `to` end), from the bone's pose.
 * @param {number} px  m, the contact point
 * @param {number} py
 * @param {number} x   the bone's centre, m
 * @param {number} y
 * @param {number} angle  rad
 * @param {number} halfLength  m
 */
export function alongBone(px, py, x, y, angle, halfLength) {
  return ((px - x) * cos(angle) + (py - y) * sin(angle)) / halfLength;
}

/**
 * Whether a contact at `along` (alongBone's units) on a bone is a foot's: on
 * one of the leg's soles on that bone, or within SOLE_MARGIN of the bone's
 * length of it.
 * @param {readonly { bone: number, from: number, to: number }[]} soles
 * @param {number} bone
 * @param {number} along
 */
export function onSole(soles, bone, along) {
  const m = 2 * SOLE_MARGIN;
  for (const s of soles) if (s.bone === bone && along >= s.from - m && along <= s.to + m) return true;
  return false;
}

/**
 * The leg length the Froude number takes as h: the mean hip height in the
 * drawn pose, or for a creature without legs the torso's height above its
 * lowest point, m.
 * @param {import('./skeleton.js').SkeletonModel} model
 */
export function legLength(model) {
  const { hipHeight, legs } = findLegs(model);
  if (legs.length > 0) return hipHeight;
  const floor = Math.min(model.head.y - model.head.radius, ...model.bones.map(lowestOf));
  return model.bones[0].y - floor;
}

/**
 * The mirrored limbs outside the legs: pairs of bones that hang from the
 * same point of the same parent with the same length and width (a pair of
 * arms), each with the chain of single children below it, the one listed
 * first first. Found by shape, as the legs are.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @returns {[number[], number[]][]}  per pair, the two chains of bone indices, root first
 */
export function mirroredLimbs(model) {
  let pairs = pairCache.get(model);
  if (pairs) return pairs;
  const bones = model.bones;
  const inLegs = new Set(findLegs(model).legs.flatMap((l) => l.bones));
  const key = /** @param {number} i */ (i) => `${bones[i].parent}:${bones[i].from.map((v) => v.toPrecision(6))}:${(2 * bones[i].halfLength).toPrecision(6)}:${bones[i].width.toPrecision(6)}`;
  /** @type {Map<string, number[]>} */
  const byKey = new Map();
  for (let i = 1; i < bones.length; i++) if (!inLegs.has(i)) byKey.set(key(i), [...(byKey.get(key(i)) ?? []), i]);
  const chainOf = /** @param {number} i */ (i) => {
    const chain = [i];
    for (;;) {
      const kids = bones.flatMap((b, k) => (k > 0 && b.parent === chain[chain.length - 1] ? [k] : []));
      if (kids.length !== 1) return chain;
      chain.push(kids[0]);
    }
  };
  pairs = [...byKey.values()].filter((g) => g.length === 2).map(([a, b]) => /** @type {[number[], number[]]} */ ([chainOf(a), chainOf(b)]));
  pairCache.set(model, pairs);
  return pairs;
}
const pairCache = new WeakMap();

/**
 * Which side of the body each bone is on, as an animator draws a body seen
 * from the side: of the two legs of a girdle, and of each pair of mirrored
 * limbs (mirroredLimbs), the one listed first is near (1) and the other far
 * (2), with the bones below them; 0 for a bone in no pair.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @returns {Int8Array}  per bone
 */
export function limbSides(model) {
  let sides = sideCache.get(model);
  if (sides) return sides;
  const bones = model.bones;
  sides = new Int8Array(bones.length);
  const below = /** @param {number} i */ (i) => { const out = [i]; for (let k = 0; k < out.length; k++) bones.forEach((b, j) => { if (j > 0 && b.parent === out[k]) out.push(j); }); return out; };
  const mark = /** @param {number} near @param {number} far */ (near, far) => { for (const i of below(near)) sides[i] = 1; for (const i of below(far)) sides[i] = 2; };
  const { legs, girdles } = findLegs(model);
  for (const g of girdles) if (g.legs.length === 2) mark(legs[g.legs[0]].bones[0], legs[g.legs[1]].bones[0]);
  for (const [a, b] of mirroredLimbs(model)) if (sides[a[0]] === 0) mark(a[0], b[0]);
  sideCache.set(model, sides);
  return sides;
}
const sideCache = new WeakMap();
