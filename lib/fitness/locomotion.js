// The `locomotion` profile: walk for as long as you are watched, at a
// natural speed. An evaluation lasts a fixed time (its `seconds` setting),
// ends early at the first fall (lib/gait/falls.js), and the goal line is
// only a distance marker: it neither ends the run nor pays for arriving.
// Each step scores uprightness × (alive + speed towards a target), and the
// torso's tilt costs; every term is a mean over the whole time, so a fall
// forfeits the rest of it.
//
// The target speed is a Froude number, v²/(g h) (its `froude` setting, 0.25
// by default), with h the torso's starting height: animals of any size move
// alike at equal Froude numbers, people walk near 0.25 and start to run near
// 0.5 (Alexander 1989), so one setting serves every creature. The speed term
// is a ramp, rewarded linearly up to the target, so that a creature standing
// still always has a gradient towards moving; a bell around the target does
// not give one (docs/fitness.md has what was measured).
//
// The anchors: an alive bonus plus forward speed (MuJoCo's Walker2d and
// Humanoid), progress minus hull angle (BipedalWalker), a target speed, a
// steady head and a fall that ends the run (Wang, Fleet & Hertzmann 2009;
// Geijtenbeek et al. 2013).
import { FALL_HEAD, FALL_TILT, headRidesLow, hasFallen } from '../gait/falls.js';
import { numberIn, withSpec } from '../support/options.js';
import { naturalTime, gravityOf } from '../creature/scale.js';
import { WALK_BARS, quantile, beyondBars as barsMissed } from '../gait/walk-bars.js';
import { findLegs } from '../creature/legs.js';
import { heightAt } from '../terrain/geometry.js';

/** The head counts as fully upright from this share of its starting height (a crouch is not upright). */
export const UPRIGHT_HEAD = 0.85;
/** rad: the torso counts as fully upright within this rotation from its start. */
export const UPRIGHT_TILT = Math.PI / 4;
/** rad: the tilt cost is (tilt / TILT_SCALE)² a step, capped at 1. */
export const TILT_SCALE = FALL_TILT;
/** The speed the ramp rewards is smoothed over this many of the creature's natural times. */
export const SPEED_SMOOTHING = 1;
/**
 * How far a motion's span measures are past a natural walk's bars
 * (lib/gait/walk-bars.js), in [0, 3]: the torso's RMS tilt, the head's bob
 * and its low point (these two not where the head rides low). How fast it
 * moves is the speed term's, and how its feet move is the search's: the
 * profile names no gait.
 * @param {{ tiltRms: number | null, headBob: number | null, headLow: number | null }} m
 * @param {boolean} low  the head rides low
 */
export const beyondBars = (m, low) => barsMissed(m, low, { speed: false });

/**
 * The form term's cost of missing any bar at all, on top of the misses' sum:
 * without it a motion just past one bar costs next to nothing, and the search
 * settles there (docs/fitness.md has what was measured).
 */
export const FORM_STEP = 0.25;
/** The form term's worst: every bar missed by its whole width (beyondBars' 3), plus the step. */
const FORM_WORST = 3 + FORM_STEP;

/**
 * The actuation the profile runs with unless the user sets it: motors that
 * a creature has to balance with, not fling itself by (docs/fitness.md has
 * the strengths and speeds measured). A motor strength of 1 gives each joint
 * a torque of the creature's weight times the driven bone's length; the
 * report's 10 lets a creature throw itself across the goal line.
 */
export const LOCOMOTION_ACTUATION = Object.freeze({
  motorStrength: 1,
  /** rad per natural time √(size/g): for the human preset the servo's own 6 rad/s */
  jointSpeed: 2.4,
});

/** s from the start after which the profile (and the walk verdict) judges the gait: before it, the creature stands up from its drawn pose. */
export const LOCOMOTION_SETTLE = WALK_BARS.settle;

export const LOCOMOTION_DEFAULTS = Object.freeze({
  /** s: how long every evaluation lasts (unless the creature falls first) */
  seconds: 20,
  /** the target speed as a Froude number v²/(g h), h the leg length (the hips' drawn height); or several, asked
   * for in turn over equal shares of the time */
  froude: /** @type {number | number[]} */ (0.25),
});

/** The most speeds one evaluation asks for in turn. */
export const MAX_SPEEDS = 8;

const oneFroude = numberIn(0, 10, { openMin: true });
export const LOCOMOTION_RULES = {
  seconds: withSpec(numberIn(0.5, 3600), { description: 'seconds every evaluation lasts, unless the creature falls first' }),
  // one speed, or several asked for in turn over equal shares of the time
  froude: withSpec((v) => (Array.isArray(v)
    ? (v.length >= 1 && v.length <= MAX_SPEEDS && v.every((x) => oneFroude(x) === null) ? null : `expected 1 to ${MAX_SPEEDS} numbers in (0, 10]`)
    : oneFroude(v)), {
    oneOf: [oneFroude.spec, { type: 'array', minItems: 1, maxItems: MAX_SPEEDS, items: oneFroude.spec }],
    description: "the target speed as a Froude number v²/(g h), h the leg length: the hips' height in the drawn pose, or for a creature without legs the torso's (under locomotion-v1, the torso's starting height); or 1 to 8 of them, asked for in turn over equal shares of the time",
  }),
};

