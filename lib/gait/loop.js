// Gait loops: the part of a recorded motion that repeats, cut so that its
// last pose leads straight back into its first. Pure functions of a
// trajectory (recorded every step), no engine and no canvas.
//
// Method. The controller drives every joint with its own periodic signal, so
// a steady gait shows up first in the joint angles: their period is found by
// autocorrelation after the settling time (gait.js `period`, the gait
// metrics' own definition). A period of the joints is not yet a loop: a
// creature that tumbles moves its joints periodically too. So the cut is
// chosen on the whole body's pose: among all starts after the settling time
// and all lengths within ±15% of 1, 2, … cycles, the one whose end pose is
// nearest its start pose, with the pose taken relative to the torso's
// horizontal progress (every bone end and the head centre, in metres),
// over the three frame pairs around the seam, so that the motion through it
// matches as well as the pose. A
// tumble, a fall or a lurch finds no such cut, and is refused with the best
// seam error it found.
import { SETTLING_TIME } from './metrics.js';
import { NoGaitCycleError, ConfigError } from '../support/errors.js';
import { refuseUnknown } from '../support/options.js';
import { cos, sin } from '../math/index.js';

/**
 * @typedef {object} LoopOptions
 * @property {number} tolerance   largest seam error accepted, as a share of the creature's size (0.05)
 * @property {number} maxCycles   most gait cycles in one loop (4)
 * @property {number} settlingTime  s of motion ignored at the start (gait.js SETTLING_TIME, 1 s)
 */

/** @type {Readonly<LoopOptions>} */
export const LOOP_DEFAULTS = Object.freeze({ tolerance: 0.05, maxCycles: 4, settlingTime: SETTLING_TIME });

/**
 * How long one pass of a loop plays, in whole centiseconds: its recorded
 * length (steps × time step, rarely a round number: 43 steps are 0.7167 s)
 * rounded to the nearest 0.01 s, at least 0.01 s. Every output plays the
 * loop in this time (the GIF, whose delays are centiseconds; the sprite
 * atlas's millisecond durations; the Spine and keyframe files' key times;
 * the CLI's report), so that all of them state the same length exactly. The
 * motion is slowed or sped by at most half a centisecond over the pass.
 * @param {{ duration: number }} loop
 * @returns {number} centiseconds
 */
export function loopCentiseconds(loop) {
  return Math.max(1, Math.round(loop.duration * 100 + 1e-9));
}

/**
 * The same in seconds.
 * @param {{ duration: number }} loop
 */
export const loopPlaySeconds = (loop) => loopCentiseconds(loop) / 100;

/** Cycle lengths are searched within this share of k periods. */
const LENGTH_SLACK = 0.15;

/**
 * @typedef {object} GaitLoop  a cut of a trajectory that loops
 * @property {number} startFrame   first recorded frame of the loop
 * @property {number} length       frames in one pass; frame startFrame + length is the pose the loop returns to
 * @property {number} cycles       gait cycles in it
 * @property {number} period       s, the pose's period (YIN's difference function)
 * @property {number} periodicity  YIN's normalised difference at that period: 0 an exact repeat, up to PERIODIC_DIFFERENCE
 * @property {number} duration     s, one pass of the loop
 * @property {number} seamError    m, the pose error at the seam: RMS distance of the bone ends and head between
 *   the first pose and the one after the last
 * @property {number} seamWindowError  m, the same over the three frame pairs around the seam (the pose and its
 *   motion through the seam): what the cut minimises and the tolerance judges
 * @property {number} relativeSeamError  seamWindowError over the creature's size
 * @property {number} size         m, the creature's size (the larger side of its box in the first pose)
 * @property {number} progress     m the torso moves forward in one pass
 * @property {number} cameraStart  world x of the camera at the loop's first frame
 * @property {number} speed        m/s of the camera (the torso's mean progress)
 */

/**
 * Each joint's angle (child minus parent, rad, unwrapped step to step) at
 * every recorded frame: frames × joints.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 */
export function jointAnglesOf(t) {
  const n = t.bodies.length;
  const joints = [];
  for (let b = 0; b < n; b++) if (t.bodies[b].kind === 'box' && t.bodies[b].parent >= 0) joints.push(b);
  const out = new Float64Array(t.frameCount * joints.length);
  for (let f = 0; f < t.frameCount; f++) {
    for (let j = 0; j < joints.length; j++) {
      const b = joints[j];
      let a = t.poses[(f * n + b) * 3 + 2] - t.poses[(f * n + t.bodies[b].parent) * 3 + 2];
      if (f > 0) {
        const prev = out[(f - 1) * joints.length + j];
        a -= 2 * Math.PI * Math.round((a - prev) / (2 * Math.PI));
      }
      out[f * joints.length + j] = a;
    }
  }
  return { angles: out, joints: joints.length };
}

