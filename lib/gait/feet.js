// The feet: which touch the ground, when, and which leg leads, read from a
// trajectory that recorded its contacts (lib/simulation/trajectory.js) over
// the span a walk is judged on. A pure function of that record, so each
// measure is tested on motions whose answer is known (test/gait/feet.test.js).
// Definitions (docs/fitness.md has them with their sources):
//   feet          each leg's id and duty factor: the share of the span its foot is on the ground (Alexander 1984)
//   flight        the share of the span with no foot on the ground
//   phase         each leg's footfall after the first leg's, as a share of its stride (Hildebrand's limb phase)
//   strides       the first leg's strides in the span, and their mean length (s) and frequency (Hz)
//   strideLength  the distance the torso covers in a stride over the leg length, with Alexander's 2.3 Fr^0.3 beside it
//   passes        for a biped (one girdle of two legs): how often a stride the feet pass each other
//   otherContact  the share of the span with something other than a foot on the ground, and which bones
//   gait          walk, run, hop, skip, crawl or none, from the above
import { onSole } from '../creature/legs.js';
import { atan2, cos, pow, sin } from '../math/index.js';

/**
 * Gaps in a foot's contact, and contacts, no longer than this share of the leg time √(h/g) are noise: a foot
 * rolling from heel to toe leaves the ground for a frame or two between its bones, a swing foot brushes it. (For
 * the human, 40 ms; a run's flight lasts 60 ms and more.)
 */
export const DEBOUNCE_SHARE = 0.3;
/** Footfalls within this share of a stride of each other land together. */
export const TOGETHER = 0.15;
/** A gait's footfalls are even when each gap between successive footfalls is within this share of a stride of 1/n. */
export const EVEN_SLACK = 0.1;
/** The feet of two legs are apart (one leads) beyond this share of the leg length. */
export const PASS_MARGIN = 0.02;

/** The bars the gait names are drawn at. */
export const GAIT_BARS = Object.freeze({
  /** a walk: every leg down at least this share of the time (a duty factor over 0.5: Alexander 1984) */
  walkDuty: 0.5,
  /** a walk: airborne at most this share of the time */
  walkFlight: 0.05,
  /** a walk: something other than a foot on the ground at most this share of the time */
  walkOther: 0.02,
  /** a biped's feet pass each other this often a stride, give or take half a pass */
  passes: 2,
  /** a creature with legs crawls when something other than its feet bears on the ground this share of the time */
  crawlOther: 0.5,
});

/**
 * @typedef {object} Feet
 * @property {{ id: string, duty: number }[]} feet
 * @property {number | null} flight  null for a creature without legs
 * @property {(number | null)[] | null} phase  per leg, in [0, 1); the first leg's is 0; a leg that never landed
 *   within one of the first leg's strides has null; the whole is null with fewer than two strides
 * @property {number} strides
 * @property {number | null} strideFrequency  Hz
 * @property {number | null} strideLength  torso progress per stride over the leg length
 * @property {number | null} strideLengthExpected  Alexander's 2.3 Fr^0.3 at the span's Froude number
 * @property {number | null} passes  a biped's passes per stride (null for other creatures)
 * @property {number} otherContact
 * @property {{ id: string, share: number }[]} otherBones  what else touched, by share of the span
 * @property {'walk' | 'run' | 'hop' | 'skip' | 'crawl' | 'none'} gait
 */

/**
 * @typedef {object} Footfalls  frame by frame over a span of a trajectory
 * @property {Uint8Array[]} down  per leg: 1 where its foot is on the ground (a flicker of the noise's length smoothed away)
 * @property {Uint8Array} other  1 where something other than a foot touches the ground (a knee, a hand, the head)
 * @property {Float64Array} otherCount  per bone, then the head: the frames it touched off a sole
 */

/**
 * Which feet are on the ground, and what else touches it, frame by frame
 * over frames [from, end] of a trajectory that recorded its contacts: what
 * the feet's measures and a footfall diagram read.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {{ from: number, end: number, gravity: number }} span
 * @returns {Footfalls}
 */
