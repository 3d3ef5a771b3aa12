// Bodies that evolve: a drawn skeleton's proportions as genes. Each bone's
// length and width, and where its joint sits along its parent, range over a
// share of the drawn values; the topology, every bone's drawn direction, its
// density (so its mass follows its size) and the head stay as drawn. The
// evolved body is a skeleton document like any drawn one, built and checked
// by the same code (skeleton.js), so that everything downstream (motor
// torques, servo speeds, the natural time scale, replay, render) reads it as
// if it had been drawn that way.
import { validateSkeleton, boneCorners } from './skeleton.js';
import { creatureSize } from './scale.js';
import { ConfigError } from '../support/errors.js';
import { isFlat } from '../terrain/index.js';
import { cos, sin } from '../math/index.js';

export const BODY_MODES = Object.freeze(['fixed', 'proportions', 'symmetric-proportions']);
export const DEFAULT_BODY_RANGE = 0.5;
/** The widest range a user may ask: at 1 a bone could shrink to nothing. */
export const MAX_BODY_RANGE = 0.9;
/** No bone grows shorter than this share of the creature's own size (unless it was drawn shorter). */
export const MIN_BONE_SHARE = 0.05;
/** Nor thinner than this share of it. */
export const MIN_WIDTH_SHARE = 0.01;

/** @typedef {{ mode: 'proportions' | 'symmetric-proportions', range: number }} BodySpec */
/** @typedef {import('./skeleton.js').SkeletonModel} SkeletonModel */
/** @typedef {import('./skeleton.js').BoneModel} BoneModel */
/** @typedef {{ fromEnd: number, end: number, across: number }} JointPlace  where a joint sits on its parent (jointPlace) */
/**
 * A bone of an evolved body as it is built, parents first.
 * @typedef {{ from: number[], to: number[], width: number, angle: number, halfLength: number, halfWidth: number, x: number, y: number }} BuiltBone
 */

/**
 * The body spec a resolved run config implies, or null for the drawn body.
 * @param {{ body?: string, bodyRange?: number }} config
 * @returns {BodySpec | null}
 */
export function bodySpec(config) {
  const mode = config.body ?? 'fixed';
  if (mode === 'fixed') return null;
  return { mode: /** @type {BodySpec['mode']} */ (mode), range: config.bodyRange ?? DEFAULT_BODY_RANGE };
}

const AT_END = 1e-9;

// Drawn values are compared after rounding, so that a limb drawn by hand
// with coordinates mirrored to the last digit still counts as the same shape.
const key = /** @param {number} x */ (x) => Number(x).toPrecision(6);
const shown = /** @param {number} x */ (x) => String(Number(x.toPrecision(4)));
const shareKey = /** @param {number} x */ (x) => (Math.round(x * 1e6) / 1e6).toFixed(6);

/**
 * A joint's place on its parent: its distance from the parent's nearer end as
 * a share of the parent's half length (0 at an end, 1 at the middle), the
 * end it is measured from, and its offset across the parent as a share of the
 * parent's half width.
 * @param {BoneModel} b
 * @param {BoneModel} p  its parent
 * @returns {JointPlace}
 */
function jointPlace(b, p) {
  const dx = b.from[0] - p.x, dy = b.from[1] - p.y;
  const c = cos(p.angle), s = sin(p.angle);
  const along = Math.max(-1, Math.min(1, (dx * c + dy * s) / p.halfLength));
  const across = Math.max(-1, Math.min(1, (-dx * s + dy * c) / p.halfWidth));
  // a joint drawn at the end, give or take rounding, is at the end
  const fromEnd = 1 - Math.abs(along) < AT_END ? 0 : 1 - Math.abs(along);
  return { fromEnd, end: along < 0 ? -1 : 1, across };
}

