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
//   Redis sends. The studio's, where the worker has the number at all: a
//   row says `queue: null` where it does not, and nothing else of the queue.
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
 * @property {string} why    why it is bounded there (what went wrong past it, or what it costs)
 * @property {string} [unit]  of the bound, in messages ("m", "steps")
 * @property {number} [min]   the smallest value allowed, every profile
 * @property {number | null} library
 * @property {number | 'cores' | null} studio  'cores': the machine's core count, found when the studio starts
 * @property {number | null} queue
 */

/**
 * A row as the table states it: a queue worker keeps the studio's bound, so
 * a row names the queue only where the worker never sees the number (null).
 * @typedef {Omit<Limit, 'queue'> & { queue?: null }} LimitRow
 */

/**
 * @template {Record<string, LimitRow>} T
 * @param {T} rows
 * @returns {Readonly<Record<keyof T, Readonly<Limit>>>}
 */
const withQueueBounds = (rows) => /** @type {Readonly<Record<keyof T, Readonly<Limit>>>} */ (Object.freeze(Object.fromEntries(Object.entries(rows)
  .map(([name, row]) => [name, { ...row, queue: row.queue === null || typeof row.studio !== 'number' ? null : row.studio }]))));

/** Why a product is bounded. */
const PRODUCT = 'no single limit bounds the product of the others';

