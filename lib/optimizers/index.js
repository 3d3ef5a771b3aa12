// Every optimizer a run can use, behind one ask/tell shape (pycma's and
// evosax's): ask() for chromosomes, tell() their scores (higher is better)
// in the same order, getState() for plain data to continue from. Like
// theirs, an optimizer is blind to the problem: it sees a gene table (ranges
// and kinds), a population size, a random source, scores and, for an
// archive, each individual's descriptor. What the run, its limits and its
// files need to know of one (where its settings sit, what its state holds,
// how large its generations grow) each entry declares in its own file (its
// folder's index.js), so that nothing outside asks for an optimizer by name
// and a new one is that file and its line below.
import { ga } from './ga/index.js';
import { cmaes } from './cmaes/index.js';
import { mapElites } from './map-elites/index.js';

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
 * An optimizer's entry. An entry states its own key and settings' type
 * (`OptimizerEntry<'cmaes', CmaesSettings>`), from which RunConfig's key for
 * them is derived (lib/run/config.js); an entry that leaves them out types
 * its key as any string, and RunConfig gains no key from it.
 * @template {string | null} [Key=string | null]
 * @template [Settings=unknown]
 * @typedef {object} OptimizerEntry
 * @property {string} name
 * @property {string} label  its name in a sentence
 * @property {string} description
 * @property {Key} settingsKey  where a run's config keeps its settings; null: the config's top level
 * @property {typeof import('./ga/genetic-algorithm.js').GA_RUN_SETTINGS} [topLevelSettings]  those top-level settings, their defaults and rules
 * @property {{ defaults: Readonly<Record<string, unknown>>, rules: Readonly<Record<string, import('../support/options.js').Rule>> }} settings
 *   its settings' defaults and rules (each with its spec and help): what resolveSettings checks, or the top-level ones
 * @property {(settings: unknown, where?: { prefix?: string, file?: string }, problem?: any) => Settings} [resolveSettings]
 *   fills and checks its settings; `problem`: what the problem names for them (an archive's measures and default descriptor)
 * @property {string} population  what "the population" a user asks for is
 * @property {string} populationKey  where the config keeps it
 * @property {string | null} stateTag  the `optimizer` its states carry; null: none (the report's GA, from before there were others)
 * @property {boolean} [needsEigen]  it needs `eigen`, a symmetric eigensolver, given by its host
 * @property {boolean} archive  whether it keeps an archive of cells, placed by each individual's descriptor (a run writes it to archive.json)
 * @property {{ limit: import('../support/limits.js').LimitName, why: (genes: number) => string }} [maxGenes]  the key of the limits table that bounds its genes, and why
 * @property {(state: any, settings: any) => number} evaluationsOf  individuals a saved state has been told
 * @property {(settings: any, genes: number, populationSize: number, run?: { evaluations?: number, generations?: number }) => { size: number, path: string, grown?: string }} largestPopulation
 *   the largest generation it can ask for within the run's generations and evaluation budget, the config path that sets it, and how it grows
 * @property {(held: { settings: any, genes: number, largest: number, evaluations: number }) => StateSize} stateSize
 * @property {(problem: OptimizerProblem) => Optimizer} create
 */

// Each entry with its own type, kept for RunConfig's keys to be derived from;
// OPTIMIZERS is the same object, typed for lookup by any name. An entry's
// description here is its config key's too, where the key is its name (KeysOf).
const REGISTERED = Object.freeze({
  ga,
  /** CMA-ES (optimizer cmaes): in a run's config, its settings */
  cmaes,
  'map-elites': mapElites,
});

/** @typedef {typeof REGISTERED} OptimizerRegistry  every entry under its name, each with its own key and settings' type */

/**
 * The registered optimizers, each owning its settings: `settingsKey` is where
 * a run's config keeps them, with `resolveSettings` to fill and check them;
 * the GA's are the config's top-level keys, as in the report
 * (`topLevelSettings`, their defaults and rules).
 * @type {Readonly<Record<string, Readonly<OptimizerEntry>>>}
 */
export const OPTIMIZERS = REGISTERED;

export const OPTIMIZER_NAMES = Object.freeze(Object.keys(OPTIMIZERS));

/**
 * The optimizer whose state this is (a state that names none is the one
 * whose states never did: the report's GA's).
 * @param {{ optimizer?: string }} state
 */
export function optimizerOfState(state) {
  return state.optimizer ?? /** @type {OptimizerEntry} */ (Object.values(OPTIMIZERS).find((o) => o.stateTag === null)).name;
}
