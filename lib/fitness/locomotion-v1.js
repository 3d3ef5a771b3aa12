// The `locomotion-v1` profile: the locomotion profile as it was before the
// feet were measured, kept unchanged so that every elite and run it wrote
// replays and resumes to the bit (their files are read with it: lib/run/
// versions.js). Its target speed's Froude number takes h as the torso's
// starting height, it has no effort term, and it scores against the walk
// bars of that time (below, frozen). Everything else: lib/fitness/locomotion.js.
// Its registry entry and scorer repeat much of locomotion.js's on purpose, not
// imported: a change made there for new runs must never reach the files this replays.
//
// What follows is that profile's own description: walk for as long as you are watched, at a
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
import { numberIn } from '../support/options.js';
import { naturalTime, gravityOf } from '../creature/scale.js';
import { quantile, beyondBars } from '../gait/walk-bars.js';

/** The walk bars this profile scored against, frozen with it. */
const WALK_BARS = Object.freeze({ settle: 2, froudeMax: 0.6, tiltRms: 15, headBob: 0.25, headLow: 0.75 });



const UPRIGHT_HEAD = 0.85;
const UPRIGHT_TILT = Math.PI / 4;
const TILT_SCALE = FALL_TILT;
const SPEED_SMOOTHING = 1;
/**
 * The form term's cost of missing any bar at all, on top of the misses' sum:
 * without it a motion just past one bar costs next to nothing, and the search
 * settles there (docs/fitness.md has what was measured).
 */
const FORM_STEP = 0.25;
/** The form term's worst: every bar missed by its whole width (beyondBars' 4), plus the step. */
const FORM_WORST = 4 + FORM_STEP;

/**
 * The actuation the profile runs with unless the user sets it: motors that
 * a creature has to balance with, not fling itself by (docs/fitness.md has
 * the strengths and speeds measured). A motor strength of 1 gives each joint
 * a torque of the creature's weight times the driven bone's length; the
 * report's 10 lets a creature throw itself across the goal line.
 */
const LOCOMOTION_ACTUATION = Object.freeze({
  motorStrength: 1,
  /** rad per natural time √(size/g): for the human preset the servo's own 6 rad/s */
  jointSpeed: 2.4,
});

const LOCOMOTION_DEFAULTS = Object.freeze({
  /** s: how long every evaluation lasts (unless the creature falls first) */
  seconds: 20,
  /** the target speed as a Froude number v²/(g h), h the torso's starting height */
  froude: 0.25,
});

const LOCOMOTION_RULES = {
  seconds: numberIn(0.5, 3600),
  froude: numberIn(0, 10, { openMin: true }),
};

const clamp01 = /** @param {number} x */ (x) => (x < 0 ? 0 : x > 1 ? 1 : x);

/**
 * The creature's uprightness after a step, in [0, 1]: 1 with the head at
 * UPRIGHT_HEAD of its starting height or more and the torso within
 * UPRIGHT_TILT, 0 at a fall's bars, linear in between.
 * @param {import('../simulation/probe.js').Measurements} m
 * @param {boolean} low  the head rides on the ground: only the torso counts
 */
function standing(m, low) {
  const h = low || !(m.headY0 > 0) ? 1 : clamp01((m.headY / m.headY0 - FALL_HEAD) / (UPRIGHT_HEAD - FALL_HEAD));
  const t = clamp01((FALL_TILT - Math.abs(m.tilt)) / (FALL_TILT - UPRIGHT_TILT));
  return h * t;
}

/**
 * The target speed for a creature, m/s: √(froude × g × h).
 * @param {number} froude
 * @param {number} gravity  |g|, m/s² (10 where there is none)
 * @param {number} height   the torso's starting height above the ground, m
 */
const targetSpeed = (froude, gravity, height) => Math.sqrt(froude * gravity * Math.max(height, 0));

