// CMA-ES with IPOP restarts as a registered optimizer (lib/optimizers/index.js).
import { createCmaes, resolveCmaesSettings, CMAES_DEFAULTS, CMAES_RULES } from './cmaes.js';
import { ConfigError } from '../../support/errors.js';
import { defineOptimizer } from '../define.js';
import { log, pow } from '../../math/index.js';

/**
 * CMA-ES's first λ (its default, 4 + ⌊3 ln n⌋), as it sizes it.
 * @param {{ populationSize?: number } | undefined} settings
 * @param {number} genes
 * @returns {number}
 */
const cmaesFirstLambda = (settings, genes) => settings?.populationSize ?? 4 + Math.floor(3 * log(genes));

/** @type {Readonly<import('../index.js').OptimizerEntry<'cmaes', import('./cmaes.js').CmaesSettings>>} */
export const cmaes = defineOptimizer({
  name: 'cmaes', label: 'CMA-ES', settingsKey: 'cmaes', resolveSettings: resolveCmaesSettings,
  settings: { defaults: CMAES_DEFAULTS, rules: CMAES_RULES },
  population: 'λ of its first run (default 4 + ⌊3 ln n⌋, n the genes; IPOP doubles it on each restart)', populationKey: 'cmaes.populationSize',
  description: 'CMA-ES with IPOP restarts, in a normalised box with integer handling',
  // a host gives it a symmetric eigensolver (Node: ml-matrix; the static page loads one only then)
  needsEigen: true,
  maxGenes: { limit: /** @type {const} */ ('cmaesDimension'), why: (genes) => `its covariance is ${genes} × ${genes}` },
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
  /** @param {import('../index.js').OptimizerProblem} problem @returns {import('../index.js').Optimizer} */
  create: ({ genes, random, state, settings, eigen }) => {
    if (typeof eigen !== 'function') {
      throw new ConfigError('CMA-ES needs a symmetric eigensolver: pass `eigen` to evolve() (skelevo\'s Node entry passes ml-matrix\'s)', { path: 'eigen' });
    }
    return createCmaes({ genes, random, state, settings, eigen });
  },
});