/** Bone indices parents first (the document may list a child before its parent). @param {SkeletonModel} model */
function treeOrder(model) {
  const children = model.bones.map(() => /** @type {number[]} */ ([]));
  model.bones.forEach((b, i) => { if (i > 0) children[b.parent].push(i); });
  const order = [0];
  for (let k = 0; k < order.length; k++) order.push(...children[order[k]]);
  return { order, children };
}

/**
 * For each bone, the bone whose genes it uses: itself, or under
 * symmetric-proportions the matching bone of the first of its equally
 * shaped siblings' subtrees (mirrored limbs found by shape, not by name).
 * @param {SkeletonModel} model
 * @param {readonly (JointPlace | null)[]} places  null for the torso
 * @param {boolean} symmetric
 * @returns {number[]}
 */
function representatives(model, places, symmetric) {
  const { order, children } = treeOrder(model);
  const rep = model.bones.map((_, i) => i);
  if (!symmetric) return rep;
  /** @type {string[]} */
  const sig = new Array(model.bones.length);
  for (const i of [...order].reverse()) {
    const b = model.bones[i];
    // the offset across the parent by size only: a mirrored limb has it on the other side
    const own = [key(2 * b.halfLength), key(b.width), i > 0 ? shareKey(/** @type {JointPlace} */ (places[i]).fromEnd) : '', i > 0 ? shareKey(Math.abs(/** @type {JointPlace} */ (places[i]).across)) : ''];
    sig[i] = `${own.join(',')}[${children[i].map((c) => sig[c]).sort().join(';')}]`;
  }
  const byShape = /** @param {number[]} list */ (list) => [...list].sort((a, b) => (sig[a] < sig[b] ? -1 : sig[a] > sig[b] ? 1 : a - b));
  /** @param {number} a @param {number} b */
  const match = (a, b) => {
    rep[b] = a;
    const ca = byShape(children[a]), cb = byShape(children[b]);
    ca.forEach((c, k) => match(c, cb[k]));
  };
  for (const p of order) {
    const groups = new Map();
    for (const c of children[p]) groups.set(sig[c], [...(groups.get(sig[c]) ?? []), c]);
    for (const [, [first, ...rest]] of groups) for (const other of rest) match(first, other);
  }
  // a bone mapped to one that was itself mapped later on follows the chain
  return rep.map((r) => { let x = r; while (rep[x] !== x) x = rep[x]; return x; });
}

/**
 * @typedef {object} BodyPlan
 * @property {readonly import('../genome/gene.js').Gene[]} genes  the body's genes, in chromosome order
 * @property {(values: ArrayLike<number>) => object} document  the evolved skeleton document for these gene values
 * @property {(values: ArrayLike<number>) => import('./skeleton.js').SkeletonModel} model  and its model
 */

const plans = new WeakMap();

/**
 * The genes of a drawn body under a body spec, and the builder of the body
 * they describe. Cached per model and spec: every evaluation asks for it.
 * @param {import('./skeleton.js').SkeletonModel} drawn
 * @param {BodySpec} spec
 * @returns {BodyPlan}
 */
export function bodyPlan(drawn, spec) {
  const id = `${spec.mode}:${spec.range}`;
  let byModel = plans.get(drawn);
  if (!byModel) plans.set(drawn, (byModel = new Map()));
  let plan = byModel.get(id);
  if (!plan) byModel.set(id, (plan = makePlan(drawn, spec)));
  return plan;
}

/**
 * @param {SkeletonModel} drawn
 * @param {BodySpec} spec
 * @returns {BodyPlan}
 */
