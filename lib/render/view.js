// From a recorded trajectory to what each output frame shows: which recorded
// pose, where the camera is, and the numbers of the overlay. No drawing and
// no engine here; the camera is computed frame by frame so that frames can
// be streamed.
import { heightAt } from '../terrain/geometry.js';
import { loopPlaySeconds } from '../gait/loop.js';
import { cos, exp, sin } from '../math/index.js';

/**
 * @typedef {object} FramePlan
 * @property {number} frameCount   output frames
 * @property {(i: number) => number} recordedFrame  index into the trajectory for output frame i
 * @property {number} scale        pixels per metre
 * @property {number} groundY      pixel row of y = 0
 * @property {number} width        px
 * @property {number} height       px
 * @property {number} fps
 * @property {number} frameSeconds  how long each output frame shows, s (1/fps, or a loop's duration over its frames)
 */

/**
 * The extent of the creature in its first recorded pose, m.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 */
function creatureSize(t) {
  let y1 = 0;
  let x0 = Infinity;
  let x1 = -Infinity;
  const n = t.bodies.length;
  for (let b = 0; b < n; b++) {
    const body = t.bodies[b];
    const r = body.kind === 'circle' ? body.radius : body.halfLength;
    const x = t.poses[b * 3];
    const y = t.poses[b * 3 + 1];
    y1 = Math.max(y1, y + r);
    x0 = Math.min(x0, x - r);
    x1 = Math.max(x1, x + r);
  }
  return Math.max(y1, x1 - x0);
}

/**
 * @param {import('../simulation/trajectory.js').Trajectory} t  recorded every step (every = 1) for smooth frames
 * @param {{ width: number, height: number, fps: number, holdEnd?: number, style: import('./style.js').RenderStyle }} o
 * @returns {FramePlan}
 */
export function planFrames(t, { width, height, fps, holdEnd = 0, style }) {
  const lastStep = t.steps[t.frameCount - 1];
  const duration = lastStep * t.timeStep;
  const moving = Math.floor(duration * fps + 1e-9) + 1;
  const frameCount = moving + Math.round(holdEnd * fps);
  // recorded frames are at known steps; pick the latest one not after the
  // frame's time. The last moving frame and the held ones show the last
  // recorded pose (within a frame's time of it): the motion's end, where the
  // goal was reached, is otherwise never drawn.
  const recordedFrame = (/** @type {number} */ i) => {
    const step = i >= moving - 1 ? lastStep : Math.min(lastStep, Math.round(i / fps / t.timeStep));
    let lo = 0;
    let hi = t.frameCount - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (t.steps[mid] <= step) lo = mid; else hi = mid - 1;
    }
    return lo;
  };
  const metres = Math.max(style.viewHeight, creatureSize(t) * (style.creatureViews ?? 2.2));
  const scale = height / metres;
  return { frameCount, recordedFrame, scale, groundY: height * (1 - style.groundShare), width, height, fps, frameSeconds: 1 / fps };
}

/**
 * The frames of one pass of a gait loop (lib/gait/loop.js): its recorded frames
 * resampled to floor(played length × fps) output frames (the played length
 * in whole centiseconds, loopPlaySeconds), the camera moving at the torso's mean
 * speed, and ground marks spaced so that a whole number of them passes in
 * one loop, so the last frame leads seamlessly into the first.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {import('../gait/loop.js').GaitLoop} loop
 * @param {{ width: number, height: number, fps: number, style: import('./style.js').RenderStyle }} o
 * @returns {FramePlan & { cameraAt: (i: number) => number, marks: { origin: number, spacing: number } }}
 */
export function planLoopFrames(t, loop, { width, height, fps, style }) {
  // One pass plays in whole centiseconds (loopCentiseconds), the length every
  // output states; its frames are spaced evenly over it, each showing the
  // recorded step nearest its time in the motion.
  const seconds = loopPlaySeconds(loop);
  // rounded down, so that no frame is shorter than 1/fps: at a GIF's 50 fps or less every delay is then 2 cs or more
  const frameCount = Math.max(1, Math.floor(seconds * fps + 1e-9));
  const offset = (/** @type {number} */ i) => Math.round((i * loop.length) / frameCount);
  const recordedFrame = (/** @type {number} */ i) => loop.startFrame + offset(i);
  const cameraAt = (/** @type {number} */ i) => loop.cameraStart + (loop.progress * offset(i)) / loop.length;
  const travel = Math.abs(loop.progress);
  // about a mark a metre, but a whole number of marks per loop
  const spacing = travel < 1e-3 ? 1 : travel < 0.5 ? travel * Math.ceil(0.5 / travel) : travel / Math.round(travel);
  const metres = Math.max(style.viewHeight, creatureSize(t) * (style.creatureViews ?? 2.2));
  return {
    frameCount, recordedFrame, cameraAt, scale: height / metres, groundY: height * (1 - style.groundShare), width, height, fps,
    // the loop's whole frames share its played length, so that one pass plays in exactly that time
    frameSeconds: seconds / frameCount,
    marks: { origin: loop.cameraStart, spacing },
  };
}

