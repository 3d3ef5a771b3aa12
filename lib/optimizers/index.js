// Every optimizer a run can use, behind one ask/tell shape (pycma's and
// evosax's): ask() for chromosomes, tell() their scores (higher is better)
// in the same order, getState() for plain data to continue from. Like
// theirs, an optimizer is blind to the problem: it sees a gene table (ranges
// and kinds), a population size, a random source, scores and, for an
// archive, each individual's descriptor. What the run, its limits and its
// files need to know of one (where its settings sit, what its state holds,
// how large its generations grow) each entry declares here, so that nothing
// outside asks for an optimizer by name.
import { createGeneticAlgorithm, GA_RUN_SETTINGS } from './ga/genetic-algorithm.js';
import { createCmaes, resolveCmaesSettings, CMAES_DEFAULTS, CMAES_RULES } from './cmaes/cmaes.js';
import { createMapElites, resolveMapElitesSettings, MAP_ELITES_DEFAULTS, MAP_ELITES_RULES } from './map-elites/map-elites.js';
import { ConfigError } from '../support/errors.js';
import { shown } from '../support/limits.js';
import { log, pow } from '../math/index.js';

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
 * @property {any} [settings]  the optimizer's own settings (the entry's settingsKey of a run's config)
 * @property {number} [populationSize]  the run's population (the GA's whole one, MAP-Elites' batch; CMA-ES sizes its own)
 * @property {import('./cmaes/cmaes.js').SymmetricEigen} [eigen]  CMA-ES's eigensolver
 * @property {(chromosome: number[], details: any) => number[]} [describe]  an archive's descriptor of an individual
 * @property {number} [qdOffset]   below every score an archive is told (its QD-score counts from it)
 */

/**
 * What an optimizer's saved state holds, for a bound on its size: `numbers`
 * loose numbers, `individuals` whole individuals (a chromosome and its
 * evaluation's details), `overhead` bytes more; with an archive, its `cells`.
 * @typedef {{ numbers: number, individuals: number, overhead?: number, cells?: number, why: string, path: string }} StateSize
 */

/**
 * @typedef {object} OptimizerEntry
 * @property {string} name
 * @property {string} label  its name in a sentence
 * @property {string} description
 * @property {string | null} settingsKey  where a run's config keeps its settings; null: the config's top level
 * @property {typeof GA_RUN_SETTINGS} [topLevelSettings]  those top-level settings, their defaults and rules
 * @property {{ defaults: Readonly<Record<string, unknown>>, rules: Readonly<Record<string, import('../support/options.js').Rule>> }} settings
 *   its settings' defaults and rules (each with its spec and help): what resolveSettings checks, or the top-level ones
 * @property {(settings: unknown, where?: { prefix?: string, file?: string }, problem?: any) => any} [resolveSettings]
 *   fills and checks its settings; `problem`: what the problem names for them (an archive's measures and default descriptor)
 * @property {string} population  what "the population" a user asks for is
 * @property {string} populationKey  where the config keeps it
 * @property {string | null} stateTag  the `optimizer` its states carry; null: none (the report's GA, from before there were others)
 * @property {boolean} [needsEigen]  it needs `eigen`, a symmetric eigensolver, given by its host
 * @property {boolean} archive  whether it keeps an archive of cells, placed by each individual's descriptor (a run writes it to archive.json)
 * @property {{ limit: string, why: (genes: number) => string }} [maxGenes]  the key of the limits table that bounds its genes, and why
 * @property {(state: any, settings: any) => number} evaluationsOf  individuals a saved state has been told
 * @property {(settings: any, genes: number, populationSize: number, run?: { evaluations?: number, generations?: number }) => { size: number, path: string, grown?: string }} largestPopulation
 *   the largest generation it can ask for within the run's generations and evaluation budget, the config path that sets it, and how it grows
 * @property {(held: { settings: any, genes: number, largest: number, evaluations: number }) => StateSize} stateSize
 * @property {(problem: OptimizerProblem) => Optimizer} create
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

/** CMA-ES's first λ (its default, 4 + ⌊3 ln n⌋), as it sizes it. */
const cmaesFirstLambda = (settings, genes) => settings?.populationSize ?? 4 + Math.floor(3 * log(genes));

/** Every generation the run's population. */
const fixedPopulation = (settings, genes, populationSize) => ({ size: populationSize, path: 'populationSize' });

/**
 * The registered optimizers, each owning its settings: `settingsKey` is where
 * a run's config keeps them, with `resolveSettings` to fill and check them;
 * the GA's are the config's top-level keys, as in the report
 * (`topLevelSettings`, their defaults and rules).
 * @type {Readonly<Record<string, Readonly<OptimizerEntry>>>}
 */