function makePlan(drawn, { mode, range }) {
  if (!(range > 0 && range <= MAX_BODY_RANGE)) throw new ConfigError(`expected a number in (0, ${MAX_BODY_RANGE}], found ${range}`, { path: 'bodyRange' });
  if (!isFlat(/** @type {{ world?: { terrain?: { kind?: string } } }} */ (drawn.document).world?.terrain?.kind)) {
    // A body placed anew on uneven ground could start inside it, and the
    // terrain's own sizes follow the creature's: both need more than this.
    throw new ConfigError(`an evolving body needs flat ground for now; this skeleton's terrain is "${/** @type {{ world: { terrain: { kind: string } } }} */ (drawn.document).world.terrain.kind}"`, { path: 'body' });
  }
  const bones = drawn.bones;
  const size = creatureSize(drawn);
  const places = bones.map((b, i) => (i > 0 ? jointPlace(b, bones[b.parent]) : null));
  const rep = representatives(drawn, places, mode === 'symmetric-proportions');
  /** @type {import('../genome/gene.js').Gene[]} */
  const genes = [];
  // where each bone's length, width and joint genes sit (-1: its joint stays at its parent's end)
  const at = bones.map(() => ({ length: -1, width: -1, joint: -1 }));
  /** @param {number} i */
  const sharing = (i) => {
    const others = bones.filter((_, k) => k !== i && rep[k] === i).map((b) => `"${b.id}"`);
    return others.length ? ` (shared with ${others.join(', ')}, of the same drawn shape)` : '';
  };
  bones.forEach((b, i) => {
    if (rep[i] !== i) return;
    const length = 2 * b.halfLength;
    const shortest = Math.min(length, MIN_BONE_SHARE * size);
    const thinnest = Math.min(b.width, MIN_WIDTH_SHARE * size);
    at[i].length = genes.push(Object.freeze({
      name: `body.${b.id}.length`, min: Math.max(length * (1 - range), shortest), max: length * (1 + range), initial: length, kind: 'real', unit: 'm',
      description: `length of bone "${b.id}", drawn ${shown(length)} m${sharing(i)}`,
    })) - 1;
    at[i].width = genes.push(Object.freeze({
      name: `body.${b.id}.width`, min: Math.max(b.width * (1 - range), thinnest), max: b.width * (1 + range), initial: b.width, kind: 'real', unit: 'm',
      description: `width of bone "${b.id}", drawn ${shown(b.width)} m${sharing(i)}`,
    })) - 1;
    // A joint drawn at its parent's end stays there (a knee at the end of
    // the thigh); one drawn partway moves within the range of its distance
    // from the nearer end, and so never leaves the parent.
    const e = places[i]?.fromEnd ?? 0;
    if (e > 0) {
      at[i].joint = genes.push(Object.freeze({
        name: `body.${b.id}.joint`, min: e * (1 - range), max: Math.min(1, e * (1 + range)), initial: e, kind: 'real', unit: "share of the parent's half length",
        description: `distance of the joint of "${b.id}" from the nearer end of its parent "${bones[b.parent].id}", drawn ${shown(e)}${sharing(i)}`,
      })) - 1;
    }
  });
  const { order } = treeOrder(drawn);
  /** @param {readonly BuiltBone[]} bs @param {{ x: number, y: number, radius: number }} head */
  const lowest = (bs, head) => Math.min(head.y - head.radius, ...bs.map((b) => Math.min(...boneCorners(b).map((p) => p[1]))));
  const drawnLowest = lowest(bones, drawn.head);
  const drawnHeadBottom = drawn.head.y - drawn.head.radius;

  /** @param {ArrayLike<number>} values */
  const document = (values) => {
    // filled parents first (tree order): a bone's parent is built before it is read
    const built = /** @type {BuiltBone[]} */ (bones.map(() => /** @type {BuiltBone | null} */ (null)));
    for (const i of order) {
      const b = bones[i], g = at[rep[i]];
      const length = values[g.length], width = values[g.width];
      let from;
      if (i === 0) from = b.from;
      else {
        const p = built[b.parent];
        const place = /** @type {JointPlace} */ (places[i]);
        const e = g.joint >= 0 ? values[g.joint] : place.fromEnd;
        const along = place.end * (1 - e) * p.halfLength, across = place.across * p.halfWidth;
        const c = cos(p.angle), s = sin(p.angle);
        from = [p.x + along * c - across * s, p.y + along * s + across * c];
      }
      const to = [from[0] + length * cos(b.angle), from[1] + length * sin(b.angle)];
      built[i] = { from, to, width, angle: b.angle, halfLength: length / 2, halfWidth: width / 2, x: (from[0] + to[0]) / 2, y: (from[1] + to[1]) / 2 };
    }
    // Stand the body where the drawn one stands: its lowest point at the
    // drawn lowest point, so that feet drawn on the ground stay on it.
    const head = { x: built[0].to[0], y: built[0].to[1], radius: drawn.head.radius };
    let dy = drawnLowest - lowest(built, head);
    // a body whose head became its lowest point is stood on no lower than the drawn head
    if (head.y - head.radius + dy <= 0) dy = drawnHeadBottom - (head.y - head.radius);
    const d = /** @type {{ bones: object[] }} */ (drawn.document);
    return {
      ...d,
      bones: d.bones.map((db, i) => ({
        ...db, from: [built[i].from[0], built[i].from[1] + dy], to: [built[i].to[0], built[i].to[1] + dy], width: built[i].width,
      })),
    };
  };
  return Object.freeze({
    genes: Object.freeze(genes),
    document,
    model: /** @param {ArrayLike<number>} values */ (values) => validateSkeleton(document(values), { path: 'body' }),
  });
}