/**
 * The scale and ground row that hold the whole creature in every frame of a
 * plan, each frame seen from its own camera: the motion's bounding box
 * relative to the camera, over all frames, fitted to the image (centred
 * across, its lowest point `margin` px above the foot). A sprite sheet needs
 * this: a first pose's size misses a creature that stretches, rears up or
 * runs ahead of a lagging camera (the mudfish was cut at 128 px in 62 of 218
 * loop frames).
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {{ frameCount: number, recordedFrame: (i: number) => number }} plan
 * @param {(i: number, frame: number) => { x: number, y: number }} cameraOf  the camera of output frame i, called in order
 * @param {{ width: number, height: number, margin?: number }} o  margin px
 * @returns {{ scale: number, groundY: number }}
 */
export function fitMotion(t, plan, cameraOf, { width, height, margin = 3 }) {
  // what drawFrame paints beyond a body's own outline: a joint's disc (0.03 m) and half the outline
  const pad = 0.04;
  const n = t.bodies.length;
  let across = 1e-6;
  let top = -Infinity;
  let bottom = Infinity;
  for (let i = 0; i < plan.frameCount; i++) {
    const frame = plan.recordedFrame(i);
    const camera = cameraOf(i, frame);
    const base = frame * n * 3;
    for (let b = 0; b < n; b++) {
      const body = t.bodies[b];
      const x = t.poses[base + b * 3] - camera.x;
      const y = t.poses[base + b * 3 + 1] - camera.y;
      const a = t.poses[base + b * 3 + 2];
      const [ex, ey] = body.kind === 'circle' ? [body.radius, body.radius]
        : [Math.abs(cos(a)) * body.halfLength + Math.abs(sin(a)) * body.halfWidth,
          Math.abs(sin(a)) * body.halfLength + Math.abs(cos(a)) * body.halfWidth];
      across = Math.max(across, Math.abs(x - ex - pad), Math.abs(x + ex + pad));
      top = Math.max(top, y + ey + pad);
      bottom = Math.min(bottom, y - ey - pad);
    }
  }
  const scale = Math.min((width / 2 - margin) / across, (height - 2 * margin) / Math.max(1e-6, top - bottom));
  return { scale, groundY: height - margin + bottom * scale };
}

/**
 * A camera that follows the creature's centre of bodies smoothly: each
 * frame it closes the gap by 1 − e^(−Δt/lag). Call `next(poses, offset)` once
 * per output frame, in order; it returns the camera's x. Over terrain the
 * camera also follows the height of the ground under it, with the same lag,
 * so that a creature on a hilltop or at the top of the stairs stays in the
 * picture (`y`, the world height at the image's ground row; 0 on flat ground).
 * @param {number} bodyCount
 * @param {number} fps
 * @param {number} lag  s
 * @param {{ ground: ArrayLike<number> } | null} [terrain]  the trajectory's terrain
 */
export function createCamera(bodyCount, fps, lag, terrain = null) {
  const k = lag > 0 ? 1 - exp(-1 / (fps * lag)) : 1;
  /** @type {number | null} */
  let x = null;
  let y = 0;
  return {
    /**
     * @param {ArrayLike<number>} poses  a trajectory's poses: x, y, angle of every body, frame after frame
     * @param {number} offset  where this frame's begin
     * @returns {number}  the camera's x
     */
    next(poses, offset) {
      let sum = 0;
      for (let b = 0; b < bodyCount; b++) sum += poses[offset + b * 3];
      const target = sum / bodyCount;
      const first = x === null;
      x = x === null ? target : x + (target - x) * k; // first, said so the checker narrows x
      if (terrain) {
        const h = heightAt(terrain.ground, target);
        y = first ? h : y + (h - y) * k;
      }
      return x;
    },
    get y() { return y; },
  };
}
