// Gait metrics: how a creature moved, as numbers that tell a walk from a
// tumble. They are computed from a per-step record of one evaluation (what
// the simulation measured after every step), so they are pure functions of
// that record and are tested on hand-made records whose answers are known.
// Definitions (also in docs/how-it-works.md, with the formulas):
//   upright          share of steps whose head centre is at least 60% of its starting height
//   maxTilt          largest rotation of the torso from its starting angle, unwrapped, degrees
//   speed            head progress per simulated second, m/s
//   stepsToGoal      the step at which the head crossed the goal line, or null
//   costOfTransport  Σ|τ ω| dt over the motors / (m g d): work per weight and distance
//   dutyFactors      per bone that touches the ground: the share of steps it touches it
//   period           the dominant period of the joint angles, s, or null when not periodic

/** A head at least this share of its starting height counts as upright. */
export const UPRIGHT_HEIGHT = 0.6;

/** Joint motion is judged periodic from this time on (s): the start is transient. */
export const SETTLING_TIME = 1;

/** Autocorrelation the period's lag must reach to count as a period. */
export const PERIODIC_CORRELATION = 0.5;

/**
 * @typedef {object} GaitRecord  one evaluation, measured after every step
 * @property {number} timeStep   s
 * @property {number} steps      physics steps taken, N
 * @property {string[]} bones    bone ids, in body order
 * @property {number} joints     number of driven joints
 * @property {number} goal       goal distance, m
 * @property {number} mass       the creature's total mass, kg
 * @property {number} gravity    |g|, m/s²
 * @property {Float64Array} headX       N + 1: the head's x at the start and after each step
 * @property {Float64Array} headY       N + 1: the head's y
 * @property {Float64Array} torsoAngle  N + 1: the torso's angle, rad (wrapped as the engine reports it)
 * @property {Uint8Array} contacts      N × bones: 1 where a bone touched the ground after a step
 * @property {Float64Array} jointAngles N × joints: each joint's angle after a step, rad
 * @property {number} work       J: Σ over steps and joints of |motor torque × joint speed| × dt
 */

/**
 * @typedef {object} GaitMetrics
 * @property {number} upright       share of steps, in [0, 1]
 * @property {number} maxTilt       degrees, >= 0 (a cartwheel is 360)
 * @property {number} speed         m/s of head progress
 * @property {number | null} stepsToGoal
 * @property {number | null} costOfTransport  dimensionless; null without progress or gravity
 * @property {Record<string, number>} dutyFactors  bone id → share of steps in contact (bones that touched)
 * @property {number | null} period  s; null when the motion is not periodic
 */

/**
 * @param {GaitRecord} r
 * @returns {GaitMetrics}
 */
export function gaitMetrics(r) {
  return {
    upright: upright(r),
    maxTilt: maxTilt(r.torsoAngle),
    speed: speed(r),
    stepsToGoal: stepsToGoal(r),
    costOfTransport: costOfTransport(r),
    dutyFactors: dutyFactors(r),
    period: period(r.jointAngles, r.joints, r.timeStep),
  };
}

/** @param {GaitRecord} r */
export function upright(r) {
  if (r.steps === 0) return 1;
  const floor = UPRIGHT_HEIGHT * r.headY[0];
  let n = 0;
  for (let k = 1; k <= r.steps; k++) if (r.headY[k] >= floor) n += 1;
  return n / r.steps;
}

/**
 * The largest |θ(t) − θ(0)| in degrees, where θ is unwrapped: each step's
 * change is taken in (−π, π], so two turns read 720°, not 0°.
 * @param {ArrayLike<number>} angles
 */
export function maxTilt(angles) {
  let total = 0;
  let worst = 0;
  for (let k = 1; k < angles.length; k++) {
    total += wrap(angles[k] - angles[k - 1]);
    if (Math.abs(total) > worst) worst = Math.abs(total);
  }
  return (worst * 180) / Math.PI;
}

