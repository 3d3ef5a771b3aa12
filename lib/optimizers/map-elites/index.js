// MAP-Elites as a registered optimizer (lib/optimizers/index.js): the one
// that keeps an archive, placed by each individual's descriptor.
import { createMapElites, resolveMapElitesSettings, MAP_ELITES_DEFAULTS, MAP_ELITES_RULES } from './map-elites.js';
import { defineOptimizer } from '../define.js';
import { shown } from '../../support/limits.js';

/** @type {Readonly<import('../index.js').OptimizerEntry<'mapElites', import('./map-elites.js').MapElitesSettings>>} */
export const mapElites = defineOptimizer({
  name: 'map-elites', label: 'MAP-Elites', settingsKey: 'mapElites', resolveSettings: resolveMapElitesSettings,
  // its descriptor's default is the problem's (lib/run/descriptors.js)
  settings: { defaults: MAP_ELITES_DEFAULTS, rules: MAP_ELITES_RULES },
  population: 'its batch of new individuals per generation', populationKey: 'populationSize',
  description: 'MAP-Elites: an archive of the best individual in each cell of a behaviour space',
  archive: true,
  // every cell the run can fill: its genotype, its individual and some keys
  stateSize: ({ settings, genes, evaluations }) => {
    const cells = Math.min(evaluations, settings?.descriptor?.bins?.reduce((/** @type {number} */ a, /** @type {number} */ b) => a * b, 1) ?? 100);
    return { numbers: cells * genes, individuals: cells, overhead: cells * 256, cells, why: `${shown(cells)} cells of ${genes} genes`, path: 'mapElites.descriptor.bins' };
  },
  /** @param {import('../index.js').OptimizerProblem} problem @returns {import('../index.js').Optimizer} */
  create: ({ genes, random, state, settings, describe, populationSize, qdOffset }) => createMapElites({
    genes, random, state, settings, describe: /** @type {any} */ (describe), batchSize: /** @type {number} */ (populationSize), qdOffset,
  }),
});
