// The report's GA for a creature as the public API has always offered it:
// `jointCount` stands for the open loop's gene table. The GA itself
// (lib/optimizers/ga/) takes a gene table only, and knows no controller.
import { createGeneticAlgorithm as createGaOverGenes } from '../optimizers/ga/genetic-algorithm.js';
import { genesFor } from '../controllers/open-loop/genes.js';
import { checkOptions, integerIn } from '../support/options.js';

/**
 * @typedef {Omit<import('../optimizers/ga/genetic-algorithm.js').GeneticAlgorithmOptions, 'genes'>
 *   & { jointCount?: number, genes?: readonly import('../genome/gene.js').Gene[] }} ReportGaOptions
 *   `jointCount`: joints of the creature (7 genes each, the report's table); this or `genes`
 */

const JOINT_COUNT = { jointCount: integerIn(1, 10_000) };

/**
 * @param {ReportGaOptions} options
 * @returns {ReturnType<typeof createGaOverGenes>}
 */
export function createGeneticAlgorithm(options) {
  if (options?.genes !== undefined || !options || typeof options !== 'object') return createGaOverGenes(/** @type {any} */ (options));
  const { jointCount, ...rest } = options;
  checkOptions(JOINT_COUNT, {}, { jointCount }, { required: ['jointCount'] });
  return createGaOverGenes({ ...rest, genes: genesFor(/** @type {number} */ (jointCount)) });
}