/**
 * The Froude number asked for at each step of an evaluation of n steps: one
 * speed the whole time, or several, each for an equal share of it in turn.
 * @param {number | number[]} froude
 * @param {number} n  steps
 * @returns {(step: number) => number}
 */
export function froudeSchedule(froude, n) {
  if (!Array.isArray(froude)) return () => froude;
  const k = froude.length;
  return (step) => froude[Math.min(k - 1, Math.floor((step * k) / Math.max(1, n)))];
}

const clamp01 = /** @param {number} x */ (x) => (x < 0 ? 0 : x > 1 ? 1 : x);

/**
 * The creature's uprightness after a step, in [0, 1]: 1 with the head at
 * UPRIGHT_HEAD of its starting height or more and the torso within
 * UPRIGHT_TILT, 0 at a fall's bars, linear in between.
 * @param {import('../simulation/probe.js').Measurements} m
 * @param {boolean} low  the head rides on the ground: only the torso counts
 */
export function standing(m, low) {
  const h = low || !(m.headY0 > 0) ? 1 : clamp01((m.headY / m.headY0 - FALL_HEAD) / (UPRIGHT_HEAD - FALL_HEAD));
  const t = clamp01((FALL_TILT - Math.abs(m.tilt)) / (FALL_TILT - UPRIGHT_TILT));
  return h * t;
}

/**
 * The target speed for a creature, m/s: √(froude × g × h).
 * @param {number} froude
 * @param {number} gravity  |g|, m/s² (10 where there is none)
 * @param {number} height   h: the leg length, m (froudeHeight)
 */
export const targetSpeed = (froude, gravity, height) => Math.sqrt(froude * gravity * Math.max(height, 0));

/**
 * The h of a creature's Froude number, m: its leg length (the hips' height
 * above the legs' lowest point in the drawn pose), or for a creature without
 * legs the torso's drawn height above the ground under it.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('../terrain/index.js').Terrain | null} [terrain]
 */
export function froudeHeight(model, terrain = null) {
  const legs = findLegs(model);
  if (legs.legs.length) return legs.hipHeight;
  const t = model.bones[0];
  return t.y - (terrain?.surface ? heightAt(terrain.surface, t.x) : 0);
}

