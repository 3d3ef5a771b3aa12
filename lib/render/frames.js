// A replay's frames, planned and drawn on any 2D canvas: the part of every
// renderer that is the same in Node (node-canvas, lib/node/render/) and in a
// page (an OffscreenCanvas), so that a GIF made in the static page has the
// frames, camera and overlay of `skelevo render`'s. Any range of frames draws
// what the whole sequence has there: the camera is a recurrence over frames
// (it smooths towards the creature), so a range runs it from frame 0,
// without drawing (it is a few additions).
import { drawFrame } from './draw.js';
import { planFrames, planLoopFrames, createCamera, fitMotion } from './view.js';
import { DEFAULT_STYLE } from './style.js';
import { footfallDiagram } from './footfalls.js';
import { heightAt } from '../terrain/geometry.js';
import { loopPlaySeconds } from '../gait/loop.js';

/**
 * @typedef {object} Replay  what a renderer draws (lib/node/render/render.js's Replay): a trajectory and its labels
 * @property {import('../simulation/trajectory.js').Trajectory} trajectory  recorded every step
 * @property {string} name
 * @property {number} [generation]
 * @property {{ total: number }} fitness
 * @property {string[]} [label]
 * @property {number} [gravity]
 * @property {string} [lineName]
 */

/**
 * @typedef {{ createCanvas: (width: number, height: number, type?: 'svg') => any }} CanvasModule
 *   node-canvas, or a page's `(w, h) => new OffscreenCanvas(w, h)`
 */

/**
 * renderFrames' options, as far as the frames read them (lib/node/render/render.js has the rest)
 * @typedef {Partial<typeof RENDER_DEFAULTS> & { style?: Partial<import('./style.js').RenderStyle>,
 *   loop?: import('../gait/loop.js').GaitLoop, footfalls?: boolean, surface?: 'svg' }} FrameOptions
 */

/** @type {Readonly<{ width: number, height: number, fps: number, holdEnd: number }>} px, px, frames per simulated second, s */
export const RENDER_DEFAULTS = Object.freeze({ width: 640, height: 360, fps: 30, holdEnd: 1 });

/**
 * Frame i's duration in whole units of 1/perSecond s (centiseconds for a GIF,
 * milliseconds for a sprite atlas): the difference of the running time
 * rounded to the unit, so that frames 0 … n − 1 add up to n × frameSeconds
 * rounded to the unit. A loop's n × frameSeconds is a whole number of
 * centiseconds, so its GIF and its atlas add up to the same length exactly.
 * @param {number} i  output frame
 * @param {number} frameSeconds  s
 * @param {number} perSecond  units a second
 */
export function frameDuration(i, frameSeconds, perSecond) {
  const at = (/** @type {number} */ k) => Math.round(k * frameSeconds * perSecond + 1e-9);
  return at(i + 1) - at(i);
}

/**
 * The frames of a replay with these options.
 * @param {Replay} replay
 * @param {FrameOptions} options  renderFrames' options
 */
export function framePlan(replay, options) {
  const o = { ...RENDER_DEFAULTS, ...options };
  const style = { ...DEFAULT_STYLE, ...options.style };
  const t = replay.trajectory;
  /** @type {ReturnType<typeof planFrames> & Partial<ReturnType<typeof planLoopFrames>>} */
  const plan = o.loop ? planLoopFrames(t, o.loop, { width: o.width, height: o.height, fps: o.fps, style })
    : planFrames(t, { width: o.width, height: o.height, fps: o.fps, holdEnd: o.holdEnd, style });
  if (!style.fitMotion) return { o, style, plan };
  // the cameras drawFrames will use, frame by frame
  const camera = createCamera(t.bodies.length, o.fps, style.cameraLag, t.terrain);
  /** @param {number} i  output frame @param {number} frame  recorded frame */
  const cameraOf = (i, frame) => {
    const x = plan.cameraAt ? plan.cameraAt(i) : camera.next(t.poses, frame * t.bodies.length * 3);
    return { x, y: !t.terrain ? 0 : plan.cameraAt ? heightAt(t.terrain.ground, x) : camera.y };
  };
  return { o, style, plan: { ...plan, ...fitMotion(t, plan, cameraOf, { width: o.width, height: o.height }) } };
}

/**
 * The overlay's lines for frame `frame` of a replay (a loop's are the same on
 * every frame, so that nothing jumps at the seam).
 * @param {Replay} replay
 * @param {import('../gait/loop.js').GaitLoop | undefined} loop
 * @param {number} frame  recorded frame
 */
