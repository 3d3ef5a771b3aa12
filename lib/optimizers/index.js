// Every optimizer a run can use, behind one ask/tell shape (pycma's and
// evosax's): ask() for chromosomes, tell() their scores (higher is better)
// in the same order, getState() for plain data to continue from. The run
// loop, workers, checkpoints and resume see nothing else.
import { createGeneticAlgorithm, GA_RUN_SETTINGS } from './ga/genetic-algorithm.js';
import { createCmaes, resolveCmaesSettings } from './cmaes/cmaes.js';
import { createMapElites, resolveMapElitesSettings } from './map-elites/map-elites.js';
import { createDescriber } from './map-elites/descriptors.js';
import { genesFor } from '../controllers/open-loop/genes.js';
import { failedTerms } from '../fitness/index.js';
import { ConfigError } from '../support/errors.js';

/**
 * @typedef {object} Optimizer
 * @property {string} name
 * @property {number} generation   the generation the next ask() is for (0-based)
 * @property {number} evaluations  individuals told so far
 * @property {import('./ga/genetic-algorithm.js').Individual[]} elites  the run's best, best first (at least one once told)
 * @property {() => number[][]} ask
 * @property {(scores: ArrayLike<number>, details?: unknown[]) => { generation: number,
 *   evaluated: import('./ga/genetic-algorithm.js').Individual[], elite: import('./ga/genetic-algorithm.js').Individual,
 *   report?: Record<string, number | string> }} tell  `report`: extra fields for this generation's line
 * @property {() => OptimizerState} getState  plain, JSON-safe data
 */

/**
 * What an optimizer's getState() gives and a run resumes from (a checkpoint's
 * `state`): each kind's own, all with the best individual told and the random
 * source's state.
 * @typedef {import('./ga/genetic-algorithm.js').GeneticAlgorithmState
 *   | import('./cmaes/cmaes.js').CmaesState
 *   | import('./map-elites/map-elites.js').MapElitesState} OptimizerState
 */

/**
 * @typedef {object} OptimizerProblem  what every optimizer is built from
 * @property {readonly import('../genome/gene.js').Gene[]} genes  the gene of each chromosome position
 * @property {import('../support/random.js').Random} random
 * @property {any} [state]   a getState() to continue from (random rebuilt from state.random); each
 *   optimizer checks it is its own kind, so it is any here rather than the OptimizerState union
 * @property {any} [settings]  the optimizer's own settings
 * @property {import('./cmaes/cmaes.js').SymmetricEigen} [eigen]  CMA-ES's eigensolver
 * @property {(chromosome: number[], details: any) => number[]} [describe]  MAP-Elites' descriptor
 * @property {number} [batchSize]  MAP-Elites' individuals per generation
 * @property {number} [qdOffset]   MAP-Elites' QD-score offset
 */

/** The GA's evaluations after `generation` generations (generation 0 evaluates everyone, later ones all but the elites). */
const gaEvaluations = (generation, populationSize, elites) => (generation === 0 ? 0 : populationSize + (generation - 1) * (populationSize - elites));

/**
 * The report's GA under the shared shape (it is unchanged: the same draws,
 * the same results).
 * @param {OptimizerProblem} problem
 * @returns {Optimizer}
 */
function createGa({ genes, random, state, settings = {} }) {
  const { populationSize = 20, mutationRate, elites = 1, crossoverRate, selection } = settings;
  const ga = createGeneticAlgorithm({ genes, populationSize, mutationRate, elites, crossoverRate, selection, random, state });
  let evaluations = gaEvaluations(ga.generation, populationSize, elites);
  return {
    name: 'ga',
    get generation() { return ga.generation; },
    get evaluations() { return evaluations; },
    get elites() { return ga.elites; },
    ask: () => ga.ask(),
    tell(scores, details) {
      const told = ga.tell(scores, details);
      evaluations += scores.length;
      return told;
    },
    getState: () => ga.getState(),
  };
}

