// The reference report's GA as an ask/tell strategy: the caller asks for
// chromosomes, evaluates them however it likes (inline, on workers, on other
// machines) and tells their scores back. The strategy never runs physics.
import { randomGenes } from '../../genome/chromosome.js';
import { mutateUniform } from './mutation.js';
import { twoPointCrossover } from './crossover.js';
import { SELECTIONS } from './selection.js';
import { createRandom } from '../../support/random.js';
import { checkOptions, integerIn, numberIn, oneOf, withSpec, seedRule } from '../../support/options.js';
import { ConfigError } from '../../support/errors.js';
import { createAskGuard } from '../ask-tell.js';

/**
 * @typedef {object} Individual
 * @property {number[]} chromosome
 * @property {number} score       what selection maximises (the fitness total, failures capped)
 * @property {number} generation  the generation it was first evaluated in
 * @property {unknown} [details]  whatever the caller passed to tell()
 */

/**
 * The report's settings ("Genetic Algorithm" section): population 20,
 * resampling mutation at 0.35 per gene, one elite, every selected pair crossed.
 */
export const GA_DEFAULTS = Object.freeze({
  populationSize: 20,
  mutationRate: 0.35,
  elites: 1,
  crossoverRate: 1,
  selection: 'roulette',
  seed: 1,
});

/**
 * @typedef {object} GeneticAlgorithmOptions
 * @property {readonly import('../../genome/gene.js').Gene[]} genes  the gene of each position (required; the report's
 *   table for a creature is genesFor(jointCount), lib/controllers/open-loop/genes.js)
 * @property {number} [populationSize]  individuals per generation, elites included (20)
 * @property {number} [mutationRate]    per-gene probability of resampling (0.35)
 * @property {number} [elites]          best-of-run individuals carried over unchanged (1)
 * @property {number} [crossoverRate]   probability that a pair of parents is crossed (1)
 * @property {'roulette' | 'rank' | 'tournament'} [selection]  how parents are picked ('roulette', the report's)
 * @property {import('../../support/random.js').Random} [random]  the random source (default: createRandom(seed))
 * @property {number} [seed]            seeds the default random source (1); ignored with `random`
 * @property {GeneticAlgorithmState} [state]  continue from a saved state (getState()); `random` must
 *   then be rebuilt from state.random
 */

/**
 * @typedef {object} GeneticAlgorithmState  plain data, JSON-safe
 * @property {number} generation   the next generation to ask for
 * @property {Individual[]} population
 * @property {Individual[]} best
 * @property {number[]} random     the random source's state
 */

/**
 * The GA's settings in a run's config, where the report put them (the top
 * level), with their rules: the config, the CLI and the studio take them
 * from here. A run of another optimizer refuses any but the defaults.
 */
export const GA_RUN_SETTINGS = Object.freeze({
  defaults: Object.freeze({ mutationRate: GA_DEFAULTS.mutationRate, elites: GA_DEFAULTS.elites, crossoverRate: GA_DEFAULTS.crossoverRate, selection: GA_DEFAULTS.selection }),
  rules: Object.freeze({
    mutationRate: withSpec(numberIn(0, 1), { description: 'per-gene resampling probability' }),
    // at most the population, whose own bound the run's config sets
    elites: withSpec(integerIn(0), { description: "best-of-run individuals carried over unchanged" }),
    crossoverRate: withSpec(numberIn(0, 1), { description: 'probability a selected pair is crossed' }),
    selection: withSpec(oneOf(Object.keys(SELECTIONS)), { description: 'how parents are picked' }),
  }),
});

/** @type {Record<string, (v: any) => string | null>} each rule reads its option as given */
const RULES = {
  genes: /** @param {unknown} v */ (v) => (Array.isArray(v) && v.length > 0 ? null : 'expected a gene table (an array of genes)'),
  populationSize: integerIn(2),
  ...GA_RUN_SETTINGS.rules,
  seed: seedRule,
  random: (v) => (v && typeof v.next === 'function' && typeof v.getState === 'function' ? null : 'expected a random source (createRandom)'),
  state: (v) => (v && typeof v === 'object' && Array.isArray(v.population) ? null : 'expected a state from getState()'),
};

