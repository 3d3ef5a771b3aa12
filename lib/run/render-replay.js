// What a renderer draws of an elite: its replay, every step recorded, checked
// against its recorded fitness, with the labels its overlay shows. Node's
// renderer (lib/node/render/) and the static page's GIF (studio/local/)
// both start here, so that the page's GIF shows what `skelevo render` shows.
import { replayElite, replayPastTheGoal, assertReplayMatches } from './replay.js';
import { gravityOf } from '../creature/scale.js';
import { goalWords } from '../fitness/goal-words.js';

/**
 * @typedef {object} Replay  what a renderer needs: a trajectory and its labels
 * @property {import('../simulation/trajectory.js').Trajectory} trajectory  recorded every step
 * @property {string} name
 * @property {number} [generation]
 * @property {import('../fitness/index.js').FitnessTerms} fitness  the replay's terms
 * @property {string[]} [label]  the overlay's lines after the name, instead of fitness, time and distance (a film's)
 * @property {number} [gravity]  |g| of its world, m/s² (10 unless given), for the footfall diagram's feet
 * @property {string} [lineName]  what the overlay calls the line at the goal distance: "goal" unless given, "marker"
 *   under the locomotion profile, "goal line" for a climb or a jump (lib/fitness/goal-words.js)
 */

/**
 * Re-simulates an elite with every step recorded and checks that it scores
 * what its file says.
 * @param {unknown} doc  elite document (or what readEliteFile / parseEliteDocument returned)
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {{ file?: string, allowMismatch?: boolean, pastTheGoal?: boolean }} [options]  pastTheGoal: the motion
 *   as it would go on past the goal line, for cutting a gait loop (the recorded fitness is still checked)
 * @returns {Replay}
 */
export function prepareReplay(doc, engine, { file, allowMismatch = false, pastTheGoal = false } = {}) {
  const r = replayElite(doc, engine, { file, recordEvery: 1, contacts: true });
  if (!allowMismatch) assertReplayMatches(r, { file, doing: 'not rendering' });
  // a gait loop is cut from the walk as it would go on past the goal line
  // (replay.js replayPastTheGoal); the recorded motion if that differs
  // recorded (recordEvery: 1)
  const recorded = /** @type {import('../simulation/trajectory.js').Trajectory} */ (r.result.trajectory);
  const trajectory = (pastTheGoal && replayPastTheGoal(r.elite, engine, recorded, { file })) || recorded;
  return {
    trajectory, name: r.elite.model.name, generation: r.elite.generation, fitness: r.result.fitness, gravity: gravityOf(r.elite.model),
    lineName: goalWords(r.elite.config.task, r.elite.config.fitness).lineName,
  };
}