/**
 * The registered optimizers, each owning its settings: `settingsKey` is where
 * a run's config keeps them, with `resolveSettings` to fill and check them;
 * the GA's are the config's top-level keys, as in the report
 * (`topLevelSettings`, their defaults and rules).
 */
export const OPTIMIZERS = Object.freeze({
  ga: Object.freeze({
    name: 'ga', settingsKey: null, topLevelSettings: GA_RUN_SETTINGS,
    // what "the population" a user asks for is, and where the config keeps it
    population: 'the population, elites included', populationKey: 'populationSize',
    description: "the reference report's genetic algorithm: roulette (or rank, tournament) selection, two-point crossover, uniform resampling",
    /** @param {OptimizerProblem} problem */
    create: (problem) => createGa(problem),
  }),
  cmaes: Object.freeze({
    name: 'cmaes', settingsKey: 'cmaes', resolveSettings: resolveCmaesSettings,
    population: 'λ of its first run (default 4 + ⌊3 ln n⌋, n the genes; IPOP doubles it on each restart)', populationKey: 'cmaes.populationSize',
    description: 'CMA-ES with IPOP restarts, in a normalised box with integer handling',
    /** @param {OptimizerProblem} problem @returns {Optimizer} */
    create: ({ genes, random, state, settings, eigen }) => createCmaes({ genes, random, state, settings, eigen }),
  }),
  'map-elites': Object.freeze({
    name: 'map-elites', settingsKey: 'mapElites', resolveSettings: resolveMapElitesSettings,
    population: 'its batch of new individuals per generation', populationKey: 'populationSize',
    description: 'MAP-Elites: an archive of the best individual in each cell of a behaviour space',
    /** @param {OptimizerProblem} problem @returns {Optimizer} */
    create: ({ genes, random, state, settings, describe, batchSize, qdOffset }) => createMapElites({ genes, random, state, settings, describe, batchSize, qdOffset }),
  }),
});

export const OPTIMIZER_NAMES = Object.freeze(Object.keys(OPTIMIZERS));

/**
 * Individuals a saved state has been told (the GA's state does not count
 * them; its count follows from its generation).
 * @param {import('../run/config.js').RunConfig} config
 * @param {any} state
 */
export function stateEvaluations(config, state) {
  return state.evaluations ?? gaEvaluations(state.generation, config.populationSize, config.elites);
}

/**
 * The optimizer a run's configuration asks for, for a creature.
 * @param {{ config: import('../run/config.js').RunConfig, jointCount: number, random: import('../support/random.js').Random,
 *   state?: OptimizerState, eigen?: import('./cmaes/cmaes.js').SymmetricEigen, genes?: readonly import('../genome/gene.js').Gene[] }} run
 *   genes: the controller's gene table (default: the report's, for jointCount joints)
 * @returns {Optimizer}
 */
export function createRunOptimizer({ config, jointCount, random, state, eigen, genes: table }) {
  const entry = OPTIMIZERS[config.optimizer ?? 'ga'];
  if (!entry) throw new ConfigError(`unknown optimizer (known: ${OPTIMIZER_NAMES.join(', ')})`, { path: 'optimizer' });
  const genes = table ?? genesFor(jointCount);
  if (entry.name === 'ga') {
    return entry.create({ genes, random, state, settings: config });
  }
  if (entry.name === 'cmaes') {
    if (typeof eigen !== 'function') {
      throw new ConfigError('CMA-ES needs a symmetric eigensolver: pass `eigen` to evolve() (skelevo\'s Node entry passes ml-matrix\'s)', { path: 'eigen' });
    }
    return entry.create({ genes, random, state, settings: config.cmaes, eigen });
  }
  const { maxSteps, fitnessWeights } = config;
  return entry.create({
    genes, random, state, settings: config.mapElites,
    describe: createDescriber(config.mapElites.descriptor, { maxSteps, fitnessWeights }),
    batchSize: config.populationSize,
    // The failed fitness is below anything a simulation scores (lib/fitness/).
    qdOffset: failedTerms(config).total,
  });
}
