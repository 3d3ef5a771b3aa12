// Re-simulates an elite and compares it with what was recorded.
import { parseEliteDocument } from './elite.js';
import { simulate } from '../simulation/simulate.js';
import { simulationOptions } from './config.js';
import { ReplayMismatchError, ConfigError } from '../support/errors.js';
import { seedRule } from '../support/options.js';
import { SEEDED_KINDS, isFlat, hasSeed, groundWords } from '../terrain/index.js';
import { reportProfile, resolveProfile } from '../fitness/index.js';
import { sameEngine, describeEngine, engineIdentity } from '../simulation/engine-identity.js';
import { runtimeIdentity, sameRuntime, describeRuntime } from '../support/runtime.js';
import { walkVerdict } from '../gait/walk.js';
import { gravityOf } from '../creature/scale.js';
import { LOCOMOTION_DEFAULTS } from '../fitness/locomotion.js';

/** The report profile's terms (every profile's list is its `terms`). */
export const FITNESS_TERMS = reportProfile.terms;

/**
 * @typedef {object} ReplayResult
 * @property {import('../simulation/simulate.js').SimulationResult} result
 * @property {import('../fitness/index.js').FitnessTerms} recorded
 * @property {boolean} matches  every term reproduced to the bit
 * @property {{ term: string, recorded: number, replayed: number }[]} differences
 * @property {boolean} sameEngine   replayed on the engine build that recorded it
 * @property {import('../simulation/engine-identity.js').EngineIdentity} replayedOn  the engine it was replayed on
 * @property {boolean} sameRuntime  replayed on the JavaScript runtime (V8) that recorded it
 * @property {import('./elite.js').ParsedElite} elite
 * @property {boolean} unseen  replayed on a terrain seed of the caller's (not compared with the recording)
 */

/**
 * @param {unknown} doc  an elite document, or what parseEliteDocument returned
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {{ file?: string, recordEvery?: number, contacts?: boolean, gait?: boolean, terrainSeed?: number }} [options]
 *   contacts: record the feet's contacts with the trajectory;
 *   gait: measure the gait metrics too; terrainSeed: replay on the elite's kind of terrain with this
 *   seed, once (an unseen track: `matches` then says nothing, and `unseen` is true)
 * @returns {ReplayResult}
 */
export function replayElite(doc, engine, { file, recordEvery, contacts, gait, terrainSeed } = {}) {
  const elite = parseEliteDocument(doc, { file });
  const unseen = terrainSeed !== undefined;
  if (unseen) {
    const kind = elite.model.world.terrain.kind;
    if (!hasSeed(kind)) {
      throw new ConfigError(`the elite was bred on ${groundWords(kind)}, which has no seed (seeded kinds: ${SEEDED_KINDS.join(', ')})`, { path: 'terrainSeed' });
    }
    if (seedRule(terrainSeed)) {
      throw new ConfigError(`${seedRule(terrainSeed)}, found ${terrainSeed}`, { path: 'terrainSeed' });
    }
  }
  const sim = { ...simulationOptions(elite.config), recordEvery, contacts, gait };
  const result = simulate(engine, elite.model, elite.chromosome, unseen ? { ...sim, terrainSeed, terrainSamples: 1 } : sim);
  // Exact comparison on purpose: the same engine build, chromosome and config
  // must give the same bits; any difference is a determinism bug to report.
  // (=== rather than Object.is: JSON cannot keep the sign of a zero.)
  // every term either side has: a term missing on one side is a difference too
  const terms = [...new Set([...Object.keys(elite.fitness), ...Object.keys(result.fitness)])];
  const differences = terms.filter((t) => result.fitness[t] !== elite.fitness[t])
    .map((term) => ({ term, recorded: elite.fitness[term], replayed: result.fitness[term] }));
  // and how it ended, which a forged elite could claim apart from its score
  const recorded = /** @type {any} */ (elite.document);
  for (const [term, replayed] of /** @type {[string, unknown][]} */ ([['steps', result.steps], ['goalReached', result.goalReached]])) {
    if (recorded?.[term] !== undefined && recorded[term] !== replayed) differences.push({ term, recorded: recorded[term], replayed: /** @type {any} */ (replayed) });
  }
  return {
    result, recorded: elite.fitness, matches: differences.length === 0, differences, elite, unseen,
    sameEngine: sameEngine(elite.engine, engine), replayedOn: engineIdentity(engine),
    sameRuntime: !elite.runtime || sameRuntime(elite.runtime, runtimeIdentity()),
  };
}

/**
 * Throws ReplayMismatchError unless the replay reproduced its recording.
 * The message says what differed and, when the replay ran on another engine
 * build or another V8, that this is the likely reason.
 * @param {ReplayResult} r
 * @param {{ file?: string, doing?: string }} [options]  `doing`: what was refused, e.g. "not rendering"
 */
