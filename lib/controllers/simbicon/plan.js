// The simbicon controller's plan for a creature (lib/controllers/simbicon/
// index.js): its legs and girdles, the program each leg and each other joint
// runs, and the gene table they make. Built once per creature from its
// drawn pose, by shape, never by name.
//
// Genes, in chromosome order:
//   - the stride: its period and duty, each against what animals take at the
//     speed asked for (gait.js); the torso: its lean, and the stance hips'
//     stiffness and damping on it; SIMBICON's balance feedback c_d and c_v;
//     where the stride clock starts;
//   - each girdle after the first: its lag behind the first, beyond a walk's footfall order;
//   - each leg program (a girdle's legs of one shape share one): the swing
//     thigh's angle early and late in the swing (and with several girdles,
//     the stance thigh's where it lifts); each further joint's angle in
//     stance, at the push-off that ends it, early and late in the swing;
//   - each joint outside the legs (a pair of mirrored limbs shares one): the
//     angle it swings around, how far, and where in the stride.
// Each gene starts (CMA-ES's first mean) at SIMBICON's walk (Yin et al. 2007,
// its 2D walk's targets) in the creature's own units, and a search starts
// with a step of SPREAD of its range around it.
import { ConfigError } from '../../support/errors.js';
import { atan2, cos, sin } from '../../math/index.js';

/** A search's first step, as a share of each gene's range: near the walk it starts from (CMA-ES: 1.5 of the box's 10). */
export const SPREAD = 0.15;
/** rad either side of a knee's centre its genes range over; a joint further down, FOOT_SPAN. */
export const KNEE_SPAN = 1.5;
export const FOOT_SPAN = 0.8;
/** strides a girdle's lag may stray from a walk's footfall order: within the gait verdict's even-spacing slack */
export const LAG_NUDGE = 0.08;
/** rad either side of its centre a joint outside the legs swings at most (offset plus amplitude). */
export const LIMB_SPAN = 2;

export const wrap = /** @param {number} a */ (a) => a - 2 * Math.PI * Math.round(a / (2 * Math.PI));
export const frac = /** @param {number} x */ (x) => x - Math.floor(x);
/** The circular mean of angles (mirrored arms drawn at ±150° average to 180°, not 0°). @param {number[]} as */
const meanAngle = (as) => atan2(as.reduce((s, a) => s + sin(a), 0), as.reduce((s, a) => s + cos(a), 0));

/**
 * @param {string} name @param {number} min @param {number} max @param {string} unit @param {string} description @param {number} initial
 * @returns {import('../../genome/gene.js').Gene}
 */
const gene = (name, min, max, unit, description, initial) => Object.freeze({ name, min, max, kind: /** @type {const} */ ('real'), unit, description, initial, spread: SPREAD });

/**
 * @typedef {object} JointProgram  a leg joint below the hip
 * @property {number} centre  rad: the mean of its legs' drawn angles between the bone and its parent
 * @property {number} span    rad either side of the centre its genes range over
 * @property {number} stance  gene indices
 * @property {number} push    at the end of the stance
 * @property {number} early
 * @property {number} late
 */

/**
 * @typedef {object} LegProgram
 * @property {number} hipEarly  gene indices: the swing thigh's angle from straight down, early and late in the swing
 * @property {number} hipLate
 * @property {JointProgram[]} joints
 * @property {number} drawnHip  rad: the mean of its legs' drawn thigh angles from straight down
 */

/**
 * @typedef {object} LimbJoint  a joint outside the legs
 * @property {number} joint
 * @property {{ centre: number, offset: number, amplitude: number, phase: number }} program  centre rad; the rest gene indices
 * @property {number} shift  strides: a mirrored limb's half a stride after its mate
 */

/**
 * @typedef {object} Plan
 * @property {import('../../creature/legs.js').Leg[]} legs
 * @property {number} hipHeight  m, the mean leg length
 * @property {readonly import('../../genome/gene.js').Gene[]} genes
 * @property {number} start  gene index of where the clock starts
 * @property {number} frontOffset  the frontmost foot's leg's place in the stride (the clock starts at its swing)
 * @property {number[]} walkLag  per girdle, strides it lags the first in a walk's footfall order
 * @property {number[]} lag  per girdle, its lag's gene index (−1 for the first)
 * @property {LegProgram[]} programs
 * @property {number[]} legProgram  per leg, its program
 * @property {{ hip: number, joints: number[] }[]} legTurns  per leg, rad added to its program's angles: 0 for legs
 *   of one shape, for legs of different shapes its own drawn angles less the program's means
 * @property {number[]} legOffset  per leg, its place in its girdle's stride (k / legs in the girdle)
 * @property {LimbJoint[]} limbs
 * @property {number} upperWeight  N·m: the upper body's weight times its centre's distance from the hips
 * @property {number[]} drawnRel  per bone, its drawn angle from its parent's (0 for the torso)
 */