/**
 * The pose points of every frame: both ends of each bone and the head's
 * centre, x relative to the torso's centre: frames × points × 2.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 */
function posePoints(t) {
  const n = t.bodies.length;
  const perFrame = t.bodies.reduce((k, b) => k + (b.kind === 'box' ? 2 : 1), 0);
  const out = new Float64Array(t.frameCount * perFrame * 2);
  for (let f = 0; f < t.frameCount; f++) {
    const base = f * n * 3;
    const ref = t.poses[base];
    let k = (f * perFrame) * 2;
    for (let b = 0; b < n; b++) {
      const x = t.poses[base + b * 3] - ref;
      const y = t.poses[base + b * 3 + 1];
      const body = t.bodies[b];
      if (body.kind === 'box') {
        const a = t.poses[base + b * 3 + 2];
        const dx = cos(a) * body.halfLength;
        const dy = sin(a) * body.halfLength;
        out[k++] = x - dx; out[k++] = y - dy;
        out[k++] = x + dx; out[k++] = y + dy;
      } else {
        out[k++] = x; out[k++] = y;
      }
    }
  }
  return { points: out, perFrame };
}

/** The creature's size in its first recorded pose: the larger side of its box, m. @param {import('../simulation/trajectory.js').Trajectory} t */
export function trajectorySize(t) {
  const { points, perFrame } = posePoints({ ...t, frameCount: 1 });
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let p = 0; p < perFrame; p++) {
    x0 = Math.min(x0, points[2 * p]); x1 = Math.max(x1, points[2 * p]);
    y0 = Math.min(y0, points[2 * p + 1]); y1 = Math.max(y1, points[2 * p + 1]);
  }
  return Math.max(x1 - x0, y1 - y0);
}

/**
 * RMS distance between the pose points of frames a and b, m.
 * @param {{ points: Float64Array, perFrame: number }} pp
 * @param {number} a
 * @param {number} b
 */
function poseDistance({ points, perFrame }, a, b) {
  let s = 0;
  const ia = a * perFrame * 2;
  const ib = b * perFrame * 2;
  for (let k = 0; k < perFrame * 2; k++) { const d = points[ia + k] - points[ib + k]; s += d * d; }
  return Math.sqrt(s / perFrame);
}

/**
 * The pose error between two recorded frames of a trajectory, m (what the
 * loop calls its seam error).
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {number} a
 * @param {number} b
 */
export function poseError(t, a, b) {
  return poseDistance(posePoints(t), a, b);
}

/** @param {LoopOptions} o */
function checkOptions(o) {
  refuseUnknown(o, Object.keys(LOOP_DEFAULTS));
  if (!(o.tolerance > 0 && o.tolerance <= 1)) throw new ConfigError(`expected a share of the creature's size in (0, 1], found ${o.tolerance}`, { path: 'tolerance' });
  if (!Number.isInteger(o.maxCycles) || o.maxCycles < 1 || o.maxCycles > 100) throw new ConfigError(`expected an integer in [1, 100], found ${o.maxCycles}`, { path: 'maxCycles' });
  if (!(o.settlingTime >= 0 && o.settlingTime <= 3600)) throw new ConfigError(`expected seconds in [0, 3600], found ${o.settlingTime}`, { path: 'settlingTime' });
}

/**
 * The steady motion's period in frames, by YIN's cumulative-mean-normalised
 * difference function (de Cheveigné & Kawahara 2002) over the pose points:
 * d(L) is the mean squared pose distance between frames L apart,
 * d'(L) = d(L) / mean(d(1..L)); the period is the first local minimum of d'
 * below YIN_THRESHOLD, else the lowest one below PERIODIC_DIFFERENCE.
 * @param {{ points: Float64Array, perFrame: number }} pp
 * @param {number} from
 * @param {number} to
 * @returns {{ frames: number, score: number } | null}  score: d' at the period (0: an exact repeat)
 */