/** An angle difference in (−π, π]. @param {number} d */
function wrap(d) {
  const t = d % (2 * Math.PI);
  if (t > Math.PI) return t - 2 * Math.PI;
  if (t <= -Math.PI) return t + 2 * Math.PI;
  return t;
}

/** @param {GaitRecord} r */
export function speed(r) {
  if (r.steps === 0) return 0;
  return (r.headX[r.steps] - r.headX[0]) / (r.steps * r.timeStep);
}

/** @param {GaitRecord} r */
export function stepsToGoal(r) {
  for (let k = 1; k <= r.steps; k++) if (r.headX[k] - r.headX[0] >= r.goal) return k;
  return null;
}

/** @param {GaitRecord} r */
export function costOfTransport(r) {
  const d = r.headX[r.steps] - r.headX[0];
  if (!(d > 0) || !(r.gravity > 0) || !(r.mass > 0)) return null;
  return r.work / (r.mass * r.gravity * d);
}

/** @param {GaitRecord} r */
export function dutyFactors(r) {
  /** @type {Record<string, number>} */
  const out = {};
  if (r.steps === 0) return out;
  const n = r.bones.length;
  for (let b = 0; b < n; b++) {
    let touching = 0;
    for (let k = 0; k < r.steps; k++) touching += r.contacts[k * n + b];
    if (touching > 0) out[r.bones[b]] = touching / r.steps;
  }
  return out;
}

/**
 * The dominant period of a multi-joint signal, by autocorrelation: after
 * the settling time, each joint's angle minus its mean; the normalised
 * autocorrelation summed over joints; the period is the lag of its highest
 * peak after its first dip below zero, if that peak reaches
 * PERIODIC_CORRELATION. Autocorrelation needs no assumption about the wave's
 * shape (the report's controller makes square-ish waves), only that the
 * motion repeats; at least two periods must fit in what is left of the run.
 * @param {ArrayLike<number>} angles  steps × joints
 * @param {number} joints
 * @param {number} timeStep
 * @returns {number | null} seconds
 */
export function period(angles, joints, timeStep) {
  if (joints === 0) return null;
  const total = angles.length / joints;
  const start = Math.min(total, Math.round(SETTLING_TIME / timeStep));
  const n = total - start;
  if (n < 8) return null;
  const centred = [];
  for (let j = 0; j < joints; j++) {
    const s = new Float64Array(n);
    let mean = 0;
    for (let k = 0; k < n; k++) { s[k] = angles[(start + k) * joints + j]; mean += s[k]; }
    mean /= n;
    let energy = 0;
    for (let k = 0; k < n; k++) { s[k] -= mean; energy += s[k] * s[k]; }
    if (energy > 1e-12 * n) centred.push(s);
  }
  if (centred.length === 0) return null; // nothing moves
  const maxLag = Math.floor(n / 2);
  const corr = new Float64Array(maxLag + 1);
  for (const s of centred) {
    let zero = 0;
    for (let k = 0; k < n; k++) zero += s[k] * s[k];
    for (let lag = 0; lag <= maxLag; lag++) {
      let c = 0;
      for (let k = 0; k + lag < n; k++) c += s[k] * s[k + lag];
      // unbiased: divide by the overlap, so long lags are not penalised
      corr[lag] += (c / (n - lag)) / (zero / n) / centred.length;
    }
  }
  let dip = 1;
  while (dip <= maxLag && corr[dip] > 0) dip += 1;
  let best = -1;
  for (let lag = dip; lag <= maxLag; lag++) if (best < 0 || corr[lag] > corr[best]) best = lag;
  if (best < 0 || corr[best] < PERIODIC_CORRELATION) return null;
  // A multiple of the period can score as high as the period itself: take
  // the first peak after the dip that comes within 10% of the best.
  for (let lag = dip + 1; lag < best; lag++) {
    if (corr[lag] >= corr[lag - 1] && corr[lag] >= corr[lag + 1] && corr[lag] >= 0.9 * corr[best]) return lag * timeStep;
  }
  return best * timeStep;
}