/**
 * @param {GeneticAlgorithmOptions} options
 */
export function createGeneticAlgorithm(options) {
  const o = checkOptions(RULES, GA_DEFAULTS, options, { required: ['genes'] });
  const { genes, populationSize, mutationRate, elites, crossoverRate, state } = o;
  const draw = () => randomGenes(genes, random);
  const select = SELECTIONS[o.selection];
  if (!(elites < populationSize)) {
    throw new ConfigError(`expected fewer elites than the population (${populationSize}), found ${elites}`, { path: 'elites' });
  }
  const random = o.random ?? createRandom(o.seed);
  let generation = 0;
  /** @type {Individual[]} this generation's whole population, elites first: the breeding pool */
  let population = [];
  /** @type {Individual[]} best of the whole run, best first */
  let best = [];
  /** @type {ReturnType<typeof createAskGuard<{ chromosomes: number[][] }>>} chromosomes handed out by ask() and not yet told */
  const pending = createAskGuard();
  if (state) {
    // A state told its first generation holds a whole population: restored
    // into another size, selection would breed from the wrong pool.
    if ((state.generation > 0 || state.population.length > 0) && state.population.length !== populationSize) {
      throw new ConfigError(`expected the run's population of ${populationSize}, found ${state.population.length}`, { path: 'state.population' });
    }
    ({ generation } = state);
    population = state.population.map(/** @param {Individual} i */ (i) => ({ ...i, chromosome: i.chromosome.slice() }));
    best = state.best.map(/** @param {Individual} i */ (i) => ({ ...i, chromosome: i.chromosome.slice() }));
  }

  /** @param {number} count */
  function breed(count) {
    const scores = population.map((p) => p.score);
    const children = [];
    while (children.length < count) {
      const [i, j] = select(scores, 2, random);
      const [a, b] = random.next() < crossoverRate
        ? twoPointCrossover(population[i].chromosome, population[j].chromosome, random)
        : [population[i].chromosome, population[j].chromosome];
      children.push(mutateUniform(a, mutationRate, random, genes));
      if (children.length < count) children.push(mutateUniform(b, mutationRate, random, genes));
    }
    return children;
  }

  return {
    /** Generation number of the chromosomes the next ask() returns (0-based). */
    get generation() { return generation; },

    /** Best individuals of the run so far, best first (at most `elites`, at least 1 once told). */
    get elites() { return best.slice(); },

    /**
     * The chromosomes to evaluate for the current generation. Elites are not
     * among them: they are carried over with their known score.
     * @returns {number[][]}
     */
    ask() {
      const { chromosomes } = pending.asked(() => ({ chromosomes: generation === 0
        ? Array.from({ length: populationSize }, draw)
        : breed(populationSize - best.slice(0, elites).length) }));
      return chromosomes.map((c) => c.slice());
    },

    /**
     * Scores for the chromosomes of the last ask(), in the same order.
     * `details`, if given, is kept on each individual (as `details`) so the
     * caller can recover e.g. the fitness terms of the elite.
     * @param {ArrayLike<number>} scores
     * @param {unknown[]} [details]
     * @returns {{ generation: number, evaluated: Individual[], elite: Individual }}
     */
    tell(scores, details) {
      const evaluated = pending.told(scores).chromosomes.map((chromosome, k) => ({ chromosome, score: scores[k], generation, details: details?.[k] }));
      population = [...best.slice(0, elites), ...evaluated];
      // Stable sort: among equals the earlier-found individual stays ahead, so
      // ties resolve the same way on every run.
      best = [...best, ...evaluated].sort((x, y) => y.score - x.score).slice(0, Math.max(1, elites));
      const told = { generation, evaluated, elite: best[0] };
      generation += 1;
      return told;
    },

    /**
     * Plain-data snapshot of the strategy between generations (for
     * checkpoints): createGeneticAlgorithm({ ..., state, random: fromState(state.random) })
     * continues exactly where this one is.
     * @returns {GeneticAlgorithmState}
     */
    getState() {
      pending.idle();
      return { generation, population, best, random: random.getState() };
    },
  };
}