const plans = new WeakMap();

/**
 * The plan for a creature, cached: every evaluation asks for it.
 * @param {import('../../creature/skeleton.js').SkeletonModel} model
 * @param {import('../../creature/body-facts.js').BodyFacts} body
 * @returns {Plan}
 */
export function planOf(model, body) {
  let plan = plans.get(model);
  if (!plan) plans.set(model, (plan = makePlan(model, body)));
  return plan;
}

/**
 * @param {import('../../creature/skeleton.js').SkeletonModel} model
 * @param {import('../../creature/body-facts.js').BodyFacts} body
 */
function makePlan(model, body) {
  const { legs, girdles, hipHeight } = body.legs;
  if (legs.length < 2) {
    throw new ConfigError(`the simbicon controller needs a creature with two or more legs (chains of bones that hang from a branching bone and reach the ground); "${model.name}" has ${legs.length}: use cpg or neural`, { path: 'controller' });
  }
  const bones = model.bones;
  const rel = /** @param {number} child */ (child) => wrap(bones[child].angle - bones[bones[child].parent].angle);
  /** @type {import('../../genome/gene.js').Gene[]} */
  const genes = [
    gene('stride', 0.5, 2, '', "the stride period, as a share of the period animals take at the speed asked for (Alexander's stride length over the speed)", 1),
    gene('duty', -0.25, 0.25, '', 'the share of its stride a leg spends in stance, over the share animals take at the speed asked for', 0),
    gene('lean', -0.6, 0.1, 'rad', "the torso's target tilt from its drawn angle (counter-clockwise; negative leans forward)", 0),
    gene('torsoStiffness', 0.5, 12, 'per rad', "the stance hips' torque on the torso per radian of tilt from the lean, in units of the upper body's weight times its height over the hips", 5),
    gene('torsoDamping', 0, 1.5, 'leg times', "the stance hips' damping of the torso's turning", 0.3),
    gene('balanceDistance', -0.5, 2, 'rad per leg length', "c_d: the swing hip's step forward per leg length the centre of mass is ahead of the stance feet", 0),
    gene('balanceSpeed', -0.5, 2, 'rad per √(g·leg)', "c_v: the swing hip's step forward per unit of the centre of mass's speed over the speed asked for", 0.5),
  ];
  const at = /** @param {import('../../genome/gene.js').Gene} g */ (g) => { genes.push(g); return genes.length - 1; };
  // The clock starts, by default, with the frontmost foot's leg beginning its
  // swing, so that the body first falls forward over the feet behind it.
  const offsetOf = /** @param {import('../../creature/legs.js').Leg} l */ (l) => girdles[l.girdle].legs.indexOf(l.index) / girdles[l.girdle].legs.length;
  const front = legs.reduce((a, l) => (footDrawnX(bones, l) > footDrawnX(bones, a) ? l : a), legs[0]);
  const start = at(gene('start', -0.5, 0.5, 'strides', "where the stride clock starts, after the frontmost foot's leg begins its swing", 0.02));
  // A walk's footfall order is structure, as the mirrored legs' half stride is: girdle i lags the first by
  // i / legs, so that the feet land one at a time, evenly, each after one of another girdle (for four legs
  // a quarter stride: hind, fore, hind, fore, Hildebrand's lateral-sequence walk). The gene only nudges it,
  // less than the verdict's slack, so that no search can drift to a trot, a pace or a bound.
  const walkLag = girdles.map((g, i) => i / legs.length);
  const lag = girdles.map((g, i) => (i === 0 ? -1 : at(gene(`girdle${i}.lag`, -LAG_NUDGE, LAG_NUDGE, 'strides', 'how far this girdle\'s stride lags the first girdle\'s beyond a walk\'s footfall order (its i / legs of a stride)', 0))));
  /** @type {LegProgram[]} */
  const programs = [];
  const legProgram = new Array(legs.length);
  const legOffset = legs.map(offsetOf);
  const legTurns = new Array(legs.length);
  girdles.forEach((g, gi) => {
    for (const group of programGroups(g.legs, legs)) {
      const members = group.map((l) => legs[l]);
      const p = legProgramOf(members, group.length > 1 ? `girdle${gi}` : legs[group[0]].id, { bones, rel, at });
      // Legs of one shape take the program's angles as they are (mirrored legs, drawn either way, move alike);
      // legs of different shapes turn from their own drawn pose by the program's turns.
      const alike = sameShape(members, bones);
      for (const l of members) {
        legProgram[l.index] = programs.length;
        legTurns[l.index] = alike ? { hip: 0, joints: p.joints.map(() => 0) }
          : { hip: wrap(bones[l.bones[0]].angle + Math.PI / 2 - p.drawnHip), joints: p.joints.map((pj, k) => wrap(rel(l.bones[k + 1]) - pj.centre)) };
      }
      programs.push(p);
    }
  });
  const limbs = limbJoints(model, body, { rel, at });
  return {
    legs, hipHeight, genes: Object.freeze(genes), start, frontOffset: offsetOf(front), walkLag, lag, programs, legProgram, legTurns, legOffset,
    limbs, upperWeight: upperWeight(model, legs, hipHeight, body.gravity),
    drawnRel: bones.map((b, i) => (i > 0 ? rel(i) : 0)),
  };
}

