// Tasks: what a run asks the creature to do (config.task). The fitness
// profile says how it should move (lib/fitness/); the task adds its own
// terms from the term library to whichever profile runs, each reported on
// its own, and says when the task is done (a result's goalReached).
// `distance`, the default, adds nothing: its profile is the profile itself,
// so runs without a task are bit-identical to those before tasks existed.
// docs/tasks.md defines each task's fitness.
import { TERMS, termContext, climbHeight, addTerms, watchTerms } from './terms.js';
import { terrainFor, checkTerrainSamples } from '../creature/ground.js';
import { ConfigError } from '../support/errors.js';
import { brief } from '../support/brief.js';

/**
 * @typedef {object} Task
 * @property {string} label  its name in a sentence
 * @property {string} description
 * @property {Readonly<Record<string, number>>} terms  library terms it adds, with their default weights
 * @property {string | null} terrain  the terrain kind it is meant for (a check that refuses the
 *   task on unsuitable ground names it); null: any
 * @property {(m: import('../simulation/probe.js').Measurements, c: import('./terms.js').TermContext) => boolean} reached
 *   whether the task is done, after the last step
 * @property {number} goalTerm  the raw value of its terms' weighted sum when just done, per unit
 *   weight of its first term (for the level plots mark)
 * @property {(model: import('../creature/skeleton.js').SkeletonModel, terrain: import('../terrain/index.js').Terrain | null) => string | null} [groundFault]
 *   what ground it needs, when the model's ground cannot serve it (checked before a run starts); null: it can
 * @property {{ subject: string, goal: string, mark: string, ring: string }} [words]  what its goal is called where it is
 *   not the goal line (lib/fitness/goal-words.js): what is reached, what that means, an elite's mark, a cell's ring
 */

/** The task a config without one runs: the one whose scoring is the profile's alone. */
export const DEFAULT_TASK = 'distance';

/** @type {Readonly<Record<string, Task>>} */
export const TASKS = Object.freeze({
  distance: {
    label: 'the goal line',
    description: 'reach the goal line (the report\'s task)',
    terms: Object.freeze({}),
    terrain: null,
    reached: (m) => m.goalReached,
    goalTerm: 0,
  },
  jump: {
    label: 'a jump',
    description: 'jump: lift every body off the ground, as high as it goes (done at a clearance of a quarter of the creature\'s size)',
    terms: Object.freeze({ jump: 100000 }),
    terrain: 'flat',
    reached: (m, c) => m.maxClearance >= c.jumpHeight,
    goalTerm: 1,
    words: Object.freeze({ subject: 'jump height', goal: 'every body off the ground by a quarter of its size', mark: '(jumped)', ring: 'jumps high enough' }),
  },
  climb: {
    label: 'a climb',
    description: 'climb: stand as high as the highest ground before the goal line (the top of the stairs)',
    terms: Object.freeze({ climb: 100000 }),
    terrain: 'stairs',
    reached: (m, c) => c.climbHeight > 0 && m.climbed >= c.climbHeight,
    groundFault: (model, terrain) => (climbHeight(model, terrain) <= 0 ? 'ground that rises between the creature and its goal line' : null),
    goalTerm: 1,
    words: Object.freeze({ subject: 'top of the stairs', goal: 'the top of the stairs', mark: '(top reached)', ring: 'reaches the top of the stairs' }),
  },
  obstacles: {
    label: 'the obstacle course',
    description: 'cross the obstacle course to the goal line, touching the obstacles as little as possible',
    terms: Object.freeze({ obstacleContact: 20000 }),
    terrain: 'course',
    reached: (m) => m.goalReached,
    goalTerm: 0,
  },
});

export const TASK_NAMES = Object.freeze(Object.keys(TASKS));

/**
 * @param {string} [name]
 * @param {{ file?: string }} [where]
 * @returns {Task}
 */
export function resolveTask(name = DEFAULT_TASK, { file } = {}) {
  const t = Object.hasOwn(TASKS, name) ? TASKS[name] : undefined;
  if (!t) throw new ConfigError(`expected one of ${TASK_NAMES.map((k) => JSON.stringify(k)).join(', ')}, found ${brief(name)}`, { path: 'task', file });
  return t;
}

/** profile → task name → the profile with the task's terms */
const withTasks = new WeakMap();

/**
 * A fitness profile with a task's terms added: its terms, then the task's
 * (those it does not have already), the total their sum. The profile's own
 * scoring is untouched, so its terms keep their values to the bit.
 * @param {import('./index.js').FitnessProfile} profile
 * @param {string} [taskName]
 * @returns {import('./index.js').FitnessProfile}
 */
export function withTask(profile, taskName = DEFAULT_TASK) {
  const task = resolveTask(taskName);
  const added = Object.keys(task.terms).filter((t) => !profile.terms.includes(t));
  if (added.length === 0) return profile;
  let byTask = withTasks.get(profile);
  if (!byTask) withTasks.set(profile, byTask = new Map());
  if (byTask.has(taskName)) return byTask.get(taskName);
  const needs = { ...profile.needs };
  for (const t of added) Object.assign(needs, TERMS[t].needs);
  /** @type {import('./index.js').FitnessProfile} */
  const wrapped = Object.freeze({
    name: profile.name,
    description: profile.description,
    task: taskName,
    terms: Object.freeze([...profile.terms, ...added]),
    weights: Object.freeze({ ...profile.weights, ...Object.fromEntries(added.map((t) => [t, task.terms[t]])) }),
    needs: Object.freeze(needs),
    createScorer(model, w, run) {
      const base = profile.createScorer(model, w, run);
      const c = termContext(model, run);
      const terms = watchTerms(added, c);
      return {
        observe(m) {
          if (terms.watching) terms.observe(m);
          return base.observe(m);
        },
        finish(m) {
          return addTerms(base.finish(m), added, w, (t, i) => TERMS[t].value(terms.states[i], m, c));
        },
      };
    },
    failed(w, context) {
      return addTerms(profile.failed(w, context), added, w, (t) => TERMS[t].worst);
    },
    goalLevel: (w) => profile.goalLevel(w) + (added.length ? task.goalTerm * w[added[0]] : 0),
    goalIsLevel: profile.goalIsLevel,
  });
  byTask.set(taskName, wrapped);
  return wrapped;
}

/**
 * Checks, before a run starts, that its task can be done on its ground:
 * a task that needs some ground (the climb, ground that rises) says what it misses.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {string} taskName
 */
export function checkTaskGround(model, taskName) {
  const task = resolveTask(taskName);
  const fault = task.groundFault?.(model, terrainFor(model));
  if (fault) {
    throw new ConfigError(`the ${taskName} task needs ${fault}, and ${model.world.terrain.kind} ground does not (try the terrain "${task.terrain}")`, { path: 'task' });
  }
}

/**
 * Checks, before a run starts, that its ground suits its settings: the
 * terrain can be sampled `terrainSamples` times with the creature clear of
 * it on every seed, and the task can be done on it.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {{ task: string, terrainSamples: number }} config  resolved
 */
export function checkRunGround(model, config) {
  checkTerrainSamples(model, config.terrainSamples);
  checkTaskGround(model, config.task);
}
