// The optimizer a run's config asks for, built for its creature: the run
// knows the problem (the chromosome's genes, the behaviour measures, the
// failed fitness) and hands each optimizer only what its registry entry
// takes (lib/optimizers/index.js), which knows nothing of creatures.
import { OPTIMIZERS, OPTIMIZER_NAMES } from '../optimizers/index.js';
import { genesFor } from '../controllers/open-loop/genes.js';
import { failedTerms } from '../fitness/index.js';
import { createDescriber } from './descriptors.js';
import { ConfigError } from '../support/errors.js';
import { DEFAULT_CONFIG } from './config.js';

/**
 * The registry entry of a run's optimizer.
 * @param {{ optimizer?: string }} config
 */
export function optimizerEntry(config) {
  const entry = OPTIMIZERS[config.optimizer ?? DEFAULT_CONFIG.optimizer];
  if (!entry) throw new ConfigError(`unknown optimizer (known: ${OPTIMIZER_NAMES.join(', ')})`, { path: 'optimizer' });
  return entry;
}

/**
 * A run's settings of its optimizer: its own key's, or (the GA's) the config itself.
 * @param {import('../optimizers/index.js').OptimizerEntry} entry
 * @param {Record<string, any>} config
 */
export const optimizerSettings = (entry, config) => (entry.settingsKey ? config[entry.settingsKey] : config);

/**
 * Individuals a saved state has been told.
 * @param {import('./config.js').RunConfig} config
 * @param {any} state
 */
export function stateEvaluations(config, state) {
  const entry = optimizerEntry(config);
  return entry.evaluationsOf(state, optimizerSettings(entry, config));
}

/**
 * The optimizer a run's configuration asks for, for a creature.
 * @param {{ config: import('./config.js').RunConfig, jointCount: number, random: import('../support/random.js').Random,
 *   state?: import('../optimizers/index.js').OptimizerState, eigen?: import('../optimizers/cmaes/cmaes.js').SymmetricEigen,
 *   genes?: readonly import('../genome/gene.js').Gene[] }} run
 *   genes: the chromosome's gene table (default: the report's, for jointCount joints)
 * @returns {import('../optimizers/index.js').Optimizer}
 */
export function createRunOptimizer({ config, jointCount, random, state, eigen, genes }) {
  const entry = optimizerEntry(config);
  const settings = optimizerSettings(entry, config);
  return entry.create({
    genes: genes ?? genesFor(jointCount), random, state, settings, eigen, populationSize: config.populationSize,
    ...(entry.archive ? {
      describe: createDescriber(settings.descriptor, { maxSteps: config.maxSteps, fitnessWeights: config.fitnessWeights }),
      // The failed fitness is below anything a simulation scores (lib/fitness/).
      qdOffset: failedTerms(config).total,
    } : {}),
  });
}