/**
 * The gene values of the drawn body itself (every bone as drawn): each gene's
 * `initial`, where CMA-ES starts its search.
 * @param {import('./skeleton.js').SkeletonModel} drawn
 * @param {BodySpec} spec
 */
export function drawnBodyValues(drawn, spec) {
  return bodyPlan(drawn, spec).genes.map((g) => /** @type {number} */ (g.initial));
}

/**
 * A body's sizes, for reports: each bone's length and width, m, its mass, kg,
 * the creature's size and total mass.
 * @param {import('./skeleton.js').SkeletonModel} model
 */
export function bodySizes(model) {
  const r = /** @param {number} x */ (x) => Math.round(x * 1e4) / 1e4;
  return {
    size: r(creatureSize(model)),
    mass: r(model.mass),
    bones: Object.fromEntries(model.bones.map((b) => [b.id, { length: r(2 * b.halfLength), width: r(b.width), mass: r(b.mass) }])),
  };
}

/**
 * The chain of bones from the torso to the one that reaches lowest in the
 * drawn pose: the creature's leg, torso excluded.
 * @param {import('./skeleton.js').SkeletonModel} model
 */
export function legChain(model) {
  let low = 1, lowY = Infinity;
  model.bones.forEach((b, i) => {
    if (i === 0) return;
    const y = Math.min(...boneCorners(b).map((p) => p[1]));
    // of limbs drawn level (mirrored legs), the first
    if (y < lowY - 1e-9) { lowY = y; low = i; }
  });
  const chain = [];
  for (let i = low; i > 0; i = model.bones[i].parent) chain.push(i);
  return chain;
}

/** @param {SkeletonModel} model @param {readonly number[]} chain */
const legOverTorso = (model, chain) => chain.reduce((a, i) => a + model.bones[i].halfLength, 0) / model.bones[0].halfLength;

/**
 * The body measures MAP-Elites can place an individual by, each the evolved
 * body's over the drawn one's (1: as drawn), so one range fits every creature.
 * @type {Readonly<Record<string, { description: string, range: [number, number], measure: (evolved: import('./skeleton.js').SkeletonModel, drawn: import('./skeleton.js').SkeletonModel) => number }>>}
 */
export const BODY_MEASURES = Object.freeze({
  legRatio: {
    description: "leg length over torso length, as a share of the drawn body's (the leg: the bones from the torso to the one drawn lowest)",
    range: [0, 3],
    measure: (evolved, drawn) => { const chain = legChain(drawn); return legOverTorso(evolved, chain) / legOverTorso(drawn, chain); },
  },
  massRatio: {
    description: "the body's total mass as a share of the drawn body's",
    range: [0, 3],
    measure: (evolved, drawn) => evolved.mass / drawn.mass,
  },
});
