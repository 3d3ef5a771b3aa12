// Checks of documents against one profile of the limits table
// (lib/support/limits.js): a skeleton's sizes and counts, a run configuration's
// numbers (the products of both, which need the run's genes, are lib/run/run-limits.js).
// Each check reads every value once, so it is linear in the document's size,
// and each refusal is one line naming the field, the bound and whose it is.
import { LIBRARY_LIMITS, LIMITS, whose, shown } from './limits.js';
import { ConfigError } from './errors.js';

/** @typedef {import('./limits.js').Limits} Limits */
/** @typedef {import('./limits.js').LimitName} LimitName */

const unit = /** @param {LimitName} key */ (key) => (LIMITS[key].unit ? ` ${LIMITS[key].unit}` : '');

/**
 * Why `v` is beyond limit `key`, or null.
 * @param {Limits} limits
 * @param {LimitName} key
 * @param {number} v
 */
export function rangeProblem(limits, key, v) {
  const { min } = LIMITS[key];
  const max = limits[key];
  if (min === undefined) return v <= max ? null : `expected at most ${shown(max)}${unit(key)} (${whose(limits)}), found ${shown(v)}`;
  return v >= min && v <= max ? null : `expected a number in [${min}, ${shown(max)}]${unit(key)} (${whose(limits)}), found ${shown(v)}`;
}

/**
 * Why a time limit (ms) is beyond the table's, or null: a Node timer of more
 * than 2^31 - 1 ms fires at once, so a day is the most.
 * @param {unknown} v
 */
export const timeoutProblem = (v) => (Number.isInteger(v) && /** @type {number} */ (v) >= /** @type {number} */ (LIMITS.timeoutMs.min) && /** @type {number} */ (v) <= LIBRARY_LIMITS.timeoutMs
  ? null : `expected an integer in [${LIMITS.timeoutMs.min}, ${LIBRARY_LIMITS.timeoutMs}] ms`);

/**
 * Checks a schema-valid skeleton document's sizes and counts.
 * @param {any} d
 * @param {Limits} limits
 * @param {(message: string, path: string) => never} fail
 */
export function checkSkeletonLimits(d, limits = LIBRARY_LIMITS, fail) {
  /** @param {LimitName} key @param {number} v @param {string} path */
  const check = (key, v, path) => {
    const problem = rangeProblem(limits, key, v);
    if (problem) fail(problem, path);
  };
  /** @param {LimitName} key @param {unknown} s @param {string} path */
  const text = (key, s, path) => {
    if (typeof s === 'string' && s.length > limits[key]) fail(`expected at most ${limits[key]} characters (${whose(limits)}), found ${s.length}`, path);
  };
  /** @param {number[]} p @param {string} path */
  const point = (p, path) => {
    const c = limits.coordinate;
    if (!(Math.abs(p[0]) <= c && Math.abs(p[1]) <= c)) fail(`expected two numbers within ±${c} m (${whose(limits)}), found [${p.map(shown).join(', ')}]`, path);
  };
  checkBoneCount(d, limits, fail);
  text('nameLength', d.name, 'name');
  text('textLength', d.description, 'description');
  d.bones.forEach(/** @param {{ id: string, parent?: string, from: number[], to: number[], width: number, density?: number, friction?: number }} b @param {number} i */ (b, i) => {
    text('nameLength', b.id, `bones[${i}].id`);
    text('nameLength', b.parent, `bones[${i}].parent`);
    point(b.from, `bones[${i}].from`);
    point(b.to, `bones[${i}].to`);
    check('size', b.width, `bones[${i}].width`);
    const length = Math.hypot(b.to[0] - b.from[0], b.to[1] - b.from[1]);
    // a zero length has its own message (skeleton.js): "from equals to"
    if (length > 0) {
      const problem = rangeProblem(limits, 'size', length);
      if (problem) fail(`its length ${problem.replace(/^expected/, 'is expected to be')}`, `bones[${i}].to`);
    }
    if (b.density !== undefined) check('density', b.density, `bones[${i}].density`);
    if (b.friction !== undefined) check('friction', b.friction, `bones[${i}].friction`);
  });
  check('size', d.head.radius, 'head.radius');
  if (d.head.density !== undefined) check('density', d.head.density, 'head.density');
  if (d.head.friction !== undefined) check('friction', d.head.friction, 'head.friction');
  check('goalDistance', d.goal.distance, 'goal.distance');
  const w = d.world;
  if (!w) return;
  if (w.gravity && !(Math.abs(w.gravity[0]) <= limits.gravity && Math.abs(w.gravity[1]) <= limits.gravity)) {
    fail(`expected two numbers within ±${limits.gravity} m/s² (${whose(limits)}), found [${w.gravity.map(shown).join(', ')}]`, 'world.gravity');
  }
  if (w.groundFriction !== undefined) check('friction', w.groundFriction, 'world.groundFriction');
  const t = w.terrain;
  if (!t) return;
  if (t.start !== undefined && !(Math.abs(t.start) <= limits.coordinate)) {
    fail(`expected a number within ±${limits.coordinate} m (${whose(limits)}), found ${shown(t.start)}`, 'world.terrain.start');
  }
  for (const k of ['amplitude', 'wavelength', 'stepHeight', 'stepDepth', 'width', 'depth', 'height']) {
    if (t[k] !== undefined) check('terrainSize', t[k], `world.terrain.${k}`);
  }
  if (t.difficulty !== undefined) check('terrainDifficulty', t.difficulty, 'world.terrain.difficulty');
  if (Array.isArray(t.points)) {
    if (t.points.length > limits.terrainPoints) fail(`expected at most ${limits.terrainPoints} points (${whose(limits)}), found ${t.points.length}`, 'world.terrain.points');
    t.points.forEach(/** @param {number[]} p @param {number} i */ (p, i) => point(p, `world.terrain.points[${i}]`));
  }
}