export function overlayLines(replay, loop, frame) {
  const t = replay.trajectory;
  const title = `${replay.name}${replay.generation === undefined ? '' : `, generation ${replay.generation}`}`;
  if (replay.label) return [title, ...replay.label];
  if (loop) {
    return [title, `fitness ${replay.fitness.total.toFixed(1)}`,
      `gait loop: ${loopPlaySeconds(loop).toFixed(2)} s, ${loop.cycles} cycle${loop.cycles === 1 ? '' : 's'}`, `${(loop.speed).toFixed(2)} m/s`];
  }
  const reached = goalFrame(t);
  // the line at the goal distance, named as the run's task and profile name it: a marker is passed, a goal reached
  const line = replay.lineName ?? 'goal';
  return [
    title,
    `fitness ${replay.fitness.total.toFixed(1)}`,
    `t = ${(t.steps[frame] * t.timeStep).toFixed(2)} s`,
    reached !== -1 && frame >= reached ? `${line} ${line === 'marker' ? 'passed' : 'reached'} at ${(t.steps[reached] * t.timeStep).toFixed(2)} s`
      : `to ${line} ${Math.max(0, toGoal(t, frame)).toFixed(2)} m`,
  ];
}

/**
 * The head's distance still to go at a recorded frame, m, as the simulation
 * measures it (the head's travel from its first pose against the goal
 * distance), so that the overlay agrees with the run's "goal reached".
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {number} frame
 */
function toGoal(t, frame) {
  const head = (t.bodies.length - 1) * 3;
  return (t.goalX - t.startX) - (t.poses[frame * t.bodies.length * 3 + head] - t.poses[head]);
}

/** @type {WeakMap<object, number>} */
const goalFrames = new WeakMap();

/**
 * The first recorded frame at the goal, or −1: once per trajectory, as every frame's overlay asks.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 */
export function goalFrame(t) {
  if (!goalFrames.has(t)) {
    let k = 0;
    while (k < t.frameCount && toGoal(t, k) > 0) k += 1;
    goalFrames.set(t, k < t.frameCount ? k : -1);
  }
  return /** @type {number} */ (goalFrames.get(t));
}

/**
 * Draws frames from … to − 1 of a replay, in order, on one reused canvas.
 * @param {CanvasModule} canvasLib
 * @param {Replay} replay
 * @param {FrameOptions} options  renderFrames' options (checked)
 * @param {number} from
 * @param {number} [to]  default: the last frame + 1
 * @returns {Generator<{ index: number, frameCount: number, canvas: any, ctx: any }>}
 */
export function* drawFrames(canvasLib, replay, options, from = 0, to = Infinity) {
  const { o, style, plan } = framePlan(replay, options);
  const t = replay.trajectory;
  const camera = createCamera(t.bodies.length, o.fps, style.cameraLag, t.terrain);
  const looped = /** @type {ReturnType<typeof planLoopFrames>} */ (o.loop ? plan : null);
  // read once: the footfalls of every frame (a trajectory without legs or contacts has none to draw)
  const footfalls = o.footfalls ? footfallDiagram(t, replay.gravity ?? 10) : null;
  // An SVG surface keeps every drawing operation ever made on it, so each SVG frame gets its own.
  const svg = o.surface === 'svg';
  let canvas = canvasLib.createCanvas(o.width, o.height, svg ? 'svg' : undefined);
  let ctx = canvas.getContext('2d');
  const end = Math.min(to, plan.frameCount);
  for (let i = looped ? from : 0; i < end; i++) {
    const frame = plan.recordedFrame(i);
    const base = frame * t.bodies.length * 3;
    // a loop's camera is a function of the frame; a replay's a recurrence, run from frame 0
    const cameraX = looped ? looped.cameraAt(i) : camera.next(t.poses, base);
    if (i < from) continue;
    if (svg && i > from) { canvas = canvasLib.createCanvas(o.width, o.height, 'svg'); ctx = canvas.getContext('2d'); }
    const overlay = overlayLines(replay, o.loop, frame);
    const view = looped ? { marks: looped.marks, lines: false } : {};
    // node-canvas's context has the DOM's 2D API that drawFrame uses
    // over terrain the camera follows the ground's height too (a loop's, the height under it)
    const cameraY = !t.terrain ? 0 : looped ? heightAt(t.terrain.ground, cameraX) : camera.y;
    drawFrame(/** @type {any} */ (ctx), { trajectory: t, frame, cameraX, cameraY, scale: plan.scale, groundY: plan.groundY, width: o.width, height: o.height, overlay, footfalls, ...view }, style);
    yield { index: i, frameCount: plan.frameCount, canvas, ctx };
  }
}

