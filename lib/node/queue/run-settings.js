// A run's settings as a queue worker reads them from Redis: written by
// anyone who can reach that Redis, so checked as a document from outside
// is, against a queue worker's column of the limits table (lib/support/limits.js,
// the studio's numbers). The simulation options must be exactly what a
// valid run configuration implies (simulationOptions), so every number in
// them is checked by the same rules as a run's config; the skeleton is
// validated as a posted one is; and each job's chromosomes are the run's.
import { validateSkeleton } from '../../creature/skeleton.js';
import { resolveConfig, simulationOptions } from '../../run/config.js';
import { limitsFor, whose } from '../../support/limits.js';
import { checkRunLimits } from '../../run/run-limits.js';
import { validateRunChromosome } from '../../run/genes.js';
import { GAIT_MEASURES } from '../../gait/descriptors.js';
import { BODY_MEASURES } from '../../creature/body.js';
import { ConfigError } from '../../support/errors.js';
import { isPlainObject } from '../../support/options.js';
import { PROFILES, LEGACY_PROFILES } from '../../fitness/index.js';

/** @typedef {import('../../fitness/index.js').FitnessProfile} FitnessProfile */

export const QUEUE_LIMITS = limitsFor('queue');

const SIMULATION_KEYS = ['timeStep', 'velocityIterations', 'positionIterations', 'maxSteps', 'motorStrength', 'fitness', 'fitnessWeights', 'task', 'terrainSamples', 'descriptor', 'controller', 'perturbTrain', 'body', 'jointSpeed', 'fitnessSettings'];

/**
 * The run configuration a run's simulation options come from (those that
 * only a run has, its population and generations, are not a worker's).
 * @param {any} sim
 */
function configOf(sim) {
  if (!isPlainObject(sim)) throw new ConfigError('expected an object', { path: 'simulation' });
  const stray = Object.keys(sim).find((k) => !SIMULATION_KEYS.includes(k));
  if (stray) throw new ConfigError(`unknown option (known: ${SIMULATION_KEYS.join(', ')})`, { path: `simulation.${stray}` });
  const { descriptor, controller, perturbTrain, body, fitnessSettings, ...config } = sim;
  // a profile's own settings (the locomotion profile's seconds and Froude number) go back under its key
  if (fitnessSettings !== undefined) {
    const key = typeof config.fitness === 'string' ? (/** @type {Record<string, FitnessProfile | undefined>} */ (PROFILES)[config.fitness] ?? /** @type {Record<string, FitnessProfile | undefined>} */ (LEGACY_PROFILES)[config.fitness])?.settings?.key : undefined;
    if (!key) throw new ConfigError('settings of a profile that has none', { path: 'simulation.fitnessSettings' });
    config[key] = fitnessSettings;
  }
  if (body !== undefined) {
    if (!isPlainObject(body)) throw new ConfigError('expected { mode, range }', { path: 'simulation.body' });
    config.body = body.mode;
    config.bodyRange = body.range;
  }
  if (controller !== undefined) {
    if (!isPlainObject(controller) || typeof controller.kind !== 'string') throw new ConfigError('expected { kind, settings }', { path: 'simulation.controller' });
    config.controller = controller.kind;
    config[controller.kind] = controller.settings;
  }
  if (perturbTrain !== undefined) {
    if (!isPlainObject(perturbTrain)) throw new ConfigError('expected { trials, seed }', { path: 'simulation.perturbTrain' });
    config.perturbTrain = perturbTrain.trials;
    config.seed = perturbTrain.seed;
  }
  if (descriptor !== undefined && !(Array.isArray(descriptor) && descriptor.length <= 8 && descriptor.every((n) => typeof n === 'string' && (Object.hasOwn(GAIT_MEASURES, n) || Object.hasOwn(BODY_MEASURES, n))))) {
    throw new ConfigError('expected at most 8 names of gait or body measures', { path: 'simulation.descriptor' });
  }
  return config;
}

/**
 * @param {any} spec  the run's settings, parsed
 * @returns {{ model: import('../../creature/skeleton.js').SkeletonModel, simulation: object }}
 * @throws {import('../../support/errors.js').SkelevoError}  naming the field that is beyond a limit or wrong
 */
export function checkRunSettings(spec) {
  const model = validateSkeleton(spec.skeleton, { path: 'skeleton', limits: QUEUE_LIMITS });
  const config = resolveConfig(configOf(spec.simulation), { limits: QUEUE_LIMITS, run: false });
  checkRunLimits(model, config, { limits: QUEUE_LIMITS, run: false });
  const { descriptor, ...given } = spec.simulation;
  const { descriptor: _d, ...implied } = simulationOptions(config);
  if (JSON.stringify(given) !== JSON.stringify(implied)) {
    throw new ConfigError('expected the simulation options of a run configuration (each option once, as skelevo writes them)', { path: 'simulation' });
  }
  return { model, simulation: spec.simulation };
}

/**
 * A job's chromosomes, checked against its run: no more than a queue
 * worker evaluates in one job, each one the run's controller's genes.
 * @param {unknown} chromosomes
 * @param {{ model: import('../../creature/skeleton.js').SkeletonModel, simulation: any }} run
 */
export function checkJobChromosomes(chromosomes, { model, simulation }) {
  if (!Array.isArray(chromosomes) || chromosomes.length === 0) throw new ConfigError('expected a list of chromosomes', { path: 'chromosomes' });
  const limit = QUEUE_LIMITS.populationSize;
  if (chromosomes.length > limit) throw new ConfigError(`expected at most ${limit} individuals in one job (${whose(QUEUE_LIMITS)}), found ${chromosomes.length}`, { path: 'chromosomes' });
  const steps = simulation.maxSteps * Math.max(1, simulation.perturbTrain?.trials ?? 0) * (simulation.terrainSamples ?? 1) * chromosomes.length;
  if (steps > QUEUE_LIMITS.stepsPerGeneration) {
    throw new ConfigError(`expected at most ${QUEUE_LIMITS.stepsPerGeneration} steps in one job (${whose(QUEUE_LIMITS)}), found ${steps}`, { path: 'chromosomes' });
  }
  chromosomes.forEach((c, i) => validateRunChromosome(c, model, simulation, { path: `chromosomes[${i}]` }));
}
