// The report's GA as a registered optimizer (lib/optimizers/index.js): its
// settings sit at the config's top level, where the report put them.
import { createGeneticAlgorithm, GA_RUN_SETTINGS } from './genetic-algorithm.js';
import { defineOptimizer } from '../define.js';
import { shown } from '../../support/limits.js';

/**
 * The GA's evaluations after `generation` generations (generation 0 evaluates everyone, later ones all but the elites).
 * @param {number} generation @param {number} populationSize @param {number} elites
 * @returns {number}
 */
const gaEvaluations = (generation, populationSize, elites) => (generation === 0 ? 0 : populationSize + (generation - 1) * (populationSize - elites));

/**
 * The report's GA under the shared shape (it is unchanged: the same draws,
 * the same results).
 * @param {import('../index.js').OptimizerProblem} problem
 * @returns {import('../index.js').Optimizer}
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

/** @type {Readonly<import('../index.js').OptimizerEntry<null>>} */
export const ga = defineOptimizer({
  name: 'ga', label: 'the GA', settingsKey: null, topLevelSettings: GA_RUN_SETTINGS, settings: GA_RUN_SETTINGS,
  // what "the population" a user asks for is, and where the config keeps it
  population: 'the population, elites included', populationKey: 'populationSize',
  description: "the reference report's genetic algorithm: roulette (or rank, tournament) selection, two-point crossover, uniform resampling",
  // its states name no optimizer: the report's, from before there were others
  stateTag: null,
  evaluationsOf: (state, settings) => gaEvaluations(state.generation, settings.populationSize, settings.elites),
  // the population and the run's elites
  stateSize: ({ settings, genes, largest }) => {
    const kept = largest + Math.min(settings.elites ?? 1, largest);
    return { numbers: 0, individuals: kept, why: `${shown(kept)} individuals of ${genes} genes`, path: 'populationSize' };
  },
  /** @param {import('../index.js').OptimizerProblem} problem */
  create: (problem) => createGa(problem),
});
