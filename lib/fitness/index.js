// Fitness profiles. A profile says what an evaluation measures (its
// `needs`), when it ends, and how its terms are scored; the simulation loop
// feeds it measurements and never knows which profile it runs. `report` is
// the reference report's (the default, bit-identical to the first wave);
// `natural` rewards walking; a config file may define its own from the term
// library ({ "name", "terms": { term: weight } }).
import { reportProfile, computeFitness, failedFitness, DEFAULT_FITNESS_WEIGHTS } from './report.js';
import { naturalProfile } from './natural.js';
import { composeProfile } from './compose.js';
import { locomotionProfile } from './locomotion.js';
import { locomotionV1Profile } from './locomotion-v1.js';
import { TERMS } from './terms.js';
import { ConfigError } from '../support/errors.js';
import { withTask } from './tasks.js';
import { brief, briefKey } from '../support/brief.js';
import { LIBRARY_LIMITS, whose, shown } from '../support/limits.js';

export { computeFitness, failedFitness, DEFAULT_FITNESS_WEIGHTS, reportProfile, naturalProfile, locomotionProfile, composeProfile, TERMS };
export { TASKS, TASK_NAMES, withTask } from './tasks.js';

/**
 * A fitness profile. A profile with settings states their key and defaults'
 * type (`FitnessProfile<'locomotion', typeof LOCOMOTION_DEFAULTS>`), from
 * which RunConfig's key for them is derived (lib/run/config.js); one that
 * leaves them out types its key as any string, and RunConfig gains no key from it.
 * @template {string} [Key=string]
 * @template {Readonly<Record<string, any>>} [Defaults=Readonly<Record<string, any>>]
 * @typedef {object} FitnessProfile
 * @property {string} name
 * @property {string} [label]  its name in a sentence (a built-in's; a user's definition has its name)
 * @property {string} [description]
 * @property {readonly string[]} terms  the terms it reports, `total` first (the packing order)
 * @property {string} [task]  the task whose terms it carries (lib/fitness/tasks.js), if any
 * @property {Readonly<Record<string, number>>} weights  default weights
 * @property {import('../simulation/probe.js').ProbeNeeds} needs  what it measures beyond the head
 * @property {(model: import('../creature/skeleton.js').SkeletonModel, weights: Record<string, number>,
 *   context: { maxSteps: number, timeStep: number, jointAngles: Float64Array, terrain?: import('../terrain/index.js').Terrain | null, settings?: any }) => { observe: (m: import('../simulation/probe.js').Measurements) => boolean, finish: (m: import('../simulation/probe.js').Measurements) => FitnessTerms, targetSpeed?: number | ((step: number) => number) }} createScorer
 *   observe after every step (true: the evaluation ends now); finish gives the terms; targetSpeed: the forward
 *   speed it asks for, m/s (or per step, a function of the step), which a controller may steer by
 * @property {(weights: Record<string, number>, context: { maxSteps: number }) => FitnessTerms} failed
 *   the fitness of an evaluation that failed (an explosion, an engine error)
 * @property {{ key: Key, defaults: Defaults, rules: Record<string, import('../support/options.js').Rule> }} [settings]
 *   the profile's own settings, kept in a run's config under `key`
 * @property {Readonly<Record<string, string>>} [descriptions]  what each of its own terms measures (the
 *   term library's describe themselves)
 * @property {boolean} [judgesWalk]  its elites are judged as walks (lib/gait/walk.js) on their replay
 * @property {boolean} [judgesOwnReplay]  the walk judged is the elite's own replay, the whole evaluation
 *   (else it is watched for a fixed time with its goal out of reach, lib/run/replay.js's judgeWalk)
 * @property {number} [settle]  s at the start of its elites' replays spent standing up, the same in every
 *   elite of a run: a film of them skips it
 * @property {boolean} [goalIsMarker]  nothing ends at the goal distance: it scores a walk of so many seconds,
 *   and the line there is a marker the head passes (lib/fitness/goal-words.js)
 * @property {number} [budget]  the evaluations a run of it gets unless it sets a budget or a generation count
 * @property {(settings: any, config: { timeStep: number }) => Record<string, number>} [derive]
 *   run settings the profile sets unless the user gives them (its evaluation length, its motor strength)
 * @property {(weights: Record<string, number>) => number} goalLevel  the total of a creature that just
 *   reaches the goal line upright
 * @property {boolean} [goalIsLevel]  whether goalLevel is where its elites settle once they reach the
 *   goal, so that a plot's goal line means something: the report's, whose score is reaching the goal.
 *   A profile that also pays for how a creature moves (natural's survival, locomotion's speed over
 *   a fixed time) scores past it, and a plot marks no goal level for it
 */

/** @typedef {{ total: number } & Record<string, number>} FitnessTerms */

// A definition is composed once per object: an evaluation resolves its
// profile every time, and a worker evaluates thousands with the same one.
const composed = new WeakMap();

/**
 * The fitness of an evaluation that failed, for the run's settings.
 * @param {{ maxSteps: number, fitness?: any, fitnessWeights?: Record<string, number>, task?: string }} simulation
 * @returns {FitnessTerms}
 */
