// The term library: each fitness term is one entry, computed from the
// per-step measurements (lib/simulation/probe.js). A profile is a set of these with a
// weight each; its total is the sum of weight × term. Every term is scaled
// by the creature itself (its goal distance, its starting head height, its
// weight), never by constants tuned to one creature, so that one set of
// weights serves creatures of any size. Raw values are dimensionless.
// The tasks' terms (jump, climb, obstacleContact) are here too, so that a
// profile of one's own may use them; lib/fitness/tasks.js adds them to any profile.
import { bodyLength } from '../creature/skeleton.js';
import { heightAt, highestOver } from '../terrain/geometry.js';

/**
 * How upright the creature is after a step, in [0, 1]: 1 while the head is
 * at least UPRIGHT_HEIGHT of its starting height and the torso within
 * UPRIGHT_TILT of its starting angle; 0 once the head is below
 * FALLEN_HEIGHT or the torso past FALLEN_TILT; linear in between, so that
 * a little lean costs a little, not everything.
 */
export const UPRIGHT_HEIGHT = 0.6;
export const FALLEN_HEIGHT = 0.5;
export const UPRIGHT_TILT = Math.PI / 4;
export const FALLEN_TILT = Math.PI / 3;

const clamp01 = /** @param {number} x */ (x) => (x < 0 ? 0 : x > 1 ? 1 : x);

/**
 * (Without the torso measured, m.tilt stays 0 and only the head counts.)
 * @param {import('../simulation/probe.js').Measurements} m
 */
export function uprightness(m) {
  const h = m.headY0 > 0 ? clamp01((m.headY / m.headY0 - FALLEN_HEIGHT) / (UPRIGHT_HEIGHT - FALLEN_HEIGHT)) : 1;
  const t = clamp01((FALLEN_TILT - Math.abs(m.tilt)) / (FALLEN_TILT - UPRIGHT_TILT));
  return h * t;
}

/**
 * @typedef {object} TermContext
 * @property {number} goal      m
 * @property {number} maxSteps
 * @property {number} timeStep  s
 * @property {number} weight    the creature's weight, N (mass × |g|, or × 10 in zero gravity)
 * @property {Float64Array} jointAngles  the joints' angles after the step, rad
 * @property {number} L         the creature's size, bodyLength(model), m
 * @property {number} jumpHeight  m: the clearance the jump task counts as done (JUMP_HEIGHT × L)
 * @property {number} climbHeight m: the height the climb task counts as done: the highest ground
 *   between the creature's start and its goal line, above the ground it starts on (0 on level ground)
 */

/** The jump task's target: a clearance of this share of the creature's size (docs/tasks.md). */
export const JUMP_HEIGHT = 0.25;

/**
 * The context terms are computed in, for one evaluation.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {{ maxSteps: number, timeStep: number, jointAngles: Float64Array, terrain?: import('../terrain/index.js').Terrain | null }} run
 * @returns {TermContext}
 */
export function termContext(model, { maxSteps, timeStep, jointAngles, terrain = null }) {
  const g = model.world.gravity;
  /** @type {number | undefined} */
  let L;
  /** @type {number | undefined} */
  let climb;
  // The tasks' sizes are worked out when a term first reads them: most
  // profiles never do, and need no more of the model than they did.
  return {
    goal: model.goal.distance, maxSteps, timeStep, jointAngles,
    weight: model.mass * (Math.hypot(g[0], g[1]) || 10),
    get L() { return L ??= bodyLength(model); },
    get jumpHeight() { return JUMP_HEIGHT * this.L; },
    get climbHeight() { return climb ??= climbHeight(model, terrain); },
  };
}

/**
 * The highest ground between the creature's start (its head's x) and its
 * goal line, above the ground under its head at the start; 0 on level ground.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('../terrain/index.js').Terrain | null} terrain
 */
export function climbHeight(model, terrain) {
  if (!terrain) return 0;
  const x0 = model.head.x;
  return Math.max(0, highestOver(terrain.surface, x0, x0 + model.goal.distance) - heightAt(terrain.surface, x0));
}

