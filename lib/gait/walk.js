// The walk verdict: whether a motion is a walk a viewer would call natural,
// judged as a viewer judges it, over a fixed time with the goal out of
// reach. A pure function of a trajectory recorded every step, so it is
// tested on trajectories whose answer is known (test/gait/walk.test.js), and it
// judges an elite of any profile the same way once it is replayed for the
// whole time (lib/run/replay.js, replayForWalk). docs/fitness.md defines each
// field.
import { FALL_HEAD, FALL_TILT, headRidesLow, hasFallen } from './falls.js';
import { findGaitLoop } from './loop.js';
import { readFeet } from './feet.js';
import { heightAt } from '../terrain/geometry.js';
import { ConfigError, NoGaitCycleError } from '../support/errors.js';

export { WALK_BARS } from './walk-bars.js';
import { WALK_BARS, quantile } from './walk-bars.js';
export { FALL_HEAD, FALL_TILT };

/**
 * @typedef {object} WalkVerdict
 * @property {number} seconds     s the motion was watched for
 * @property {number} survived    s before the first fall (the whole time if none)
 * @property {number | null} froude  the torso's mean speed after the settling time as v²/(g h), signed
 *   (negative backwards); h the leg length (the hips' drawn height), or for a creature without legs the
 *   torso's starting height; null when it fell before the settling time ended
 * @property {number | null} tiltRms  degrees: the torso's RMS rotation from its start over that span
 * @property {number | null} headBob  (95th − 5th percentile of head height) / starting head height, over that span
 * @property {number | null} headLow  5th percentile of head height / starting head height, over that span
 * @property {number | null} loopSeam  the relative seam error of the best gait loop (lib/gait/loop.js), or null
 *   when the pose has no period (or too little was left before the fall to look for one)
 * @property {boolean} headRidesLow  the head starts within one radius of the ground: its contact is the
 *   creature's gait, not a fall, and its height is reported but not judged
 * @property {'walk' | 'run' | 'hop' | 'skip' | 'crawl' | 'none' | null} [gait]  what the feet did over that span
 *   (lib/gait/feet.js); null when it fell before the settling time ended. Absent where the trajectory recorded
 *   no contacts (an elite judged before feet were measured)
 * @property {{ id: string, duty: number }[]} [feet]  each leg's duty factor over that span
 * @property {number | null} [flight]  the share of that span with no foot on the ground
 * @property {number[] | null} [phase]  each leg's footfall after the first leg's, as a share of its stride
 * @property {number | null} [strideLength]  torso progress per stride over the leg length
 * @property {number | null} [strideLengthExpected]  Alexander's 2.3 Fr^0.3 at that Froude number
 * @property {number | null} [strideFrequency]  Hz
 * @property {number | null} [passes]  a biped's feet passing each other, per stride
 * @property {number | null} [otherContact]  the share of that span with something other than a foot on the ground
 * @property {boolean} natural   survived the whole time, every bar of WALK_BARS cleared, and for a creature with
 *   legs, a walk below the walk–run transition (a walk or a run from it)
 */

/** The feet's fields of a motion that fell before its span began. */
const NO_FEET = Object.freeze({
  gait: null, feet: [], flight: null, phase: null, strideLength: null, strideLengthExpected: null, strideFrequency: null, passes: null, otherContact: null,
});

/** @param {number} d */
const wrap = (d) => {
  const t = d % (2 * Math.PI);
  return t > Math.PI ? t - 2 * Math.PI : t <= -Math.PI ? t + 2 * Math.PI : t;
};

/**
 * Judges a motion. The trajectory must be recorded every step and last the
 * whole `seconds` unless the creature fell first (a replay with the goal out
 * of reach: under the report's profile a run ends at the goal line).
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {{ seconds: number, gravity: number }} options  seconds: the time it is judged over;
 *   gravity: |g| of its world, m/s² (10 where there is none)
 * @returns {WalkVerdict}
 */