/** @type {import('./index.js').FitnessProfile} */
export const locomotionV1Profile = Object.freeze({
  name: 'locomotion-v1',
  label: 'locomotion, as first measured',
  description: "the locomotion profile before the feet were measured (h the torso's height, no effort): what elites written by skelevo 0.1 replay with",
  terms: Object.freeze(['total', 'alive', 'speed', 'tilt', 'form']),
  weights: Object.freeze({ alive: 20000, speed: 100000, tilt: 20000, form: 50000 }),
  descriptions: Object.freeze({
    alive: 'uprightness summed over the steps, over the whole time\'s steps: 1 for a creature that stands fully upright (head at 85% of its height or more, torso within 45°) the whole time',
    speed: 'uprightness × the torso\'s forward speed (smoothed over a natural time) over the target speed, capped at ±1, summed over the steps, over the whole time\'s steps: 1 at the target speed the whole time',
    tilt: 'minus the mean over the whole time of (torso rotation from its start / 60°)², each step\'s capped at 1',
    form: 'minus how far the motion after its first 2 s misses a natural walk\'s bars (RMS tilt, fastest Froude number, head bob, head low point): each miss as a share of its bar, capped at 1, summed, plus 0.25 when any is missed; 0 when all are cleared',
  }),
  needs: Object.freeze({ torso: true }),
  // Neither judgesOwnReplay nor settle: its elites' walk verdicts were recorded watching them
  // for the default seconds with the goal out of reach, and their films start at 0 s.
  judgesWalk: true,
  goalIsMarker: true,
  /** legacy: a run may not name it, only the files that recorded it */
  legacy: true,
  settings: Object.freeze({ key: 'locomotion', defaults: LOCOMOTION_DEFAULTS, rules: LOCOMOTION_RULES }),
  /** The evaluations a run gets unless it sets a budget or a generation count: what bench:locomotion measures. */
  budget: 6000,
  /** What the profile sets in a run's config unless the user gives it. */
  derive: (settings, config) => ({ maxSteps: Math.max(1, Math.round(settings.seconds / config.timeStep)), ...LOCOMOTION_ACTUATION }),
  createScorer(model, w, run) {
    const settings = { ...LOCOMOTION_DEFAULTS, ...run.settings };
    const g = gravityOf(model);
    const { timeStep, maxSteps: n } = run;
    // the torso's forward speed, smoothed exponentially over ~ a natural time
    const alpha = Math.min(1, timeStep / (SPEED_SMOOTHING * naturalTime(model)));
    let started = false;
    let low = false;
    let target = 0;
    let lastX = 0;
    let v = 0;
    let alive = 0, speed = 0, tilt = 0;
    // the walk verdict's measures (lib/gait/walk.js) over the span after its settling time
    const settle = Math.round(WALK_BARS.settle / timeStep);
    const heights = new Float64Array(Math.max(0, n - settle + 1));
    let span = 0;
    let tiltSquares = 0;
    let headY0 = 0, torsoY0 = 0;
    let spanX0 = 0, spanX1 = 0;
    return {
      observe(m) {
        if (!started) {
          // from the engine's own starting pose, as the walk verdict reads it
          started = true;
          low = headRidesLow(m.headY0, model.head.radius);
          target = targetSpeed(settings.froude, g, m.torsoY0);
          lastX = m.torsoX0;
          headY0 = m.headY0;
          torsoY0 = m.torsoY0;
        }
        if (m.step >= settle && span < heights.length) {
          if (span === 0) spanX0 = m.torsoX;
          spanX1 = m.torsoX;
          heights[span] = m.headY;
          tiltSquares += m.tilt * m.tilt;
          span += 1;
        }
        v += alpha * ((m.torsoX - lastX) / timeStep - v);
        lastX = m.torsoX;
        const u = standing(m, low);
        const r = target > 0 ? v / target : 0;
        alive += u;
        speed += u * (r > 1 ? 1 : r < -1 ? -1 : r);
        const q = m.tilt / TILT_SCALE;
        tilt += q * q > 1 ? 1 : q * q;
        return hasFallen(m, low);
      },
      finish() {
        const e = span < 2 ? 4 : beyondBars(spanMeasures(heights.subarray(0, span), tiltSquares, (spanX1 - spanX0) / ((span - 1) * timeStep), { g, headY0, torsoY0 }), low, { bars: WALK_BARS });
        const form = e > 0 ? FORM_STEP + e : 0;
        const out = { total: 0, alive: 0 + (w.alive * alive) / n, speed: 0 + (w.speed * speed) / n, tilt: 0 - (w.tilt * tilt) / n, form: 0 - w.form * form };
        out.total = out.alive + out.speed + out.tilt + out.form;
        return out;
      },
    };
  },
  failed(w) {
    const out = { total: 0, alive: 0, speed: 0 - w.speed, tilt: 0 - w.tilt, form: 0 - w.form * FORM_WORST };
    out.total = out.speed + out.tilt + out.form;
    return out;
  },
  goalLevel: (w) => w.alive + w.speed,
});

/**
 * The walk verdict's span measures from what the scorer kept, computed as
 * lib/gait/walk.js computes them from a trajectory.
 * @param {Float64Array} heights  the head's height each step of the span (sorted here, in place)
 * @param {number} tiltSquares  the sum of the torso's squared tilt over the span, rad²
 * @param {number} v  the torso's mean forward speed over the span, m/s
 * @param {{ g: number, headY0: number, torsoY0: number }} start  gravity and the start's heights, m
 */
function spanMeasures(heights, tiltSquares, v, { g, headY0, torsoY0 }) {
  heights.sort();
  return {
    froude: torsoY0 > 0 ? (Math.sign(v) * v * v) / (g * torsoY0) : null,
    tiltRms: (Math.sqrt(tiltSquares / heights.length) * 180) / Math.PI,
    headBob: headY0 > 0 ? (quantile(heights, 0.95) - quantile(heights, 0.05)) / headY0 : null,
    headLow: headY0 > 0 ? quantile(heights, 0.05) / headY0 : null,
  };
}