/** @type {import('./index.js').FitnessProfile<'locomotion', typeof LOCOMOTION_DEFAULTS>} */
export const locomotionProfile = Object.freeze({
  name: 'locomotion',
  label: 'locomotion at a target speed',
  description: 'walk upright for a fixed time at a target speed (a Froude number); a fall ends the evaluation',
  terms: Object.freeze(['total', 'alive', 'speed', 'tilt', 'form', 'effort', 'head']),
  weights: Object.freeze({ alive: 20000, speed: 100000, tilt: 20000, form: 50000, effort: 50000, head: 50000 }),
  descriptions: Object.freeze({
    alive: 'uprightness summed over the steps, over the whole time\'s steps: 1 for a creature that stands fully upright (head at 85% of its height or more, torso within 45°) the whole time',
    speed: 'uprightness × the torso\'s forward speed (smoothed over a natural time) over the target speed, capped at ±1, summed over the steps, over the whole time\'s steps: 1 at the target speed the whole time',
    tilt: 'minus the mean over the whole time of (torso rotation from its start / 60°)², each step\'s capped at 1',
    form: 'minus how far the motion after its first 2 s misses a natural walk\'s bars (RMS tilt, head bob, head low point): each miss as a share of its bar, capped at 1, summed, plus 0.25 when any is missed; 0 when all are cleared',
    effort: 'minus the mean over the steps taken of the mean over joints of (motor torque / (weight × the driven bone\'s length))²',
    head: 'minus the mean over the steps taken of (the head\'s vertical acceleration / g)², each step\'s capped at 1: a steady head (Wang, Fleet & Hertzmann 2009)',
  }),
  needs: Object.freeze({ torso: true, effort: true }),
  /** Its elites get a walk verdict (lib/gait/walk.js) on their replay of the whole time. */
  judgesWalk: true,
  /** The walk judged is its own replay, the whole evaluation. */
  judgesOwnReplay: true,
  /** Its elites' first seconds are the stand-up from the drawn pose, the same in every elite of a run. */
  settle: LOCOMOTION_SETTLE,
  goalIsMarker: true,
  settings: Object.freeze({ key: 'locomotion', defaults: LOCOMOTION_DEFAULTS, rules: LOCOMOTION_RULES }),
  /** The evaluations a run gets unless it sets a budget or a generation count: what bench:locomotion measures. */
  budget: 6000,
  /** What the profile sets in a run's config unless the user gives it. */
  derive: (settings, config) => ({ maxSteps: Math.max(1, Math.round(settings.seconds / config.timeStep)), ...LOCOMOTION_ACTUATION }),
  createScorer(model, w, run) {
    const settings = { ...LOCOMOTION_DEFAULTS, ...run.settings };
    const g = gravityOf(model);
    const h = froudeHeight(model, run.terrain);
    const { timeStep, maxSteps: n } = run;
    // With several speeds, the one asked for at each step, and going faster than asked costs as going
    // slower does (a tent, not a ramp): else one fast gait would earn every share of the time.
    const several = Array.isArray(settings.froude) && settings.froude.length > 1;
    const schedule = froudeSchedule(settings.froude, n);
    const speedAt = /** @param {number} step */ (step) => targetSpeed(schedule(step), g, h);
    let target = speedAt(0);
    // the torso's forward speed, smoothed exponentially over ~ a natural time
    const alpha = Math.min(1, timeStep / (SPEED_SMOOTHING * naturalTime(model)));
    let started = false;
    let low = false;
    let lastX = 0;
    let v = 0;
    let alive = 0, speed = 0, tilt = 0;
    // the head's vertical acceleration, from its last three heights
    let y1 = NaN, y2 = NaN, head = 0;
    const accel = 1 / (timeStep * timeStep * g);
    // the walk verdict's measures (lib/gait/walk.js) over the span after its settling time
    const settle = Math.round(WALK_BARS.settle / timeStep);
    const heights = new Float64Array(Math.max(0, n - settle + 1));
    let span = 0;
    let tiltSquares = 0;
    let headY0 = 0;
    return {
      targetSpeed: several ? speedAt : target,
      observe(m) {
        if (!started) {
          // from the engine's own starting pose, as the walk verdict reads it
          started = true;
          low = headRidesLow(m.headY0, model.head.radius);
          lastX = m.torsoX0;
          headY0 = m.headY0;
        }
        if (m.step >= settle && span < heights.length) {
          heights[span] = m.headY;
          tiltSquares += m.tilt * m.tilt;
          span += 1;
        }
        v += alpha * ((m.torsoX - lastX) / timeStep - v);
        lastX = m.torsoX;
        if (several) target = speedAt(m.step - 1);
        const u = standing(m, low);
        const r = target > 0 ? v / target : 0;
        alive += u;
        speed += u * (r > 1 ? (several ? Math.max(-1, 2 - r) : 1) : r < -1 ? -1 : r);
        const q = m.tilt / TILT_SCALE;
        tilt += q * q > 1 ? 1 : q * q;
        if (y2 === y2) { const a = (m.headY - 2 * y1 + y2) * accel; head += a * a > 1 ? 1 : a * a; }
        y2 = y1; y1 = m.headY;
        return hasFallen(m, low);
      },
      finish(m) {
        const e = span < 2 ? 3 : beyondBars(spanMeasures(heights.subarray(0, span), tiltSquares, { headY0 }), low);
        const form = e > 0 ? FORM_STEP + e : 0;
        const out = { total: 0, alive: 0 + (w.alive * alive) / n, speed: 0 + (w.speed * speed) / n, tilt: 0 - (w.tilt * tilt) / n, form: 0 - w.form * form,
          effort: 0 - (w.effort * m.effort) / Math.max(1, m.step), head: 0 - (w.head * head) / Math.max(1, m.step) };
        out.total = out.alive + out.speed + out.tilt + out.form + out.effort + out.head;
        return out;
      },
    };
  },
  failed(w) {
    const out = { total: 0, alive: 0, speed: 0 - w.speed, tilt: 0 - w.tilt, form: 0 - w.form * FORM_WORST, effort: 0 - w.effort, head: 0 - w.head };
    out.total = out.speed + out.tilt + out.form + out.effort + out.head;
    return out;
  },
  goalLevel: (w) => w.alive + w.speed,
});

/**
 * The walk verdict's span measures from what the scorer kept, computed as
 * lib/gait/walk.js computes them from a trajectory.
 * @param {Float64Array} heights  the head's height each step of the span (sorted here, in place)
 * @param {number} tiltSquares  the sum of the torso's squared tilt over the span, rad²
 * @param {{ headY0: number }} start  the head's height at the start, m
 */
function spanMeasures(heights, tiltSquares, { headY0 }) {
  heights.sort();
  return {
    tiltRms: (Math.sqrt(tiltSquares / heights.length) * 180) / Math.PI,
    headBob: headY0 > 0 ? (quantile(heights, 0.95) - quantile(heights, 0.05)) / headY0 : null,
    headLow: headY0 > 0 ? quantile(heights, 0.05) / headY0 : null,
  };
}
