// How long a run will take on this machine: its first generation, made by
// the run's own optimizer from the run's own seed, partly evaluated for real
// on the evaluator the run will use, timed, and scaled to the run's budget.
// An estimate, and it says of what: evolved creatures that stay up longer
// than the first generation's take longer, so it also gives the time if
// every evaluation ran its whole length.
import { createRunOptimizer } from './optimizer.js';
import { chromosomeGenes } from './genes.js';
import { simulationOptions } from './config.js';
import { createRandom } from '../support/random.js';
import { OPTIMIZERS } from '../optimizers/index.js';

/** The bounds of one measurement. */
export const ESTIMATE = Object.freeze({
  /** evaluations timed at least (more on more workers: two rounds of them) */
  timed: 12,
});

/**
 * @typedef {object} RunEstimate
 * @property {number} evaluations  the run's evaluations at most (its budget, or generations × its first generation)
 * @property {number} perGeneration  its first generation's size
 * @property {number} timed        evaluations timed
 * @property {number} rate         evaluations a second, as timed
 * @property {number} startup      s the evaluator took to start (0 when it was already running)
 * @property {number} seconds      the estimate: startup + evaluations / rate
 * @property {number} wholeLength  s if every evaluation ran to the run's last step (the timed ones ended
 *   after meanSteps of maxSteps, on average)
 * @property {number} meanSteps
 * @property {number} maxSteps
 * @property {number} workers
 */

/**
 * Times part of a run's first generation on `evaluator`.
 * @param {object} o
 * @param {import('../creature/skeleton.js').SkeletonModel} o.model
 * @param {import('./config.js').RunConfig} o.config  resolved
 * @param {import('./evaluator.js').Evaluator} o.evaluator  the one the run would use
 * @param {number} o.workers  its threads
 * @param {boolean} [o.cold]  whether the evaluator starts with this measurement (its start-up is then
 *   part of the run's time, and is measured too)
 * @param {import('../optimizers/cmaes/cmaes.js').SymmetricEigen} [o.eigen]
 * @param {() => number} [o.now]  ms
 * @returns {Promise<RunEstimate>}
 */
export async function estimateRun({ model, config, evaluator, workers, cold = false, eigen, now = () => performance.now() }) {
  const sim = simulationOptions(config);
  const optimizer = createRunOptimizer({
    config, jointCount: model.joints.length, eigen, random: createRandom(config.seed),
    genes: chromosomeGenes(model, { controller: sim.controller, body: sim.body }),
  });
  const first = optimizer.ask();
  const pick = /** @param {number} from @param {number} n */ (from, n) => Array.from({ length: n }, (_, i) => first[(from + i) % first.length]);
  // one round to start every thread's engine, then two rounds timed
  const t0 = now();
  const warm = await evaluator.evaluate(pick(0, workers));
  const t1 = now();
  const timed = Math.max(ESTIMATE.timed, 2 * workers);
  const results = await evaluator.evaluate(pick(workers, timed));
  const t2 = now();
  const seconds = Math.max(1e-6, (t2 - t1) / 1000);
  const rate = timed / seconds;
  const startup = cold ? Math.max(0, (t1 - t0) / 1000 - warm.length / rate) : 0;
  const perGeneration = first.length;
  const byGenerations = config.generations * perGeneration;
  // a budget ends the run after the generation that reaches it
  const evaluations = config.evaluations === undefined ? byGenerations
    : Math.min(byGenerations, Math.ceil(config.evaluations / perGeneration) * perGeneration);
  const steps = results.reduce((a, r) => a + r.steps, 0);
  const meanSteps = steps / results.length;
  const maxSteps = config.maxSteps;
  return {
    evaluations, perGeneration, timed, rate, startup, workers, meanSteps, maxSteps,
    seconds: startup + evaluations / rate,
    wholeLength: startup + (evaluations * maxSteps) / Math.max(1, steps / seconds),
  };
}

/** Whether a config's optimizer needs an eigensolver from its host (CMA-ES). @param {import('./config.js').RunConfig} config */
export const needsEigen = (config) => Boolean(OPTIMIZERS[config.optimizer]?.needsEigen);
