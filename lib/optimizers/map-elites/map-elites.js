// MAP-Elites (Mouret & Clune 2015, "Illuminating search spaces by mapping
// elites") as an ask/tell strategy: a grid archive keeps the best individual
// of each cell of a behaviour space, emitters propose children of archived
// elites, a scheduler joins the two (pyribs' split). One run returns many
// different good individuals, not one.
//
// It starts with `initialEvaluations` uniform random individuals, then asks
// for batches of children. Every batch is one "generation" of the run loop.
/** @typedef {import('./archive.js').GridArchive} GridArchive */
/** @typedef {import('./archive.js').ArchiveEntry} ArchiveEntry */
/** @typedef {import('./archive.js').ArchiveState} ArchiveState */
/** @typedef {import('./archive.js').DescriptorSpec} DescriptorSpec */
import { createRandom } from '../../support/random.js';
import { checkOptions, integerIn, numberIn, withSpec, plainObject, seedRule } from '../../support/options.js';
import { ConfigError } from '../../support/errors.js';
import { createGeneSpace } from '../../genome/gene-space.js';
import { createGridArchive } from './archive.js';
import { createIsoLineEmitter, randomGenotypes } from './emitters.js';
import { createScheduler } from './scheduler.js';
import { checkDescriptorSpec } from './descriptor-spec.js';
import { createAskGuard } from '../ask-tell.js';

/**
 * @typedef {object} MapElitesSettings  the run's `mapElites` settings (config.mapElites)
 * @property {DescriptorSpec} descriptor  the behaviour space
 * @property {number} initialEvaluations  uniform random individuals before any child
 * @property {number} isoSigma   isotropic mutation, as a share of each gene's range
 * @property {number} lineSigma  mutation along the line between two elites
 */

/**
 * The defaults of every setting but the behaviour space, which is the
 * problem's (a run's default is lib/run/descriptors.js's DEFAULT_DESCRIPTOR).
 * @type {Readonly<Omit<MapElitesSettings, 'descriptor'>>}
 */
export const MAP_ELITES_DEFAULTS = Object.freeze({
  // Five batches of the default 20: a spread of random gaits to breed from,
  // and under 2 % of a 6,000-evaluation budget.
  initialEvaluations: 100,
  isoSigma: 0.05,
  // Vassiliades & Mouret's σ_line.
  lineSigma: 0.2,
});

/** Rules for the settings; the descriptor is checked by checkDescriptorSpec. */
export const MAP_ELITES_RULES = Object.freeze({
  // its fields are checked by checkDescriptorSpec, against the problem's measures: the spec says their shape
  descriptor: withSpec((v) => (v && typeof v === 'object' ? null : 'expected { names, ranges, bins }'), {
    type: 'object',
    additionalProperties: false,
    required: ['names', 'bins'],
    properties: {
      names: { type: 'array', items: { type: 'string' }, minItems: 1, maxItems: 8 },
      ranges: { type: 'array', items: { type: 'array', items: { type: 'number' }, minItems: 2, maxItems: 2 } },
      bins: { type: 'array', items: { type: 'integer', minimum: 1 } },
    },
    description: 'the behaviour space: measure names, their ranges and bins per measure',
  }),
  initialEvaluations: withSpec(integerIn(1), { description: 'uniform random individuals before any child' }),
  isoSigma: withSpec(numberIn(0, 10), { description: "isotropic mutation, as a share of each gene's range" }),
  lineSigma: withSpec(numberIn(0, 10), { description: 'mutation along the line between two elites' }),
});

/**
 * @param {unknown} [settings]
 * @param {{ prefix?: string, file?: string }} [where]
 * @param {{ measures?: import('./descriptor-spec.js').MeasureCatalogue, descriptor?: DescriptorSpec }} [problem]
 *   what the problem names: the measures a descriptor may use (without them, any names, and ranges
 *   required) and the descriptor a run that names none gets (without it, one is required)
 * @returns {MapElitesSettings}
 */
export function resolveMapElitesSettings(settings, { prefix = '', file } = {}, { measures, descriptor } = {}) {
  // the descriptor first, as every config.json has recorded it
  const s = checkOptions(MAP_ELITES_RULES, { descriptor, ...MAP_ELITES_DEFAULTS }, settings, { prefix, file, required: ['descriptor'] });
  s.descriptor = checkDescriptorSpec(s.descriptor, { prefix: `${prefix}descriptor`, file, measures });
  return /** @type {MapElitesSettings} */ (s);
}

/**
 * @typedef {object} MapElitesState  plain data, JSON-safe
 * @property {'map-elites'} optimizer
 * @property {number} generation
 * @property {number} evaluations
 * @property {ArchiveState} archive
 * @property {import('../ga/genetic-algorithm.js').Individual[]} best  the best individual told (one)
 * @property {number[]} random
 */

/**
 * @typedef {object} MapElitesOptions
 * @property {readonly import('../../genome/gene.js').Gene[]} genes  required
 * @property {(chromosome: number[], details: any) => number[]} describe  an individual's descriptor; required
 * @property {number} batchSize  individuals per generation; required
 * @property {number} [qdOffset]  below every score (default 0); QD-score adds score − offset per cell
 * @property {Partial<MapElitesSettings>} [settings]
 * @property {import('../../support/random.js').Random} [random]
 * @property {number} [seed]
 * @property {MapElitesState} [state]
 */

