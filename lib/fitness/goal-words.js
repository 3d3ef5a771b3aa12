// What "the goal" is, in the words of a run's task and fitness profile, so
// that one run never says "goal reached" in one place and "not reached" in
// another, nor calls a goal what is none:
// - a climb is done at the top of the stairs and a jump at its height,
//   whatever the head's distance to the goal line, which the gait's steps and
//   the replay's clock measure and name as the goal line;
// - under the locomotion profile nothing ends at the goal distance: the walk
//   goes on for its seconds, scored on how it walks, and the line at that
//   distance is a distance marker the head passes, not a goal.
// Shared by the CLI, the plot and the studio (studio/goal-words.js). A task
// says its own words (its `words`), a profile whether its goal is a marker
// (`goalIsMarker`): nothing here names either.
import { TASKS } from './tasks.js';
import { PROFILES, LEGACY_PROFILES } from './index.js';

/**
 * @typedef {object} GoalWords
 * @property {string} goal  what the task's goal is
 * @property {string} subject  what is reached (or passed): "goal", "jump height", "marker"…
 * @property {string} done  the task is done, as a status says it ("goal reached")
 * @property {string} notDone  it is not ("goal not reached")
 * @property {string} first  before "in generation N" ("goal first reached")
 * @property {string} mark  beside an elite in a list
 * @property {boolean} line  whether the task's goal is the line at the goal distance itself
 * @property {string} lineName  what that line is called: "goal", "goal line" (a climb's, a jump's) or "marker"
 * @property {string} ring  what an archive cell's ring says
 */

/**
 * @param {string} [task]  config.task
 * @param {unknown} [fitness]  config.fitness: a profile's name, or a profile of a settings file's own
 * @returns {GoalWords}
 */
export function goalWords(task = 'distance', fitness = 'report') {
  /**
   * @param {string} subject @param {string} verb
   * @param {{ goal: string, mark: string, line: boolean, lineName: string, ring: string }} rest
   * @returns {GoalWords}
   */
  const words = (subject, verb, rest) => ({ subject, done: `${subject} ${verb}`, notDone: `${subject} not ${verb}`, first: `${subject} first ${verb}`, ...rest });
  const own = Object.hasOwn(TASKS, task) ? TASKS[task].words : undefined;
  if (own) return words(own.subject, 'reached', { goal: own.goal, mark: own.mark, line: false, lineName: 'goal line', ring: own.ring });
  const profile = typeof fitness === 'string' ? (Object.hasOwn(PROFILES, fitness) ? /** @type {Record<string, import('./index.js').FitnessProfile>} */ (PROFILES)[fitness] : /** @type {Record<string, import('./index.js').FitnessProfile | undefined>} */ (LEGACY_PROFILES)[fitness]) : undefined;
  if (profile?.goalIsMarker) {
    return words('marker', 'passed', { goal: 'none: the walk goes on for its seconds', mark: '(marker)', line: false, lineName: 'marker', ring: 'passes the marker' });
  }
  return words('goal', 'reached', { goal: 'the goal line', mark: '(goal)', line: true, lineName: 'goal', ring: 'reaches the goal' });
}