// each row a LimitRow, and its names the only ones a profile's bounds have (a key misspelt is a type error)
const TABLE = /** @satisfies {Record<string, LimitRow>} */ ({
  documentBytes: { what: 'bytes of one JSON document: a skeleton, elite or config file, a request body, a run\'s settings in Redis', why: 'a document is read and parsed whole: 64 MiB is many times a 1,000-bone skeleton; 2 MiB, what a page posts', unit: 'bytes', library: 64 * MiB, studio: 2 * MiB },
  checkpointBytes: { what: 'bytes of what a run saves to resume from (checkpoint.json, a MAP-Elites run\'s archive.json), read whole: a run that could save more is refused before it starts', why: 'the largest file read whole, under V8\'s 512 MiB string (a parse holds the text and the value at once)', unit: 'bytes', library: 256 * MiB, studio: 256 * MiB, queue: null },
  linesBytes: { what: 'bytes of a run\'s generations.jsonl or elites.jsonl read whole (a film\'s elites); resume, plot and the studio read any length a line at a time', why: 'what is read whole is held in memory: only a film reads its lines so; resume, plot and the studio read a line at a time', unit: 'bytes', library: 256 * MiB, studio: 256 * MiB, queue: null },
  jsonDepth: { what: 'levels of arrays and objects nested in one JSON document or line (the deepest skelevo writes has 8)', why: 'JSON.parse reads any depth, but stringify, the schema check and every walk recurse: a million levels overflowed their stack', unit: 'levels', library: 64, studio: 64 },
  nameLength: { what: 'characters of a skeleton\'s name or a bone\'s id', why: 'a name is shown in one line, in lists and charts, and becomes part of a file name', unit: 'characters', library: 1000, studio: 200 },
  fitnessWeight: { what: 'a fitness term\'s weight, in a profile of one\'s own or in fitnessWeights (a term times it stays a finite double, summed)', why: 'a term times its weight, summed, stays a finite double: weights of 1e308 made a fitness of Infinity, which its own run then could not read', library: 1e12, studio: 1e12 },
  textLength: { what: 'characters of a skeleton\'s description', why: 'a description is shown, never simulated', unit: 'characters', library: 100_000, studio: 10_000 },
  bones: { what: 'bones of a skeleton (the bodies are the bones and the head)', why: 'every bone is a body and a joint, simulated at every step', unit: 'bones', library: 1000, studio: 64 },
  coordinate: { what: 'how far from 0 the x and y of every point may be: bone ends, polyline points, the terrain\'s start', why: 'the engines compute in single precision: past 1 km a step loses the millimetres a creature moves by', unit: 'm', library: 1000, studio: 1000 },
  size: { what: 'a bone\'s width and length, the head\'s radius', why: 'below 1 mm no engine makes a body (Box2D keeps 5 mm apart); a width of 5e-324 made every evaluation an explosion', unit: 'm', min: 0.001, library: 100, studio: 100 },
  goalDistance: { what: 'goal.distance', why: 'a goal 5e-324 m away made a fitness of NaN', unit: 'm', min: 0.01, library: 1000, studio: 1000 },
  density: { what: 'bone and head density', why: 'a density of 1e300 made every evaluation an explosion', unit: 'kg/m²', min: 0.001, library: 1000, studio: 1000 },
  friction: { what: 'bone, head and ground friction', why: 'a coefficient past 100 means nothing more to a contact', min: 0, library: 100, studio: 100 },
  gravity: { what: 'how far from 0 each component of world.gravity may be', why: 'a gravity of 1e308 made every evaluation an explosion', unit: 'm/s²', library: 1000, studio: 1000 },
  terrainSize: { what: 'the sizes of generated terrain (amplitude, wavelength, step height and depth, pit and stump sizes)', why: 'a feature under 1 mm is none; past 100 m, no creature meets it', unit: 'm', min: 0.001, library: 100, studio: 100 },
  terrainDifficulty: { what: 'a course\'s difficulty', why: 'it scales the course\'s features, which must stay within terrainSize', min: 0.001, library: 100, studio: 100 },
  terrainPoints: { what: 'points of the ground: a polyline\'s, or those a generated terrain needs from its start to past the goal', why: 'the ground is built of them, for every evaluation; start: -1e308 once asked for 10^300', unit: 'points', library: 200_000, studio: 20_000 },
  groundDensity: { what: 'segments of the ground and its obstacles within 0.1 m of one x (the engines fatten every box by 0.1 m): the most a body there meets every step', why: 'a body meets every segment near it at every step: 19,999 walls at one x made the engine pair each with every other, and trap; the studio\'s 16 keep a ground within about twice the cost of any of its points (a point every 5 mm cost 2 to 4 times one every 5 cm)', unit: 'segments', library: 1000, studio: 16 },
  worldPairs: { what: 'pairs of shapes (ground segments, obstacles, the creature\'s bodies) whose fattened boxes overlap in x: what the physics pairs as it builds a world', why: 'the engine pairs them as it builds the world: 2.98 s at 9,001 stacked walls, and a trap (its memory run out, its heap corrupt) at 20,000', unit: 'pairs', library: 10_000_000, studio: 400_000 },
  timeStep: { what: 'timeStep', why: 'below 0.1 ms no step moves a body; past 1 s the physics explodes', unit: 's', min: 1e-4, library: 1, studio: 1 },
  maxSteps: { what: 'maxSteps, the steps of one simulation', why: 'one simulation\'s length; the studio\'s 12,000 are 200 s at 60 Hz, and its replies wait on them', unit: 'steps', library: 1_000_000, studio: 12_000 },
  simulatedSeconds: { what: 'maxSteps × timeStep, the simulated time of one simulation (a GIF has a frame for every 1/fps s of it: 1/30 s by default, 1/50 s at most)', why: 'a replay records, and a GIF draws, every moment of it', unit: 's', library: 1_000_000, studio: 200 },
  iterations: { what: 'velocityIterations and positionIterations (each multiplies the cost of every step)', why: 'each multiplies the cost of every step', library: 1000, studio: 100 },
  perturbTrain: { what: 'perturbTrain, the disturbed trials of each evaluation (and of replay --perturb-trials)', why: 'each trial is a simulation; a billion drew a billion disturbances and aborted the process', unit: 'trials', library: 1000, studio: 100 },
  terrainSamples: { what: 'terrainSamples, the terrain seeds of each evaluation', why: 'each sample is a simulation of every evaluation', unit: 'samples', library: 64, studio: 16 },
  populationSize: { what: 'individuals of a generation (CMA-ES: of its first run); queue: of one job', why: 'every individual is simulated each generation, and saved in the checkpoint', unit: 'individuals', library: 100_000, studio: 1000 },
  generations: { what: 'generations of a run', why: 'a run\'s length, and its history\'s', unit: 'generations', library: 100_000_000, studio: 100_000, queue: null },
  evaluations: { what: 'evaluations, a run\'s budget', why: 'a run\'s length', unit: 'evaluations', library: 1e10, studio: 10_000_000, queue: null },
  stepsPerEvaluation: { what: 'maxSteps × trials × terrain samples: the steps of one evaluation', why: PRODUCT, unit: 'steps', library: 1e9, studio: 1_200_000 },
  stepsPerGeneration: { what: 'steps of one evaluation × the largest population (CMA-ES: after the restarts its generations and evaluation budget leave room for): the steps of one generation; queue: of one job', why: PRODUCT, unit: 'steps', library: 1e12, studio: 12_000_000 },
  stepsPerRun: { what: 'steps of one evaluation × the evaluations a run may make (its budget, or generations × population)', why: PRODUCT, unit: 'steps', library: 1e15, studio: 1e10, queue: null },
  bodySteps: { what: 'maxSteps × bodies: what one simulation records (measurements, a replay\'s trajectory)', why: 'a simulation records every body at every step, in memory', unit: 'body-steps', library: 20_000_000, studio: 1_000_000 },
  populationGenes: { what: 'the largest population × genes per individual: the chromosomes of one generation', why: 'the chromosomes of a generation are held in memory, sent to threads and saved', unit: 'genes', library: 20_000_000, studio: 1_000_000 },
  cmaesDimension: { what: 'genes per individual with CMA-ES (its covariance is n × n, decomposed every few generations)', why: 'CMA-ES\'s covariance is n × n numbers, decomposed every few generations, and saved', unit: 'genes', library: 2000, studio: 1000, queue: null },
  timeoutMs: { what: 'an evaluation\'s time limit (--eval-timeout) and a queue job\'s lock (--lock-duration)', why: 'a Node timer of more than 2^31 − 1 ms fires at once', unit: 'ms', min: 1, library: 86_400_000, studio: 86_400_000 },
  liveRuns: { what: 'runs going at once in one studio (default: the machine\'s cores); more get a 503', why: 'each live run shares the studio\'s threads', unit: 'runs', library: null, studio: 'cores', queue: null },
  requestMs: { what: 'ms a client may take to send a whole request (headers: 10 s); then 408', why: 'a client that sends slowly holds a connection meanwhile', unit: 'ms', library: null, studio: 30_000, queue: null },
});

/** @typedef {keyof typeof TABLE} LimitName */

/** Every limit, by name. @type {Readonly<Record<LimitName, Readonly<Limit>>>} */
export const LIMITS = withQueueBounds(TABLE);

/** The profiles, library first. */
export const LIMIT_PROFILES = Object.freeze(/** @type {LimitProfile[]} */ (['library', 'studio', 'queue']));

/**
 * @typedef {Readonly<Record<LimitName, number>> & { readonly profile: LimitProfile }} Limits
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

/** Whose limit a message names. @param {Limits} limits */
export const whose = (limits) => ({ library: "skelevo's limit", studio: "the studio's limit", queue: "a queue worker's limit" })[limits.profile];

/** A number as a message shows it: 12000, 1.2e+7 for the big ones. @param {number} n */
export const shown = (n) => (Math.abs(n) >= 1e7 && Number.isFinite(n) ? n.toExponential().replace('e+', 'e') : String(n));
