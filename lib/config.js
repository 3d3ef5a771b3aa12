// Run configuration: one defaults object, one merge, one validation with
// exact messages. Numbers are the reference report's where it gives them.
import { ConfigError } from './errors.js';
import { SIMULATION_DEFAULTS } from './simulate.js';
import { DEFAULT_FITNESS_WEIGHTS } from './fitness.js';

/**
 * @typedef {object} RunConfig
 * @property {number} seed            random seed, integer in [0, 2^32)
 * @property {number} generations     generations to run (generation 0 is the random one)
 * @property {number} populationSize  individuals per generation, elites included (20)
 * @property {number} mutationRate    per-gene resampling probability (0.35)
 * @property {number} elites          best-of-run individuals carried over unchanged (1)
 * @property {number} crossoverRate   probability a selected pair is crossed (1)
 * @property {number} timeStep        s (1/60)
 * @property {number} velocityIterations (8)
 * @property {number} positionIterations (3)
 * @property {number} maxSteps        steps per evaluation (1200 = 20 s)
 * @property {number} motorStrength   motor torque scale (see motorTorques)
 * @property {import('./fitness.js').FitnessWeights} fitnessWeights
 * @property {boolean} stopAtGoal     end the run at the first generation whose elite reaches the goal
 */

/** @type {Readonly<RunConfig>} */
export const DEFAULT_CONFIG = Object.freeze({
  seed: 1,
  generations: 300,
  populationSize: 20,
  mutationRate: 0.35,
  elites: 1,
  crossoverRate: 1,
  timeStep: SIMULATION_DEFAULTS.timeStep,
  velocityIterations: SIMULATION_DEFAULTS.velocityIterations,
  positionIterations: SIMULATION_DEFAULTS.positionIterations,
  maxSteps: SIMULATION_DEFAULTS.maxSteps,
  motorStrength: SIMULATION_DEFAULTS.motorStrength,
  fitnessWeights: DEFAULT_FITNESS_WEIGHTS,
  stopAtGoal: false,
});

const int = (min, max = Number.MAX_SAFE_INTEGER) => (v) => Number.isInteger(v) && v >= min && v <= max
  ? null : `expected an integer in [${min}, ${max}]`;
const num = (min, max, { openMin = false } = {}) => (v) => typeof v === 'number' && Number.isFinite(v)
  && (openMin ? v > min : v >= min) && v <= max ? null : `expected a number in ${openMin ? '(' : '['}${min}, ${max}]`;
const bool = (v) => (typeof v === 'boolean' ? null : 'expected true or false');

const RULES = {
  seed: int(0, 0xffffffff),
  generations: int(1),
  populationSize: int(2),
  mutationRate: num(0, 1),
  elites: int(0),
  crossoverRate: num(0, 1),
  timeStep: num(0, 1, { openMin: true }),
  velocityIterations: int(1, 1000),
  positionIterations: int(1, 1000),
  maxSteps: int(1),
  motorStrength: num(0, 1e6, { openMin: true }),
  stopAtGoal: bool,
};
const WEIGHT_RULES = {
  goal: num(0, 1e12, { openMin: true }), backtrack: num(0, 1e12), headContact: num(0, 1e12), time: num(0, 1e12),
};

function check(rules, obj, prefix, file) {
  for (const [k, v] of Object.entries(obj)) {
    const rule = rules[k];
    if (!rule) throw new ConfigError(`unknown option (known: ${Object.keys(rules).join(', ')})`, { path: prefix + k, file });
    const err = rule(v);
    if (err) throw new ConfigError(`${err}, found ${JSON.stringify(v)}`, { path: prefix + k, file });
  }
}

/**
 * Merges options over the defaults and validates the result.
 * @param {Partial<RunConfig>} [options]
 * @param {{ file?: string }} [where]
 * @returns {RunConfig}
 */
export function resolveConfig(options = {}, { file } = {}) {
  const { fitnessWeights = {}, ...rest } = options;
  check({ ...RULES, fitnessWeights: () => null }, rest, '', file);
  if (typeof fitnessWeights !== 'object' || fitnessWeights === null) {
    throw new ConfigError('expected an object', { path: 'fitnessWeights', file });
  }
  check(WEIGHT_RULES, fitnessWeights, 'fitnessWeights.', file);
  const config = { ...DEFAULT_CONFIG, ...rest, fitnessWeights: { ...DEFAULT_FITNESS_WEIGHTS, ...fitnessWeights } };
  if (config.elites >= config.populationSize) {
    throw new ConfigError(`expected fewer elites than the population (${config.populationSize}), found ${config.elites}`, { path: 'elites', file });
  }
  return config;
}

/** The simulation options a config implies. */
export function simulationOptions(config) {
  const { timeStep, velocityIterations, positionIterations, maxSteps, motorStrength, fitnessWeights } = config;
  return { timeStep, velocityIterations, positionIterations, maxSteps, motorStrength, fitnessWeights };
}
