// The bars of the walk verdict (lib/gait/walk.js), in a module of their own:
// the locomotion profile scores against the same bars.
import { LOOP_DEFAULTS } from './loop.js';

/** The bars a natural walk clears. */
export const WALK_BARS = Object.freeze({
  /** s: the start is a transient; speed, tilt and head are judged after it */
  settle: 2,
  /** Froude number of the torso's mean speed (h the leg length): slower is standing or shuffling */
  froudeMin: 0.03,
  /** a creature without legs (h its torso's height): faster is flinging itself, not crawling */
  froudeMax: 0.6,
  /** the walk–run transition (Alexander 1989): below it a creature with legs must walk; from it, walk or run */
  runFroude: 0.5,
  /** degrees: the torso's RMS rotation from its start */
  tiltRms: 15,
  /** the head's height range (95th − 5th percentile) over its start height */
  headBob: 0.25,
  /** the head's 5th-percentile height over its start height: a crouch is not a walk */
  headLow: 0.75,
  /** the loop's relative seam error: the gait repeats (lib/gait/loop.js, its default tolerance) */
  loopSeam: LOOP_DEFAULTS.tolerance,
});


/** The q-quantile of sorted values (linear between neighbours). @param {ArrayLike<number>} sorted @param {number} q */
export function quantile(sorted, q) {
  const i = q * (sorted.length - 1);
  const lo = Math.floor(i);
  const hi = Math.min(sorted.length - 1, lo + 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (i - lo);
}

/** @param {number} x */
const share = (x) => (x <= 0 ? 0 : x >= 1 ? 1 : x);

/**
 * How far a motion's span measures are past the bars a natural walk clears,
 * in [0, 4]: for each of the torso's RMS tilt, a speed above a walk's
 * fastest, the head's bob and its low point (these two not where the head
 * rides low), the miss as a share of its bar, capped at 1, summed. 0 when
 * every one of them is cleared. The slowest speed is left to the speed term
 * of a profile, and the loop to the search: neither has a share to give.
 * @param {{ froude?: number | null, tiltRms: number | null, headBob: number | null, headLow: number | null }} m
 * @param {boolean} low  the head rides low
 * @param {{ bars?: { tiltRms: number, froudeMax: number, headBob: number, headLow: number }, speed?: boolean }} [how]
 *   bars: a profile's own (a legacy one keeps those it was scored by); speed: false leaves the fastest
 *   speed to the profile's own term (in [0, 3] then)
 */
export function beyondBars(m, low, { bars = WALK_BARS, speed = true } = {}) {
  const b = bars;
  let e = m.tiltRms === null ? 1 : share((m.tiltRms - b.tiltRms) / b.tiltRms);
  if (speed) e += m.froude === null ? 1 : share((/** @type {number} */ (m.froude) - b.froudeMax) / b.froudeMax);
  if (!low) {
    e += m.headBob === null ? 1 : share((m.headBob - b.headBob) / b.headBob);
    e += m.headLow === null ? 1 : share((b.headLow - m.headLow) / b.headLow);
  }
  return e;
}