export function footfalls(t, { from, end, gravity }) {
  const legs = t.legs ?? [];
  const bones = t.bodies.length - 1;
  const frames = Math.max(0, end - from + 1);
  const C = /** @type {Float32Array} */ (t.contacts);
  // the leg of each bone that has a sole
  const legOf = new Int16Array(bones).fill(-1);
  legs.forEach((l, k) => { for (const sole of l.soles) legOf[sole.bone] = k; });
  const down = legs.map(() => new Uint8Array(frames));
  const other = new Uint8Array(frames);
  const otherCount = new Float64Array(bones + 1);
  for (let i = 0; i < frames; i++) {
    const f = from + i;
    for (let b = 0; b < bones; b++) {
      const lo = C[(f * bones + b) * 2], hi = C[(f * bones + b) * 2 + 1];
      if (Number.isNaN(lo)) continue;
      const leg = legOf[b];
      const soles = leg >= 0 ? legs[leg].soles : [];
      const loOn = onSole(soles, b, lo), hiOn = onSole(soles, b, hi);
      if (loOn || hiOn) down[leg][i] = 1;
      // a bone touching off its sole (a knee, a shin's upper end, a hand) is not a foot
      if (!loOn || !hiOn) { other[i] = 1; otherCount[b] += 1; }
    }
    if (t.headContact[f]) { other[i] = 1; otherCount[bones] += 1; }
  }
  const h = legHeight(legs);
  const tL = h > 0 && gravity > 0 ? Math.sqrt(h / gravity) : 0.25;
  const noise = Math.max(1, Math.floor((DEBOUNCE_SHARE * tL) / t.timeStep));
  for (const d of down) debounce(d, noise);
  return { down, other, otherCount };
}

/** The mean hip height of a trajectory's legs, m (0 without legs). @param {import('../simulation/trajectory.js').TrajectoryLeg[]} legs */
const legHeight = (legs) => (legs.length ? legs.reduce((s, l) => s + l.hipHeight, 0) / legs.length : 0);

/**
 * Reads the feet of a trajectory over frames [from, end].
 * @param {import('../simulation/trajectory.js').Trajectory} t  recorded every step, with contacts
 * @param {{ from: number, end: number, gravity: number, froude: number | null }} span  froude: the span's Froude number (leg)
 * @returns {Feet}
 */
export function readFeet(t, { from, end, gravity, froude }) {
  const legs = t.legs ?? [];
  const nb = t.bodies.length;
  const bones = nb - 1;
  const frames = Math.max(0, end - from + 1);
  const h = legHeight(legs);
  const { down, other, otherCount } = footfalls(t, { from, end, gravity });
  /** @param {number} n */
  const share = (n) => (frames ? n / frames : 0);
  const feet = legs.map((l, k) => ({ id: l.id, duty: share(count(down[k])) }));
  let airborne = 0;
  let others = 0;
  for (let i = 0; i < frames; i++) {
    if (!down.some((d) => d[i])) airborne += 1;
    if (other[i]) others += 1;
  }
  const otherBones = [];
  for (let b = 0; b <= bones; b++) {
    if (otherCount[b] > 0) otherBones.push({ id: b < bones ? String(t.bodies[b].id) : 'head', share: share(otherCount[b]) });
  }
  /** @type {Feet} */
  const out = {
    feet, flight: share(airborne), phase: null, strides: 0, strideFrequency: null, strideLength: null, strideLengthExpected: null,
    passes: null, otherContact: share(others), otherBones, gait: 'none',
  };
  if (legs.length === 0) {
    out.flight = null;
    out.gait = frames > 1 && froude !== null && froude > 0 ? 'crawl' : 'none';
    return out;
  }
  const landings = down.map(touchdowns);
  const ref = landings[0];
  out.strides = Math.max(0, ref.length - 1);
  if (out.strides >= 2) {
    const stride = (ref[ref.length - 1] - ref[0]) / out.strides;
    out.strideFrequency = 1 / (stride * t.timeStep);
    const x0 = t.poses[((from + ref[0]) * nb) * 3], x1 = t.poses[((from + ref[ref.length - 1]) * nb) * 3];
    out.strideLength = h > 0 ? (x1 - x0) / out.strides / h : null;
    out.strideLengthExpected = froude !== null && froude > 0 ? 2.3 * pow(froude, 0.3) : null;
    out.phase = landings.map((l, k) => (k === 0 ? 0 : limbPhase(ref, l)));
    out.phase = out.phase.map((p) => (Number.isNaN(p) ? null : p));
    if (legs.length === 2 && legs[0].girdle === legs[1].girdle) out.passes = passesPerStride(t, legs, from, end, h) * stride;
  }
  out.gait = nameGait(out, legs);
  return out;
}

/** @param {Uint8Array} a */
const count = (a) => a.reduce((s, v) => s + v, 0);