/**
 * @typedef {object} Term
 * @property {string} description  what it rewards, for docs and --help
 * @property {import('../simulation/probe.js').ProbeNeeds} needs
 * @property {number} worst  the lowest value it can reach in a run: what a failed evaluation scores on it
 * @property {() => any} init  per-evaluation state
 * @property {(s: any, m: import('../simulation/probe.js').Measurements, u: number, c: TermContext) => void} [observe]  after each step
 * @property {(s: any, m: import('../simulation/probe.js').Measurements, c: TermContext) => number} value  the raw term at the end
 */

/**
 * Adds each named term's weighted value to a fitness and to its total, in
 * order (the order a total is summed in is part of its bits).
 * @param {{ total: number } & Record<string, number>} out
 * @param {readonly string[]} names
 * @param {Record<string, number>} w  the weights
 * @param {(term: string, i: number) => number} valueOf  a term's unweighted value
 */
export function addTerms(out, names, w, valueOf) {
  let total = out.total;
  names.forEach((t, i) => {
    // 0 + x: a zero term is +0, never -0 (JSON would turn -0 into 0 and break exact replay)
    const v = 0 + w[t] * valueOf(t, i);
    out[t] = v;
    total += v;
  });
  out.total = total;
  return out;
}

/**
 * What the named terms keep over an evaluation: their states, and one
 * observe(m) that feeds every term that watches the steps.
 * @param {readonly string[]} names
 * @param {TermContext} c  the term context (termContext)
 */
export function watchTerms(names, c) {
  const states = names.map((t) => TERMS[t].init());
  const observers = names.map((t, i) => [TERMS[t].observe, states[i]]).filter(([o]) => o);
  return {
    states,
    watching: observers.length > 0,
    /** @param {import('../simulation/probe.js').Measurements} m @returns {number} the step's uprightness */
    observe(m) {
      const u = uprightness(m);
      for (const [o, s] of observers) o(s, m, u, c);
      return u;
    },
  };
}