export function walkVerdict(t, { seconds, gravity }) {
  if (t.every !== 1) throw new ConfigError(`expected a trajectory recorded every step, found every ${t.every}`, { path: 'trajectory.every' });
  const nb = t.bodies.length;
  const head = t.bodies.findIndex((b) => b.kind === 'circle');
  const p = t.poses;
  const surface = t.terrain?.surface ?? null;
  /** @param {number} x */
  const ground = (x) => (surface ? heightAt(surface, x) : 0);
  /** @param {number} f  frame @param {number} b  body @param {number} k  0 x, 1 y, 2 angle */
  const at = (f, b, k) => p[(f * nb + b) * 3 + k];
  const headY = (/** @type {number} */ f) => at(f, head, 1) - ground(at(f, head, 0));
  const headY0 = headY(0);
  const torsoY0 = at(0, 0, 1) - ground(at(0, 0, 0));
  // the Froude number's h: the leg length, or the torso's height for a creature without legs
  const legs = t.legs ?? [];
  const h = legs.length ? legs.reduce((a, l) => a + l.hipHeight, 0) / legs.length : torsoY0;
  const low = headRidesLow(headY0, /** @type {number} */ (t.bodies[head].radius));
  const g = gravity > 0 ? gravity : 10;
  const dt = t.timeStep;

  // the first fall, and the torso's unwrapped tilt up to it
  const tilt = new Float64Array(t.frameCount);
  let end = t.frameCount - 1;
  let fell = false;
  const m = { headY: 0, headY0, headTouched: false, tilt: 0 };
  for (let f = 0; f < t.frameCount; f++) {
    if (f > 0) tilt[f] = tilt[f - 1] + wrap(at(f, 0, 2) - at(f - 1, 0, 2));
    m.headY = headY(f);
    m.headTouched = t.headContact[f] === 1;
    m.tilt = tilt[f];
    if (hasFallen(m, low)) { end = f; fell = true; break; }
  }
  const survived = fell ? t.steps[end] * dt : Math.min(seconds, t.steps[end] * dt);
  const whole = !fell && t.steps[end] * dt >= seconds - dt / 2;

  // the span after the settling time, up to the end or the fall
  let from = 0;
  while (from <= end && t.steps[from] * dt < WALK_BARS.settle) from += 1;
  /** @type {WalkVerdict} */
  const out = {
    seconds, survived, froude: null, tiltRms: null, headBob: null, headLow: null, loopSeam: null, headRidesLow: low, natural: false,
  };
  const withFeet = Boolean(t.contacts);
  if (withFeet) Object.assign(out, NO_FEET);
  if (end - from >= 1) {
    const v = (at(end, 0, 0) - at(from, 0, 0)) / ((t.steps[end] - t.steps[from]) * dt);
    out.froude = h > 0 ? (Math.sign(v) * v * v) / (g * h) : null;
    if (withFeet) {
      const f = readFeet(t, { from, end, gravity: g, froude: out.froude });
      Object.assign(out, {
        gait: f.gait, feet: f.feet, flight: f.flight, phase: f.phase, strideLength: f.strideLength, strideLengthExpected: f.strideLengthExpected,
        strideFrequency: f.strideFrequency, passes: f.passes, otherContact: f.otherContact,
      });
    }
    let s = 0;
    const heights = new Float64Array(end - from + 1);
    for (let f = from; f <= end; f++) { s += tilt[f] * tilt[f]; heights[f - from] = headY(f); }
    out.tiltRms = (Math.sqrt(s / (end - from + 1)) * 180) / Math.PI;
    heights.sort();
    if (headY0 > 0) {
      out.headBob = (quantile(heights, 0.95) - quantile(heights, 0.05)) / headY0;
      out.headLow = quantile(heights, 0.05) / headY0;
    }
    // findGaitLoop as `render --loop` calls it, with any seam accepted, so that
    // the error is reported even where it misses the bar. A loop needs a few
    // cycles: none is looked for in a motion that fell soon after settling.
    if ((t.steps[end] - t.steps[from]) * dt >= WALK_BARS.settle) {
      try {
        const cut = fell ? { ...t, frameCount: end + 1, steps: t.steps.subarray(0, end + 1), poses: t.poses.subarray(0, (end + 1) * nb * 3), headContact: t.headContact.subarray(0, end + 1) } : t;
        out.loopSeam = findGaitLoop(cut, { tolerance: 1 }).relativeSeamError;
      } catch (e) {
        if (!(e instanceof NoGaitCycleError)) throw e;
      }
    }
  }
  const b = WALK_BARS;
  // a creature with legs is judged by its feet; one without, by its speed
  const gaitFits = legs.length ? (out.gait === 'walk' || (out.gait === 'run' && out.froude !== null && out.froude >= b.runFroude))
    : out.froude !== null && out.froude <= b.froudeMax;
  out.natural = whole && out.froude !== null && out.froude >= b.froudeMin && gaitFits
    && out.tiltRms !== null && out.tiltRms <= b.tiltRms
    && (low || (out.headBob !== null && out.headBob <= b.headBob && out.headLow !== null && out.headLow >= b.headLow))
    && out.loopSeam !== null && out.loopSeam <= b.loopSeam;
  return out;
}