/**
 * The bone count alone, before anything else is looked at (a huge skeleton is
 * refused without the work of validating it).
 * @param {any} d  as given
 * @param {Limits} limits
 * @param {(message: string, path: string) => never} fail
 */
export function checkBoneCount(d, limits, fail) {
  const bones = d?.bones;
  if (Array.isArray(bones) && bones.length > limits.bones) fail(`expected at most ${limits.bones} bones (${whose(limits)}), found ${bones.length}`, 'bones');
}

/**
 * Checks a resolved config's single numbers against a profile tighter than
 * the library's (whose bounds are the config's own ranges, in config.js).
 * @param {import('../run/config.js').RunConfig} config
 * @param {Limits} limits
 * @param {{ file?: string, prefix?: string, run?: boolean }} [where]  run: also what only a run has
 *   (population, generations, budget); false for an elite's config, which a replay reads for one simulation
 */
export function checkConfigLimits(config, limits, { file, prefix = '', run = true } = {}) {
  /** @param {string} message @param {string} path @returns {never} */
  const fail = (message, path) => { throw new ConfigError(message, { file, path: prefix + path }); };
  /** @param {LimitName} key @param {number | undefined} v @param {string} [path] */
  const check = (key, v, path = key) => {
    const problem = v === undefined ? null : rangeProblem(limits, key, v);
    if (problem) fail(problem, path);
  };
  check('maxSteps', config.maxSteps);
  const profileName = /** @type {any} */ (config.fitness)?.name;
  if (typeof profileName === 'string' && profileName.length > limits.nameLength) {
    fail(`expected at most ${limits.nameLength} characters (${whose(limits)}), found ${profileName.length}`, 'fitness.name');
  }
  check('iterations', config.velocityIterations, 'velocityIterations');
  check('iterations', config.positionIterations, 'positionIterations');
  check('perturbTrain', config.perturbTrain ?? 0, 'perturbTrain');
  check('terrainSamples', config.terrainSamples);
  const seconds = config.maxSteps * config.timeStep;
  if (seconds > limits.simulatedSeconds * (1 + 1e-12)) {
    fail(`expected at most ${limits.simulatedSeconds} s of simulated time, maxSteps × timeStep (${whose(limits)}), `
      + `found ${config.maxSteps} × ${config.timeStep} s = ${+seconds.toFixed(3)} s`, 'maxSteps');
  }
  if (!run) return;
  check('populationSize', config.populationSize);
  check('populationSize', config.cmaes?.populationSize, 'cmaes.populationSize');
  check('generations', config.generations);
  check('evaluations', config.evaluations);
}

/** Steps of one evaluation: every trial on every terrain sample. */