export function assertReplayMatches(r, { file, doing } = {}) {
  if (r.matches) return;
  const diff = r.differences.map((d) => `${d.term} recorded ${d.recorded}, replayed ${d.replayed}`).join('; ');
  const why = [];
  if (!r.sameEngine) {
    why.push(r.elite.engine ? `it was recorded with ${describeEngine(r.elite.engine)}, and replayed with ${describeEngine(r.replayedOn)}` : 'it records no engine');
    why.push('to compare it with another engine, name one with --engine');
  }
  if (!r.sameRuntime) {
    why.push(`it was recorded on ${describeRuntime(r.elite.runtime)} and replayed on ${describeRuntime(runtimeIdentity())}, whose Math functions may round differently`);
  }
  const what = r.differences.some((d) => d.term === 'steps' || d.term === 'goalReached') ? 'the replay differs' : 'fitness differs';
  throw new ReplayMismatchError(`${what} from the recording${doing ? `, ${doing}` : ''}: ${diff}${why.length ? ` (${why.join('; ')})` : ''}`, { file: file ?? r.elite.file });
}

/**
 * An elite's motion continued past its goal line: the same simulation with
 * the goal moved out of reach, so that it runs on to `maxSteps` (or until the
 * profile ends it otherwise, e.g. a fall). A walker that reaches its goal in
 * three seconds has barely settled into its gait by then; what a gait loop or
 * an animation wants is the walk that would have gone on. Nothing the
 * creature senses or the physics sees depends on the goal, so the motion up
 * to the goal is the recorded one; this is checked, frame by frame, against
 * `recorded`, and null is returned if it ever differs (a terrain or a
 * controller that did depend on the goal), so callers fall back to the replay.
 * @param {unknown} doc  an elite document, or what parseEliteDocument returned
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {import('../simulation/trajectory.js').Trajectory} recorded  the replay's own trajectory, every step recorded
 * @param {{ file?: string }} [options]
 * @returns {import('../simulation/trajectory.js').Trajectory | null}
 */
export function replayPastTheGoal(doc, engine, recorded, { file } = {}) {
  const elite = parseEliteDocument(doc, { file });
  // Terrain is laid out to its goal line and a margin past it: moving the
  // goal would move (or multiply) the ground, so only flat ground goes on.
  const terrain = /** @type {any} */ (elite.model.world).terrain;
  if (terrain && !isFlat(terrain.kind)) return null;
  const model = { ...elite.model, goal: { ...elite.model.goal, distance: elite.model.goal.distance * 1e6 } };
  const { trajectory: t } = simulate(engine, model, elite.chromosome, { ...simulationOptions(elite.config), recordEvery: 1, contacts: Boolean(recorded.contacts) });
  if (!t || recorded.every !== 1 || t.bodies.length !== recorded.bodies.length || t.frameCount < recorded.frameCount) return null;
  const n = recorded.frameCount;
  for (let f = 0; f < n; f++) if (t.steps[f] !== recorded.steps[f]) return null;
  const values = n * recorded.bodies.length * 3;
  for (let i = 0; i < values; i++) if (t.poses[i] !== recorded.poses[i]) return null;
  // the goal line stays where the creature's goal is: only the motion goes on
  return { ...t, goalX: recorded.goalX };
}

/**
 * An elite's walk verdict (lib/gait/walk.js), judged as the locomotion issue
 * defines it: over a fixed time with the goal out of reach. An elite of a
 * profile that judges walks (locomotion) is judged on its own replay, which
 * lasts its run's time; any other is replayed again for `seconds` with its
 * goal moved out of reach, so that a lunge to the goal line is seen to fall
 * after it. Over terrain, which is laid out only to the goal line, only a
 * profile that judges walks can be judged: null otherwise.
 * @param {unknown} doc  an elite document, or what parseEliteDocument returned
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {{ file?: string, seconds?: number, trajectory?: import('../simulation/trajectory.js').Trajectory }} [options]
 *   seconds: how long an elite of another profile is watched (20 s, the locomotion default);
 *   trajectory: the elite's own replay, recorded every step, if the caller has it
 * @returns {import('../gait/walk.js').WalkVerdict | null}
 */
export function judgeWalk(doc, engine, { file, seconds = LOCOMOTION_DEFAULTS.seconds, trajectory } = {}) {
  const elite = parseEliteDocument(doc, { file });
  const gravity = gravityOf(elite.model);
  const sim = simulationOptions(elite.config);
  if (resolveProfile(elite.config.fitness).judgesOwnReplay) {
    const t = trajectory?.every === 1 && trajectory.contacts ? trajectory : simulate(engine, elite.model, elite.chromosome, { ...sim, recordEvery: 1, contacts: true }).trajectory;
    return walkVerdict(/** @type {any} */ (t), { seconds: elite.config.maxSteps * elite.config.timeStep, gravity });
  }
  const terrain = /** @type {any} */ (elite.model.world).terrain;
  if (terrain && !isFlat(terrain.kind)) return null;
  const model = { ...elite.model, goal: { ...elite.model.goal, distance: elite.model.goal.distance * 1e6 } };
  const maxSteps = Math.max(1, Math.round(seconds / elite.config.timeStep));
  const { trajectory: t } = simulate(engine, model, elite.chromosome, { ...sim, maxSteps, recordEvery: 1, contacts: true });
  return walkVerdict(/** @type {any} */ (t), { seconds, gravity });
}
