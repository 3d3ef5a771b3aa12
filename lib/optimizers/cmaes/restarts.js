// IPOP-CMA-ES's restarts (Auger and Hansen 2005): each run of CMA-ES keeps a
// record of its progress, stops on pycma's termination criteria (or a stall
// limit of ours), and the next run starts afresh at a random mean with a
// larger population. The update of a run (cmaes.js) knows nothing of this.
import { pow } from '../../math/index.js';

/**
 * @typedef {object} RunLimits  how long a run may go on, from its λ (derived, never saved)
 * @property {number} historyLength  generations of best scores kept for tolFun and tolFunHist
 * @property {number} flatLimit  generations in a row whose best ties a quarter of the population
 * @property {number} stallLimit  generations without a better run best
 */

/**
 * @param {number} n  the dimension
 * @param {number} lambda  the run's population
 * @param {number} integerCount  integer coordinates (a flat fitness is likelier among them)
 * @param {import('./cmaes.js').CmaesSettings} settings
 * @returns {RunLimits}
 */
export function runLimits(n, lambda, integerCount, settings) {
  const historyLength = 10 + Math.ceil((30 * n) / lambda);
  return {
    historyLength,
    flatLimit: settings.tolFlatFitness ?? Math.round(3 + (30 * integerCount) / n),
    stallLimit: settings.stallGenerations ?? historyLength,
  };
}

/**
 * A generation's progress, into the run's state: its best score in the
 * history, the run's best (and where), how long the best has tied the rest.
 * @param {import('./cmaes.js').CmaesState} s  changed in place
 * @param {{ best: number, bestX: number[], sorted: number[] }} told  this generation's best sample, its score, and every score best first
 * @param {RunLimits} limits
 */
export function recordProgress(s, { best, bestX, sorted }, limits) {
  s.runGeneration += 1;
  s.history.push(sorted[0]);
  if (s.history.length > limits.historyLength) s.history.shift();
  if (s.runBest === null || best > s.runBest) {
    s.runBest = best;
    s.runBestGeneration = s.runGeneration;
    s.runBestX = bestX.slice();
  }
  s.flat = sorted[0] === sorted[Math.min(sorted.length - 1, Math.ceil(0.1 + s.lambda / 4) - 1)] ? s.flat + 1 : 0;
}

/**
 * Why the current run should end, or null (pycma's termination criteria, plus a stall limit).
 * @param {import('./cmaes.js').CmaesState} s
 * @param {number[]} sortedScores  this generation's, best first
 * @param {number[]} D  the square roots of C's eigenvalues
 * @param {import('./cmaes.js').CmaesSettings} settings
 * @param {RunLimits} limits
 * @returns {string | null}
 */
export function stopReason(s, sortedScores, D, settings, limits) {
  const n = D.length;
  const h = s.history;
  const range = (/** @type {number[]} */ xs) => Math.max(...xs) - Math.min(...xs);
  const full = h.length >= limits.historyLength;
  if (full && range(h) < settings.tolFunHist) return 'tolFunHist';
  if (full && range(h) < settings.tolFun && range(sortedScores) < settings.tolFun) return 'tolFun';
  if (s.flat >= limits.flatLimit) return 'tolFlatFitness';
  let small = true;
  for (let i = 0; i < n && small; i++) small = s.sigma * Math.sqrt(s.C[i][i]) < settings.tolX && s.sigma * Math.abs(s.pc[i]) < settings.tolX;
  if (small) return 'tolX';
  const dmax = Math.max(...D);
  const dmin = Math.min(...D);
  if ((dmax / dmin) ** 2 > settings.tolConditionCov) return 'tolConditionCov';
  if (s.runGeneration - s.runBestGeneration >= limits.stallLimit) return 'stall';
  return null;
}

/**
 * The population of restart `restart`: the first λ grown by populationGrowth
 * per restart up to the last allowed one, never smaller than the run before.
 * @param {{ lambda: number }} s
 * @param {number} restart
 * @param {number} lambda0
 * @param {{ populationGrowth: number, restarts: number }} settings
 */
export function nextLambda(s, restart, lambda0, settings) {
  return Math.max(s.lambda, Math.floor(lambda0 * pow(settings.populationGrowth, Math.min(restart, settings.restarts))));
}
