// The hard limits on every number a user can give skelevo, in one table,
// after SQLite's SQLITE_LIMIT_*: each is a documented bound, enforced where
// the document that holds it is checked. A limit has a bound per profile:
//
// - library: the library and the CLI. Generous: a user pays for their own
//   CPU, so these only keep a document from crashing the process (a typed
//   array too large to allocate, a terrain of 10^300 points, infinities in
//   the physics).
// - studio: `skelevo studio`, a shared server whose replies wait on its
//   simulations. Far above the defaults and the presets.
// - queue: `skelevo worker`, which evaluates whatever any client of its
//   Redis sends. The studio's, where the worker has the number at all.
//
// `min` is the same for every profile: below it a size, a density or a
// time step is not a body the physics can simulate. A bound of null means
// that the profile never sees the number (a queue worker is told no
// generation count). The products (steps × population × trials, ...) bound
// the work one evaluation, one generation and one run can ask for, which no
// single limit does. Every check against this table is linear in the size
// of the document checked (lib/support/limit-checks.js).

const MiB = 1024 * 1024;

/**
 * @typedef {'library' | 'studio' | 'queue'} LimitProfile
 */

/**
 * @typedef {object} Limit
 * @property {string} what   what is bounded, as docs/limits.md's table says it
 * @property {string} [unit]  of the bound, in messages ("m", "steps")
 * @property {number} [min]   the smallest value allowed, every profile
 * @property {number | null} library
 * @property {number | 'cores' | null} studio  'cores': the machine's core count, found when the studio starts
 * @property {number | null} queue
 */

/** @type {Readonly<Record<string, Readonly<Limit>>>} */
export const LIMITS = Object.freeze({
  documentBytes: { what: 'bytes of one JSON document: a skeleton, elite, config or checkpoint file, a request body, a run\'s settings in Redis', unit: 'bytes', library: 64 * MiB, studio: 2 * MiB, queue: 2 * MiB },
  checkpointBytes: { what: 'bytes of what a run saves to resume from (checkpoint.json, a MAP-Elites run\'s archive.json), read whole: a run that could save more is refused before it starts', unit: 'bytes', library: 256 * MiB, studio: 256 * MiB, queue: null },
  linesBytes: { what: 'bytes of a run\'s generations.jsonl or elites.jsonl read whole (a film\'s elites); resume, plot and the studio read any length a line at a time', unit: 'bytes', library: 256 * MiB, studio: 256 * MiB, queue: null },
  jsonDepth: { what: 'levels of arrays and objects nested in one JSON document or line (the deepest skelevo writes has 8)', unit: 'levels', library: 64, studio: 64, queue: 64 },
  nameLength: { what: 'characters of a skeleton\'s name or a bone\'s id', unit: 'characters', library: 1000, studio: 200, queue: 200 },
  fitnessWeight: { what: 'a fitness term\'s weight, in a profile of one\'s own or in fitnessWeights (a term times it stays a finite double, summed)', library: 1e12, studio: 1e12, queue: 1e12 },
  textLength: { what: 'characters of a skeleton\'s description', unit: 'characters', library: 100_000, studio: 10_000, queue: 10_000 },
  bones: { what: 'bones of a skeleton (the bodies are the bones and the head)', unit: 'bones', library: 1000, studio: 64, queue: 64 },
  coordinate: { what: 'how far from 0 the x and y of every point may be: bone ends, polyline points, the terrain\'s start', unit: 'm', library: 1000, studio: 1000, queue: 1000 },
  size: { what: 'a bone\'s width and length, the head\'s radius', unit: 'm', min: 0.001, library: 100, studio: 100, queue: 100 },
  goalDistance: { what: 'goal.distance', unit: 'm', min: 0.01, library: 1000, studio: 1000, queue: 1000 },
  density: { what: 'bone and head density', unit: 'kg/m²', min: 0.001, library: 1000, studio: 1000, queue: 1000 },
  friction: { what: 'bone, head and ground friction', min: 0, library: 100, studio: 100, queue: 100 },
  gravity: { what: 'how far from 0 each component of world.gravity may be', unit: 'm/s²', library: 1000, studio: 1000, queue: 1000 },
  terrainSize: { what: 'the sizes of generated terrain (amplitude, wavelength, step height and depth, pit and stump sizes)', unit: 'm', min: 0.001, library: 100, studio: 100, queue: 100 },
  terrainDifficulty: { what: 'a course\'s difficulty', min: 0.001, library: 100, studio: 100, queue: 100 },
  terrainPoints: { what: 'points of the ground: a polyline\'s, or those a generated terrain needs from its start to past the goal', unit: 'points', library: 200_000, studio: 20_000, queue: 20_000 },
  groundDensity: { what: 'segments of the ground and its obstacles within 0.1 m of one x (the engines fatten every box by 0.1 m): the most a body there meets every step', unit: 'segments', library: 1000, studio: 50, queue: 50 },
  worldPairs: { what: 'pairs of shapes (ground segments, obstacles, the creature\'s bodies) whose fattened boxes overlap in x: what the physics pairs as it builds a world', unit: 'pairs', library: 10_000_000, studio: 1_000_000, queue: 1_000_000 },
  timeStep: { what: 'timeStep', unit: 's', min: 1e-4, library: 1, studio: 1, queue: 1 },
  maxSteps: { what: 'maxSteps, the steps of one simulation', unit: 'steps', library: 1_000_000, studio: 12_000, queue: 12_000 },
  simulatedSeconds: { what: 'maxSteps × timeStep, the simulated time of one simulation (a GIF has a frame for every 1/20 s of it)', unit: 's', library: 1_000_000, studio: 200, queue: 200 },
  iterations: { what: 'velocityIterations and positionIterations (each multiplies the cost of every step)', library: 1000, studio: 100, queue: 100 },
  perturbTrain: { what: 'perturbTrain, the disturbed trials of each evaluation (and of replay --perturb-trials)', unit: 'trials', library: 1000, studio: 100, queue: 100 },
  terrainSamples: { what: 'terrainSamples, the terrain seeds of each evaluation', unit: 'samples', library: 64, studio: 16, queue: 16 },
  populationSize: { what: 'individuals of a generation (CMA-ES: of its first run); queue: of one job', unit: 'individuals', library: 100_000, studio: 1000, queue: 1000 },
  generations: { what: 'generations of a run', unit: 'generations', library: 100_000_000, studio: 100_000, queue: null },
  evaluations: { what: 'evaluations, a run\'s budget', unit: 'evaluations', library: 1e10, studio: 10_000_000, queue: null },
  stepsPerEvaluation: { what: 'maxSteps × trials × terrain samples: the steps of one evaluation', unit: 'steps', library: 1e9, studio: 1_200_000, queue: 1_200_000 },
  stepsPerGeneration: { what: 'steps of one evaluation × the largest population (CMA-ES: after its restarts): the steps of one generation; queue: of one job', unit: 'steps', library: 1e12, studio: 12_000_000, queue: 12_000_000 },
  stepsPerRun: { what: 'steps of one evaluation × the evaluations a run may make (its budget, or generations × population)', unit: 'steps', library: 1e15, studio: 1e10, queue: null },
  bodySteps: { what: 'maxSteps × bodies: what one simulation records (measurements, a replay\'s trajectory)', unit: 'body-steps', library: 20_000_000, studio: 1_000_000, queue: 1_000_000 },
  populationGenes: { what: 'the largest population × genes per individual: the chromosomes of one generation', unit: 'genes', library: 20_000_000, studio: 1_000_000, queue: 1_000_000 },
  cmaesDimension: { what: 'genes per individual with CMA-ES (its covariance is n × n, decomposed every few generations)', unit: 'genes', library: 2000, studio: 1000, queue: null },
  timeoutMs: { what: 'an evaluation\'s time limit (--eval-timeout) and a queue job\'s lock (--lock-duration)', unit: 'ms', min: 1, library: 86_400_000, studio: 86_400_000, queue: 86_400_000 },
  liveRuns: { what: 'runs going at once in one studio (default: the machine\'s cores); more get a 503', unit: 'runs', library: null, studio: 'cores', queue: null },
  requestMs: { what: 'ms a client may take to send a whole request (headers: 10 s); then 408', unit: 'ms', library: null, studio: 30_000, queue: null },
});