/** @type {Readonly<Record<string, Term>>} */
export const TERMS = Object.freeze({
  progress: {
    description: 'head progress towards the goal counted while upright (each step\'s advance × uprightness), over the goal distance; 1 at the goal line',
    worst: -2,
    needs: { torso: true },
    init: () => ({ sum: 0 }),
    observe: (s, m, u) => { s.sum += m.dx * u; },
    value: (s, m, c) => Math.min(s.sum / c.goal, 1),
  },
  steadyProgress: {
    description: 'progress (as above) times survival: the share of the step limit the creature lasted before it first fell (1 once it reaches the goal), so that a lunge that falls early scores little',
    worst: -2,
    needs: { torso: true },
    init: () => ({ sum: 0, run: 0, fellAt: -1 }),
    observe: (s, m, u, c) => {
      if (s.fellAt < 0) s.sum += m.dx * u;
      s.run = u === 0 ? s.run + 1 : 0;
      if (s.fellAt < 0 && (m.headTouched && !m.goalReached || s.run * c.timeStep >= 0.5)) s.fellAt = m.step;
    },
    value: (s, m, c) => {
      const survival = m.goalReached && s.fellAt < 0 ? 1 : (s.fellAt < 0 ? m.step : s.fellAt) / c.maxSteps;
      return Math.min(s.sum / c.goal, 1) * survival;
    },
  },
  survival: {
    description: 'the share of the step limit the creature lasted before it first fell (head contact, or half a second fully fallen); 1 once it reaches the goal without falling',
    worst: -2,
    needs: { torso: true },
    init: () => ({ run: 0, fellAt: -1 }),
    observe: (s, m, u, c) => {
      s.run = u === 0 ? s.run + 1 : 0;
      if (s.fellAt < 0 && (m.headTouched && !m.goalReached || s.run * c.timeStep >= 0.5)) s.fellAt = m.step;
    },
    value: (s, m, c) => (s.fellAt >= 0 ? s.fellAt / c.maxSteps : m.goalReached ? 1 : m.step / c.maxSteps),
  },
  finish: {
    description: 'reaching the goal sooner: 1 − steps to the goal / step limit, 0 without the goal',
    worst: 0,
    needs: {},
    init: () => null,
    value: (s, m, c) => (m.goalReached ? 1 - m.step / c.maxSteps : 0),
  },
  upright: {
    description: 'uprightness summed over the steps, over the step limit; the steps after reaching the goal count as upright, the steps after an early end as fallen',
    worst: 0,
    needs: { torso: true },
    init: () => ({ sum: 0 }),
    observe: (s, m, u) => { s.sum += u; },
    value: (s, m, c) => (s.sum + (m.goalReached ? c.maxSteps - m.step : 0)) / c.maxSteps,
  },
  fall: {
    description: 'minus 1 if the creature fell before the goal: its head touched the ground, or it was fully fallen (uprightness 0) for half a second',
    worst: -2,
    needs: { torso: true },
    init: () => ({ run: 0, fell: false }),
    observe: (s, m, u, c) => {
      s.run = u === 0 ? s.run + 1 : 0;
      if (s.run * c.timeStep >= 0.5) s.fell = true;
    },
    value: (s, m) => (s.fell || (m.headTouched && !m.goalReached) ? -1 : 0),
  },
  height: {
    description: 'the mean head height over its starting height, capped at 1',
    worst: 0,
    needs: {},
    init: () => ({ sum: 0 }),
    observe: (s, m) => { s.sum += m.headY0 > 0 ? Math.min(1, m.headY / m.headY0) : 1; },
    value: (s, m) => (m.step ? s.sum / m.step : 1),
  },
  tilt: {
    description: 'minus the mean |torso rotation from its start| over a right angle',
    worst: -2,
    needs: { torso: true },
    init: () => ({ sum: 0 }),
    observe: (s, m) => { s.sum += Math.abs(m.tilt); },
    value: (s, m) => 0 - (m.step ? s.sum / m.step / (Math.PI / 2) : 0),
  },
  energy: {
    description: 'minus the motors\' work over the creature\'s weight × the goal distance (the cost of transport of a run that reaches the goal)',
    worst: -2,
    needs: { work: true },
    init: () => null,
    value: (s, m, c) => 0 - m.work / (c.weight * c.goal),
  },
  crossing: {
    description: 'minus the mean, over steps and joints, of how far a joint turned beyond a right angle from its drawn pose (limbs swinging through the body)',
    worst: -2,
    needs: {},
    init: () => ({ sum: 0 }),
    observe: (s, m, u, c) => {
      const a = c.jointAngles;
      if (a.length === 0) return;
      let over = 0;
      for (let j = 0; j < a.length; j++) { const e = Math.abs(a[j]) - Math.PI / 2; if (e > 0) over += e; }
      s.sum += over / a.length / (Math.PI / 2);
    },
    value: (s, m) => 0 - (m.step ? s.sum / m.step : 0),
  },
  headContact: {
    description: 'minus 1 if the head touched the ground',
    worst: -2,
    needs: {},
    init: () => null,
    value: (s, m) => (m.headTouched ? -1 : 0),
  },
  time: {
    description: 'minus the steps taken over the step limit',
    worst: -2,
    needs: {},
    init: () => null,
    value: (s, m, c) => 0 - m.step / c.maxSteps,
  },
  jump: {
    description: 'the jump task: the highest clearance of the creature\'s lowest point above the ground under it (every body off the ground), after it first touched the ground, over the jump height (a quarter of its size)',
    worst: 0,
    needs: { clearance: true },
    init: () => null,
    value: (s, m, c) => m.maxClearance / c.jumpHeight,
  },
  climb: {
    description: 'the climb task: the highest the creature\'s lowest point stood (touching the ground) above where it started, over the height of the highest ground before the goal line; capped at 1, 0 on level ground',
    worst: 0,
    needs: { climb: true },
    init: () => null,
    value: (s, m, c) => (c.climbHeight > 0 ? Math.min(1, m.climbed / c.climbHeight) : 0),
  },
  obstacleContact: {
    description: 'the obstacles task: minus the share of the step limit during which some body touched an obstacle (a stump)',
    worst: -2,
    needs: { obstacles: true },
    init: () => null,
    value: (s, m, c) => 0 - m.obstacleSteps / c.maxSteps,
  },
});