/** A leg's shape: its bones' lengths and widths. @param {import('../../creature/legs.js').Leg} l @param {readonly import('../../creature/skeleton.js').BoneModel[]} bones */
const shapeOf = (l, bones) => l.bones.map((b) => `${(2 * bones[b].halfLength).toPrecision(6)}x${bones[b].width.toPrecision(6)}`).join(',');
const sameShape = /** @param {import('../../creature/legs.js').Leg[]} members @param {readonly import('../../creature/skeleton.js').BoneModel[]} bones */ (members, bones) => members.every((l) => shapeOf(l, bones) === shapeOf(members[0], bones));

/**
 * A girdle's legs that share a program: all of them when they have as many bones, else each its own.
 * @param {number[]} girdleLegs  leg indices
 * @param {import('../../creature/legs.js').Leg[]} legs
 * @returns {number[][]}
 */
function programGroups(girdleLegs, legs) {
  return girdleLegs.every((l) => legs[l].bones.length === legs[girdleLegs[0]].bones.length) ? [girdleLegs] : girdleLegs.map((l) => [l]);
}

/**
 * One leg program's genes, for legs of one shape.
 * @param {import('../../creature/legs.js').Leg[]} group
 * @param {string} name  its genes' prefix
 * @param {{ bones: readonly import('../../creature/skeleton.js').BoneModel[], rel: (child: number) => number, at: (g: import('../../genome/gene.js').Gene) => number }} context
 *   rel: a bone's drawn angle from its parent's; at: adds a gene, returning its index
 * @returns {LegProgram}
 */
function legProgramOf(group, name, { bones, rel, at }) {
  const first = group[0];
  // the hip's angles are the thigh's from straight down (forward positive), around the mean of its drawn ones
  const drawn = meanAngle(group.map((l) => bones[l.bones[0]].angle + Math.PI / 2));
  /** @param {string} key @param {number} lo @param {number} hi @param {number} initial @param {string} description */
  const hipGene = (key, lo, hi, initial, description) => at(gene(`${name}.hip.${key}`, drawn + lo, drawn + hi, 'rad', description, drawn + initial));
  return {
    drawnHip: drawn,
    hipEarly: hipGene('swingEarly', -0.6, 1.5, 0.5, 'the swing thigh\'s angle from straight down (forward positive) early in the swing'),
    hipLate: hipGene('swingLate', -0.6, 1.2, -0.1, 'the swing thigh\'s angle from straight down where it reaches for the ground'),
    joints: first.bones.slice(1).map((bone, k) => {
      const centre = meanAngle(group.map((l) => rel(l.bones[k + 1])));
      // a knee bent a little in stance, much early in the swing, a little late; an ankle level in stance,
      // its toes up early in the swing and a little late (SIMBICON's walk)
      const knee = k === 0;
      const span = knee ? KNEE_SPAN : FOOT_SPAN;
      const lift = liftSign(bones[bone], knee ? 1.1 : 0.6);
      const joint = `${name}.${group.length > 1 ? bones[bone].id.replace(/^(left|right)-/, '') : bones[bone].id}`;
      /** @param {string} key @param {number} initial @param {string} description */
      const angle = (key, initial, description) => at(gene(`${joint}.${key}`, centre - span, centre + span, 'rad', description, centre + lift * initial));
      return {
        centre, span,
        stance: angle('stance', knee ? 0.05 : 0, 'the angle between the bone and its parent in stance'),
        // the push-off at the end of the stance: as in stance to start with
        push: angle('push', knee ? 0.05 : 0, 'the angle between the bone and its parent at the end of the stance (the push-off)'),
        early: angle('swingEarly', knee ? 1.1 : 0.6, 'the angle between the bone and its parent early in the swing'),
        late: angle('swingLate', knee ? 0.05 : 0.15, 'the angle between the bone and its parent late in the swing'),
      };
    }),
  };
}