/** Fills gaps, then drops contacts, of at most `n` frames. @param {Uint8Array} d @param {number} n */
function debounce(d, n) {
  /** @param {number} value @param {number} set */
  const runs = (value, set) => {
    let i = 0;
    while (i < d.length) {
      if (d[i] !== value) { i += 1; continue; }
      let j = i;
      while (j < d.length && d[j] === value) j += 1;
      // a run inside the span, not at its edges, shorter than n
      if (i > 0 && j < d.length && j - i <= n) d.fill(set, i, j);
      i = j;
    }
  };
  runs(0, 1);
  runs(1, 0);
}

/** The frames at which a foot comes down (after being up). @param {Uint8Array} d @returns {number[]} */
function touchdowns(d) {
  const out = [];
  for (let i = 1; i < d.length; i++) if (d[i] && !d[i - 1]) out.push(i);
  return out;
}

/**
 * A leg's footfall phase after the reference leg's: for each of its
 * footfalls inside a reference stride, how far into that stride it lands; the
 * circular mean of those.
 * @param {number[]} ref
 * @param {number[]} mine
 */
function limbPhase(ref, mine) {
  let sx = 0, sy = 0, n = 0;
  for (const f of mine) {
    let k = 0;
    while (k + 1 < ref.length && ref[k + 1] <= f) k += 1;
    if (k + 1 >= ref.length || f < ref[k]) continue;
    const p = (f - ref[k]) / (ref[k + 1] - ref[k]);
    sx += cos(2 * Math.PI * p); sy += sin(2 * Math.PI * p); n += 1;
  }
  if (n === 0) return NaN;
  const a = atan2(sy, sx) / (2 * Math.PI);
  return a < 0 ? a + 1 : a;
}

/**
 * How often a frame a biped's feet pass each other, with a margin against noise.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {import('../simulation/trajectory.js').TrajectoryLeg[]} legs
 * @param {number} from
 * @param {number} end
 * @param {number} h
 */
function passesPerStride(t, legs, from, end, h) {
  const nb = t.bodies.length;
  /** @param {number} f @param {import('../simulation/trajectory.js').TrajectoryLeg} l */
  const x = (f, l) => {
    const b = l.bones[l.bones.length - 1];
    const p = ((f * nb) + b) * 3;
    const body = t.bodies[b];
    return t.poses[p] + cos(t.poses[p + 2]) * l.footPoint * /** @type {number} */ (body.halfLength);
  };
  const margin = PASS_MARGIN * h;
  let side = 0;
  let passes = 0;
  for (let f = from; f <= end; f++) {
    const d = x(f, legs[0]) - x(f, legs[1]);
    const s = d > margin ? 1 : d < -margin ? -1 : 0;
    if (s !== 0 && side !== 0 && s !== side) passes += 1;
    if (s !== 0) side = s;
  }
  return passes / Math.max(1, end - from);
}

/** The circular distance between two phases, in [0, 0.5]. */
/** @param {number} a @param {number} b */
const apart = (a, b) => { const d = Math.abs(a - b) % 1; return Math.min(d, 1 - d); };

/**
 * The gait's name from the measures.
 * @param {Feet} m
 * @param {import('../simulation/trajectory.js').TrajectoryLeg[]} legs
 * @returns {Feet['gait']}
 */
function nameGait(m, legs) {
  const b = GAIT_BARS;
  if (m.otherContact >= b.crawlOther) return 'crawl';
  if (!m.phase || m.phase.some((p) => p === null)) return 'none';
  const phase = /** @type {number[]} */ (m.phase);
  const n = phase.length;
  const sorted = [...phase].sort((x, y) => x - y);
  if (sorted.every((p) => apart(p, sorted[0]) < TOGETHER)) return 'hop';
  const gaps = sorted.map((p, k) => (k + 1 < n ? sorted[k + 1] - p : 1 + sorted[0] - p));
  let even = gaps.every((g) => Math.abs(g - 1 / n) <= EVEN_SLACK);
  // the girdles alternate: successive footfalls come from different girdles (a walk's footfall order)
  const girdles = new Set(legs.map((l) => l.girdle)).size;
  if (even && girdles > 1 && n > girdles) {
    const order = phase.map((p, k) => ({ p, g: legs[k].girdle })).sort((x, y) => x.p - y.p);
    even = order.every((o, k) => o.g !== order[(k + 1) % n].g);
  }
  if (even && m.passes !== null && Math.abs(m.passes - b.passes) > 0.5) even = false;
  if (!even) return 'skip';
  // a creature with legs has a flight share
  const flight = /** @type {number} */ (m.flight);
  if (flight <= b.walkFlight && m.feet.every((f) => f.duty >= b.walkDuty) && m.otherContact <= b.walkOther) return 'walk';
  if (flight > b.walkFlight && m.feet.every((f) => f.duty < b.walkDuty)) return 'run';
  return 'skip';
}