export function failedTerms(simulation) {
  const profile = resolveScoring(simulation.fitness, simulation.task);
  return profile.failed(simulation.fitnessWeights ?? profile.weights, { maxSteps: simulation.maxSteps });
}

/**
 * What an evaluation is scored by: the profile a config names with its
 * task's terms added (lib/fitness/tasks.js). With the default task, the profile itself.
 * @param {Parameters<typeof resolveProfile>[0]} [spec]
 * @param {string} [task]
 * @param {{ file?: string }} [where]
 * @returns {FitnessProfile}
 */
export function resolveScoring(spec, task, { file } = {}) {
  return withTask(resolveProfile(spec, { file }), task);
}

/**
 * The goal level a chart or plot of a run marks: where its elites settle
 * once they reach the goal, or null under a profile that scores past it
 * (natural, locomotion, one of a config file's), where a goal line would
 * mean nothing.
 * @param {{ fitness: Parameters<typeof resolveProfile>[0], task?: string, fitnessWeights: Record<string, number> }} config  resolved
 * @returns {number | null}
 */
export function goalLevelFor(config) {
  const profile = resolveScoring(config.fitness, config.task);
  return profile.goalIsLevel ? profile.goalLevel(config.fitnessWeights) : null;
}

/**
 * The built-in profiles by name. A profile's description here is its config
 * key's too, where it has settings (lib/run/config.js, KeysOf).
 */
export const PROFILES = Object.freeze({
  report: reportProfile,
  natural: naturalProfile,
  /** the locomotion profile (fitness locomotion; lib/fitness/locomotion.js): in a run's config, its settings */
  locomotion: locomotionProfile,
});

/**
 * Profiles kept so that the files that recorded them replay to the bit
 * (lib/run/versions.js): a run may name one, but none is offered.
 */
export const LEGACY_PROFILES = Object.freeze({ 'locomotion-v1': locomotionV1Profile });

/**
 * The profile a config names: a built-in's name, or a user's own definition.
 * @param {string | { name: string, terms: Record<string, number>, endWhenFallen?: boolean }} spec
 * @param {{ file?: string }} [where]
 * @returns {FitnessProfile}
 */
export function resolveProfile(spec = 'report', { file } = {}) {
  if (typeof spec === 'object' && spec !== null && composed.has(spec)) return composed.get(spec);
  if (typeof spec === 'string') {
    if (Object.hasOwn(PROFILES, spec)) return PROFILES[/** @type {keyof typeof PROFILES} */ (spec)];
    if (Object.hasOwn(LEGACY_PROFILES, spec)) return LEGACY_PROFILES[/** @type {keyof typeof LEGACY_PROFILES} */ (spec)];
    throw new ConfigError(`expected one of ${Object.keys(PROFILES).map((k) => JSON.stringify(k)).join(', ')} or a profile definition { name, terms }, found ${brief(spec)}`, { path: 'fitness', file });
  }
  if (spec === null || typeof spec !== 'object' || Array.isArray(spec)) {
    throw new ConfigError(`expected a profile name or { name, terms }, found ${brief(spec)}`, { path: 'fitness', file });
  }
  const { name, terms, endWhenFallen, ...rest } = /** @type {any} */ (spec);
  const extra = Object.keys(rest)[0];
  if (extra) throw new ConfigError('unknown field (known: name, terms, endWhenFallen)', { path: `fitness.${extra}`, file });
  if (typeof name !== 'string' || !name || Object.hasOwn(PROFILES, name) || Object.hasOwn(LEGACY_PROFILES, name)) {
    throw new ConfigError(`expected a name of your own (not ${Object.keys(PROFILES).join(' or ')}), found ${brief(name)}`, { path: 'fitness.name', file });
  }
  if (name.length > LIBRARY_LIMITS.nameLength) {
    throw new ConfigError(`expected at most ${LIBRARY_LIMITS.nameLength} characters (${whose(LIBRARY_LIMITS)}), found ${name.length}`, { path: 'fitness.name', file });
  }
  if (terms === null || typeof terms !== 'object' || Array.isArray(terms)) throw new ConfigError('expected { term: weight }', { path: 'fitness.terms', file });
  const most = LIBRARY_LIMITS.fitnessWeight;
  for (const [t, w] of Object.entries(terms)) {
    // past it, a term's value times its weight, summed, leaves the doubles: a run whose own files are refused
    if (!(typeof w === 'number' && w >= 0 && w <= most)) throw new ConfigError(`expected a weight in [0, ${shown(most)}] (${whose(LIBRARY_LIMITS)}), found ${typeof w === 'number' ? shown(w) : brief(w)}`, { path: `fitness.terms.${briefKey(t)}`, file });
  }
  if (endWhenFallen !== undefined && typeof endWhenFallen !== 'boolean') throw new ConfigError('expected true or false', { path: 'fitness.endWhenFallen', file });
  try {
    const profile = composeProfile({ name, weights: terms, endWhenFallen });
    composed.set(spec, profile);
    return profile;
  } catch (e) {
    if (e instanceof ConfigError) { e.file = file; }
    throw e;
  }
}