/**
 * The joints outside the legs, each with its program: the two joints at one
 * depth of a pair of mirrored limbs (lib/creature/legs.js) share one, half a
 * stride apart; every other joint has its own.
 * @param {import('../../creature/skeleton.js').SkeletonModel} model
 * @param {import('../../creature/body-facts.js').BodyFacts} body
 * @param {{ rel: (child: number) => number, at: (g: import('../../genome/gene.js').Gene) => number }} make
 * @returns {LimbJoint[]}
 */
function limbJoints(model, body, { rel, at }) {
  const bones = model.bones;
  const inLegs = new Set(body.legs.legs.flatMap((l) => l.bones));
  /** @type {Map<number, number[]>} a pair's members, by the bone listed first */
  const mates = new Map();
  const paired = new Set();
  for (const [a, b] of body.mirroredLimbs) {
    for (let d = 0; d < Math.min(a.length, b.length); d++) { mates.set(a[d], [a[d], b[d]]); paired.add(b[d]); }
  }
  /** @type {LimbJoint[]} */
  const out = [];
  for (let child = 1; child < bones.length; child++) {
    if (inLegs.has(child) || paired.has(child)) continue;
    const members = mates.get(child) ?? [child];
    const name = members.length > 1 ? bones[child].id.replace(/^(left|right|front|rear)-/, '') : bones[child].id;
    const program = {
      centre: meanAngle(members.map(rel)),
      offset: at(gene(`${name}.offset`, -1, 1, 'rad', 'the angle it swings around, from its centre (the mean of its drawn angles)', 0)),
      amplitude: at(gene(`${name}.amplitude`, 0, 1, 'rad', 'half its swing over a stride', 0)),
      phase: at(gene(`${name}.phase`, 0, 1, 'strides', 'where in the stride its swing peaks', 0)),
    };
    members.forEach((b, k) => out.push({ joint: b - 1, program, shift: k / members.length }));
  }
  return out;
}

/**
 * The upper body's (everything but the legs) weight times its centre's distance from the hips, N·m.
 * @param {import('../../creature/skeleton.js').SkeletonModel} model
 * @param {import('../../creature/legs.js').Leg[]} legs
 * @param {number} hipHeight  m
 * @param {number} gravity  m/s²
 */
function upperWeight(model, legs, hipHeight, gravity) {
  const inLegs = new Set(legs.flatMap((l) => l.bones));
  const parts = [...model.bones.filter((_, i) => !inLegs.has(i)).map((b) => ({ m: b.mass, x: b.x, y: b.y })), { m: model.head.mass, x: model.head.x, y: model.head.y }];
  const mass = parts.reduce((a, b) => a + b.m, 0);
  const ux = parts.reduce((a, b) => a + b.m * b.x, 0) / mass, uy = parts.reduce((a, b) => a + b.m * b.y, 0) / mass;
  const hx = legs.reduce((a, l) => a + l.hip[0], 0) / legs.length, hy = legs.reduce((a, l) => a + l.hip[1], 0) / legs.length;
  return mass * gravity * Math.max(Math.hypot(ux - hx, uy - hy), 0.1 * hipHeight);
}

/**
 * Which way a joint turns to lift its bone's far end by `turn`, as the drawn
 * pose says: +1 counter-clockwise, −1 clockwise, the way that raises it
 * more, or where both raise it alike (a straight shin), the one that moves
 * it back (a knee that bends forward, as a human's does).
 * @param {import('../../creature/skeleton.js').BoneModel} b
 * @param {number} turn  rad
 */
export function liftSign(b, turn) {
  const dx = b.to[0] - b.from[0], dy = b.to[1] - b.from[1];
  const end = /** @param {number} a */ (a) => ({ x: dx * cos(a) - dy * sin(a), y: dx * sin(a) + dy * cos(a) });
  const ccw = end(turn), cw = end(-turn);
  const slack = 1e-6 * Math.hypot(dx, dy);
  if (Math.abs(ccw.y - cw.y) > slack) return ccw.y > cw.y ? 1 : -1;
  return ccw.x < cw.x ? 1 : -1;
}

/** A leg's foot point's x in the drawn pose. @param {readonly import('../../creature/skeleton.js').BoneModel[]} bones @param {import('../../creature/legs.js').Leg} leg */
function footDrawnX(bones, leg) {
  const b = bones[leg.foot];
  return b.x + cos(b.angle) * leg.footPoint * b.halfLength;
}