export const OPTIMIZERS = Object.freeze({
  ga: Object.freeze({
    name: 'ga', label: 'the GA', settingsKey: null, topLevelSettings: GA_RUN_SETTINGS, settings: GA_RUN_SETTINGS,
    // what "the population" a user asks for is, and where the config keeps it
    population: 'the population, elites included', populationKey: 'populationSize',
    description: "the reference report's genetic algorithm: roulette (or rank, tournament) selection, two-point crossover, uniform resampling",
    stateTag: null,
    archive: false,
    evaluationsOf: (state, settings) => gaEvaluations(state.generation, settings.populationSize, settings.elites),
    largestPopulation: fixedPopulation,
    // the population and the run's elites
    stateSize: ({ settings, genes, largest }) => {
      const kept = largest + Math.min(settings.elites ?? 1, largest);
      return { numbers: 0, individuals: kept, why: `${shown(kept)} individuals of ${genes} genes`, path: 'populationSize' };
    },
    /** @param {OptimizerProblem} problem */
    create: (problem) => createGa(problem),
  }),
  cmaes: Object.freeze({
    name: 'cmaes', label: 'CMA-ES', settingsKey: 'cmaes', resolveSettings: resolveCmaesSettings,
    settings: { defaults: CMAES_DEFAULTS, rules: CMAES_RULES },
    population: 'λ of its first run (default 4 + ⌊3 ln n⌋, n the genes; IPOP doubles it on each restart)', populationKey: 'cmaes.populationSize',
    description: 'CMA-ES with IPOP restarts, in a normalised box with integer handling',
    stateTag: 'cmaes',
    archive: false,
    // a host gives it a symmetric eigensolver (Node: ml-matrix; the static page loads one only then)
    needsEigen: true,
    maxGenes: { limit: 'cmaesDimension', why: (genes) => `its covariance is ${genes} × ${genes}` },
    evaluationsOf: (state) => state.evaluations,
    // The first λ grown by every IPOP restart, but no further than the run
    // can reach: each λ runs a generation at least before the next restart,
    // and a generation starts only while the run has generations and
    // evaluations left, so a restart its predecessors' least cost rules out
    // never comes.
    largestPopulation: (settings, genes, _populationSize, run = {}) => {
      const s = settings ?? {};
      const first = cmaesFirstLambda(s, genes);
      const growth = s.populationGrowth ?? 2;
      const restarts = s.restarts ?? 9;
      const { evaluations = Infinity, generations = Infinity } = run;
      let lambda = first;
      let reached = 0;
      for (let k = 1, spent = first; k <= restarts && k < generations && spent < evaluations; k++) {
        lambda = Math.max(lambda, Math.floor(first * pow(growth, k)));
        spent += lambda;
        reached = k;
      }
      if (reached === restarts) {
        return { size: lambda, path: s.populationSize === undefined ? 'cmaes.restarts' : 'cmaes.populationSize', grown: `CMA-ES's largest population, ${first} × ${growth}^${restarts} after its restarts` };
      }
      const within = reached + 1 >= generations ? `${generations} generations` : `${evaluations} evaluations`;
      return {
        size: lambda,
        path: reached + 1 >= generations ? 'generations' : 'evaluations',
        grown: `CMA-ES's largest population within ${within}, ${first} × ${growth}^${reached} after ${reached} of its ${restarts} restarts`,
      };
    },
    // its covariance and a dozen and a half vectors of the dimension, and a few individuals
    stateSize: ({ genes }) => ({ numbers: genes * genes + 16 * genes, individuals: 4, why: `its covariance, ${genes} × ${genes} numbers`, path: 'optimizer' }),
    /** @param {OptimizerProblem} problem @returns {Optimizer} */
    create: ({ genes, random, state, settings, eigen }) => {
      if (typeof eigen !== 'function') {
        throw new ConfigError('CMA-ES needs a symmetric eigensolver: pass `eigen` to evolve() (skelevo\'s Node entry passes ml-matrix\'s)', { path: 'eigen' });
      }
      return createCmaes({ genes, random, state, settings, eigen });
    },
  }),
  'map-elites': Object.freeze({
    name: 'map-elites', label: 'MAP-Elites', settingsKey: 'mapElites', resolveSettings: resolveMapElitesSettings,
    // its descriptor's default is the problem's (lib/run/descriptors.js)
    settings: { defaults: MAP_ELITES_DEFAULTS, rules: MAP_ELITES_RULES },
    population: 'its batch of new individuals per generation', populationKey: 'populationSize',
    description: 'MAP-Elites: an archive of the best individual in each cell of a behaviour space',
    stateTag: 'map-elites',
    archive: true,
    evaluationsOf: (state) => state.evaluations,
    largestPopulation: fixedPopulation,
    // every cell the run can fill: its genotype, its individual and some keys
    stateSize: ({ settings, genes, evaluations }) => {
      const cells = Math.min(evaluations, settings?.descriptor?.bins?.reduce((a, b) => a * b, 1) ?? 100);
      return { numbers: cells * genes, individuals: cells, overhead: cells * 256, cells, why: `${shown(cells)} cells of ${genes} genes`, path: 'mapElites.descriptor.bins' };
    },
    /** @param {OptimizerProblem} problem @returns {Optimizer} */
    create: ({ genes, random, state, settings, describe, populationSize, qdOffset }) => createMapElites({
      genes, random, state, settings, describe: /** @type {any} */ (describe), batchSize: /** @type {number} */ (populationSize), qdOffset,
    }),
  }),
});

export const OPTIMIZER_NAMES = Object.freeze(Object.keys(OPTIMIZERS));

/**
 * The optimizer whose state this is (a state that names none is the one
 * whose states never did: the report's GA's).
 * @param {{ optimizer?: string }} state
 */
export function optimizerOfState(state) {
  return state.optimizer ?? /** @type {OptimizerEntry} */ (Object.values(OPTIMIZERS).find((o) => o.stateTag === null)).name;
}
