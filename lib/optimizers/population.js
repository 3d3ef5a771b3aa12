// What an optimizer whose generations keep the run's size declares as its
// largest (lib/optimizers/index.js, largestPopulation).

/**
 * Every generation the run's population.
 * @param {unknown} settings
 * @param {number} genes
 * @param {number} populationSize
 */
export const fixedPopulation = (settings, genes, populationSize) => ({ size: populationSize, path: 'populationSize' });