function posePeriod(pp, from, to) {
  const n = to - from;
  const maxLag = Math.floor(n / 2);
  if (maxLag < 4) return null;
  const dims = pp.perFrame * 2;
  const d = new Float64Array(maxLag + 1);
  for (let lag = 1; lag <= maxLag; lag++) {
    let s = 0;
    for (let f = from; f + lag < to; f++) {
      const a = f * dims, b = (f + lag) * dims;
      for (let k = 0; k < dims; k++) { const x = pp.points[a + k] - pp.points[b + k]; s += x * x; }
    }
    d[lag] = s / (n - lag);
  }
  const norm = new Float64Array(maxLag + 1);
  norm[0] = 1;
  let sum = 0;
  for (let lag = 1; lag <= maxLag; lag++) { sum += d[lag]; norm[lag] = sum > 0 ? (d[lag] * lag) / sum : 1; }
  let best = null;
  for (let lag = 2; lag < maxLag; lag++) {
    if (!(norm[lag] <= norm[lag - 1] && norm[lag] <= norm[lag + 1])) continue;
    if (norm[lag] < YIN_THRESHOLD) return { frames: lag, score: norm[lag] };
    if (!best || norm[lag] < best.score) best = { frames: lag, score: norm[lag] };
  }
  return best && best.score < PERIODIC_DIFFERENCE ? best : null;
}

/** YIN's threshold: the first dip of d' below it is the period. */
export const YIN_THRESHOLD = 0.2;
/** A motion whose lowest dip of d' stays above this has no period. */
export const PERIODIC_DIFFERENCE = 0.5;

/**
 * Finds a seamless gait loop in a trajectory recorded every step, or throws
 * NoGaitCycleError saying why there is none.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {Partial<LoopOptions>} [options]
 * @returns {GaitLoop}
 */
export function findGaitLoop(t, options = {}) {
  const o = { ...LOOP_DEFAULTS, ...options };
  checkOptions(o);
  if (t.every !== 1) throw new ConfigError(`expected a trajectory recorded every step, found every ${t.every}`, { path: 'trajectory.every' });
  const settle = Math.min(t.frameCount, Math.round(o.settlingTime / t.timeStep));
  const seconds = (t.frameCount - 1) * t.timeStep;
  const pp = posePoints(t);
  const found = posePeriod(pp, settle, t.frameCount);
  if (!found) {
    throw new NoGaitCycleError(`no gait cycle: the pose does not repeat in the ${Math.max(0, seconds - o.settlingTime).toFixed(2)} s after the first ${o.settlingTime} s `
      + `(the replay lasts ${seconds.toFixed(2)} s; a fall or a tumble?)`);
  }
  const p = found.frames * t.timeStep;
  const size = trajectorySize(t);
  let best = null;
  for (let k = 1; k <= o.maxCycles; k++) {
    const lo = Math.max(2, Math.floor(k * found.frames * (1 - LENGTH_SLACK)));
    const hi = Math.ceil(k * found.frames * (1 + LENGTH_SLACK));
    if (settle + lo >= t.frameCount) break;
    for (let length = lo; length <= hi; length++) {
      for (let s = Math.max(1, settle); s + length + 1 < t.frameCount; s++) {
        // The seam joins frame s + length − 1 to frame s: the poses either
        // side of it must match, and so must the motion through it (a pose
        // passed on the way back matches too, moving the wrong way).
        const e = Math.hypot(poseDistance(pp, s - 1, s + length - 1), poseDistance(pp, s, s + length), poseDistance(pp, s + 1, s + length + 1)) / Math.sqrt(3);
        // strictly better only: ties keep the fewest cycles and the earliest start
        if (!best || e < best.error) best = { error: e, start: s, length, cycles: k };
      }
    }
  }
  if (!best) {
    throw new NoGaitCycleError(`no gait cycle: the pose's period is ${p.toFixed(3)} s, longer than what is left of the replay after the first ${o.settlingTime} s`);
  }
  const relative = best.error / size;
  if (relative > o.tolerance) {
    throw new NoGaitCycleError(`no gait cycle: the pose comes back every ${p.toFixed(3)} s or so, but no cut of up to ${o.maxCycles} cycles ends in the pose it starts from `
      + `(best seam error ${best.error.toFixed(3)} m = ${(relative * 100).toFixed(1)}% of the creature's size, tolerance ${(o.tolerance * 100).toFixed(1)}%)`);
  }
  const n = t.bodies.length;
  const torsoX = (/** @type {number} */ f) => t.poses[f * n * 3];
  const progress = torsoX(best.start + best.length) - torsoX(best.start);
  const speed = progress / (best.length * t.timeStep);
  // The camera moves at the torso's mean speed, placed so that the torso's
  // mean offset from it over the loop is zero: the creature walks in place.
  let offset = 0;
  for (let i = 0; i < best.length; i++) offset += torsoX(best.start + i) - (torsoX(best.start) + (progress * i) / best.length);
  return {
    startFrame: best.start, length: best.length, cycles: best.cycles, period: p, periodicity: found.score, duration: best.length * t.timeStep,
    seamError: poseDistance(pp, best.start, best.start + best.length), seamWindowError: best.error, relativeSeamError: relative, size, progress,
    cameraStart: torsoX(best.start) + offset / best.length, speed,
  };
}