/** @type {Record<string, (v: any) => string | null>} each rule reads its option as given */
const OPTION_RULES = {
  genes: /** @param {unknown} v */ (v) => (Array.isArray(v) && v.length > 0 ? null : 'expected the gene of each chromosome position'),
  describe: /** @param {unknown} v */ (v) => (typeof v === 'function' ? null : 'expected a function (chromosome, result) => descriptor'),
  batchSize: integerIn(1, 1_000_000),
  qdOffset: numberIn(-Number.MAX_VALUE, Number.MAX_VALUE),
  settings: plainObject,
  random: (v) => (v && typeof v.next === 'function' && typeof v.getState === 'function' ? null : 'expected a random source (createRandom)'),
  seed: seedRule,
  state: (v) => (v && typeof v === 'object' && /** @type {any} */ (v).optimizer === 'map-elites' ? null : 'expected a MAP-Elites state from getState()'),
};

/**
 * @param {MapElitesOptions} options
 */
export function createMapElites(options) {
  const o = checkOptions(OPTION_RULES, { settings: {}, seed: 1, qdOffset: 0 }, options, { required: ['genes', 'describe', 'batchSize'] });
  const settings = resolveMapElitesSettings(o.settings, { prefix: 'settings.' });
  const space = createGeneSpace(o.genes);
  const n = space.dimension;
  const random = o.random ?? createRandom(o.seed);
  const describe = o.describe;
  const state = o.state;
  const cells = settings.descriptor.bins.reduce((a, b) => a * b, 1);
  if (state) {
    if (!Number.isInteger(state.generation) || !Number.isInteger(state.evaluations) || !Array.isArray(state.archive?.cells) || !Array.isArray(state.best)) {
      throw new ConfigError('expected a MAP-Elites state { generation, evaluations, archive: { cells }, best }', { path: 'state' });
    }
    state.archive.cells.forEach(/** @param {any} c  as the state has it, checked here @param {number} k */ (c, k) => {
      if (c === null || typeof c !== 'object') throw new ConfigError('expected a cell { index, genotype, … }', { path: `state.archive.cells[${k}]` });
      if (!Array.isArray(c.genotype) || c.genotype.length !== n || !c.genotype.every(Number.isFinite)) throw new ConfigError(`expected ${n} numbers`, { path: `state.archive.cells[${k}].genotype` });
      if (!Number.isInteger(c.index) || c.index < 0 || c.index >= cells) throw new ConfigError(`expected a cell index in [0, ${cells - 1}]`, { path: `state.archive.cells[${k}].index` });
      if (typeof c.score !== 'number' || Number.isNaN(c.score)) throw new ConfigError('expected a number', { path: `state.archive.cells[${k}].score` });
      if (!Array.isArray(c.chromosome) || !Array.isArray(c.descriptor)) throw new ConfigError('expected a cell { index, descriptor, chromosome, genotype, score, generation }', { path: `state.archive.cells[${k}]` });
    });
  }
  const archive = createGridArchive(settings.descriptor, { state: state?.archive });
  const scheduler = createScheduler({ archive, emitters: [createIsoLineEmitter({ dimension: n, isoSigma: settings.isoSigma, lineSigma: settings.lineSigma })] });
  /** @type {number} */
  let generation = state?.generation ?? 0;
  /** @type {number} */
  let evaluations = state?.evaluations ?? 0;
  /** @type {import('../ga/genetic-algorithm.js').Individual[]} */
  let best = state ? structuredClone(state.best) : [];
  /** @type {ReturnType<typeof createAskGuard<{ genotypes: number[][], chromosomes: number[][] }>>} the batch out, not yet told */
  const pending = createAskGuard();

  const stats = () => ({ coverage: archive.coverage, qdScore: archive.qdScore(o.qdOffset), cells: archive.size });

  return {
    name: 'map-elites',
    get generation() { return generation; },
    get evaluations() { return evaluations; },
    /** The best individual told (one). */
    get elites() { return best.slice(); },
    /** The archive (read it; add through tell). */
    archive,
    /** Coverage, QD-score and filled cells now. */
    stats,

    ask() {
      return pending.asked(() => {
        const random0 = Math.max(0, Math.min(o.batchSize, settings.initialEvaluations - evaluations));
        const genotypes = random0 > 0
          ? randomGenotypes(n, random0, random)
          : scheduler.ask(o.batchSize, random).genotypes;
        return { genotypes, chromosomes: genotypes.map((g) => space.toChromosome(g)) };
      }).chromosomes.map((c) => c.slice());
    },

    /**
     * @param {ArrayLike<number>} scores  higher is better
     * @param {any[]} [details]  evaluation results: a failed one (`failed`) is never archived
     */
    tell(scores, details) {
      const { genotypes, chromosomes } = pending.told(scores);
      const g = generation;
      const evaluated = chromosomes.map((chromosome, k) => ({ chromosome, score: scores[k], generation: g, details: details?.[k] }));
      const statuses = scheduler.tell(evaluated.map((ind, k) => {
        if (ind.details?.failed) return null;
        const descriptor = describe(ind.chromosome, ind.details);
        return { descriptor, chromosome: ind.chromosome, genotype: genotypes[k], score: ind.score, generation: g, details: ind.details };
      }));
      for (const ind of evaluated) if (!best.length || ind.score > best[0].score) best = [ind];
      generation += 1;
      evaluations += chromosomes.length;
      const added = statuses.filter((st) => st.status !== 'rejected').length;
      return { generation: g, evaluated, elite: best[0], report: { ...stats(), added } };
    },

    /** @returns {MapElitesState} */
    getState() {
      pending.idle();
      return { optimizer: 'map-elites', generation, evaluations, archive: archive.getState(), best: structuredClone(best), random: random.getState() };
    },
  };
}