/** The profiles, library first. */
export const LIMIT_PROFILES = Object.freeze(/** @type {LimitProfile[]} */ (['library', 'studio', 'queue']));

/**
 * @typedef {Readonly<Record<string, number>> & { profile: LimitProfile }} Limits
 *   one profile's bounds, by limit name (a bound a profile does not have is Infinity)
 */

const byProfile = new Map();

/**
 * One profile's bounds.
 * @param {LimitProfile} [profile]  'library' unless given
 * @returns {Limits}
 */
export function limitsFor(profile = 'library') {
  if (!LIMIT_PROFILES.includes(profile)) throw new TypeError(`unknown limit profile "${profile}" (known: ${LIMIT_PROFILES.join(', ')})`);
  let limits = byProfile.get(profile);
  if (!limits) {
    limits = Object.freeze({
      profile,
      ...Object.fromEntries(Object.entries(LIMITS).map(([k, l]) => [k, typeof l[profile] === 'number' ? l[profile] : Infinity])),
    });
    byProfile.set(profile, limits);
  }
  return /** @type {Limits} */ (limits);
}

/** The library's bounds, the default wherever none are given. */
export const LIBRARY_LIMITS = limitsFor('library');

/** Whose limit a message names. */
export const whose = (limits) => ({ library: "skelevo's limit", studio: "the studio's limit", queue: "a queue worker's limit" })[limits.profile];

/** A number as a message shows it: 12000, 1.2e+7 for the big ones. */
export const shown = (n) => (Math.abs(n) >= 1e7 && Number.isFinite(n) ? n.toExponential().replace('e+', 'e') : String(n));
