// Which evaluator a run gets from its options: the one given, else a queue,
// else worker threads ('auto' or a count), else inline. The queue's
// evaluator is handed in by the caller because lib/node/queue/ is built on
// this folder (its workers run the pool), so importing it here would turn
// the folders' one-way order into a cycle.
import { createInlineEvaluator } from '../../run/evaluator.js';
import { workersFor, checkWorkersOption } from './worker-count.js';
import { threadSpecifier } from './thread-engine.js';
import { createPoolEvaluator } from './pool-evaluator.js';
import { createAutoEvaluator } from './auto-evaluator.js';

/**
 * @typedef {object} QueueEvaluatorOptions
 * @property {string} url
 * @property {import('../../simulation/physics-adapter.js').Engine} engine
 * @property {import('../../creature/skeleton.js').SkeletonModel} model
 * @property {object} simulation
 * @property {object} [tuning]
 * @property {(message: string) => void} [onNotice]
 */

/**
 * @typedef {object} EvaluatorChoice
 * @property {import('../../simulation/physics-adapter.js').Engine & { specifier?: string }} engine  loaded
 * @property {import('../../creature/skeleton.js').SkeletonModel} model
 * @property {object} simulation
 * @property {number} populationSize
 * @property {number} generations  still to come (an 'auto' pool starts only if they make it pay)
 * @property {number | 'auto'} [workers]
 * @property {number} [evaluationTimeout]
 * @property {number} [retries]
 * @property {string} [queue]  redis://…, evaluated by the queue's workers instead of here
 * @property {object} [queueTuning]
 * @property {(message: string) => void} [onNotice]
 * @property {(options: QueueEvaluatorOptions) => Promise<import('../../run/evaluator.js').Evaluator>} [createQueueEvaluator]
 *   required with `queue`
 */

/**
 * The evaluator a run without one of its own gets; the run closes it.
 * @param {EvaluatorChoice} choice
 * @returns {Promise<import('../../run/evaluator.js').Evaluator>}
 */
export async function chooseEvaluator(choice) {
  const { engine, model, simulation, queue, queueTuning, onNotice, createQueueEvaluator } = choice;
  if (queue) {
    if (!createQueueEvaluator) throw new TypeError('chooseEvaluator: a queue needs createQueueEvaluator');
    return createQueueEvaluator({ url: queue, engine, model, simulation, tuning: queueTuning, onNotice });
  }
  return localEvaluator(choice);
}

/**
 * How many threads a run evaluates on here: 1 is inline. Worker threads load
 * the engine themselves, by name or module path, so an engine given as an
 * object (no `specifier`) evaluates inline unless a count is asked for.
 * With 'auto', this is the most it uses: it may end before it needs them.
 * @param {{ specifier?: string }} engine  a loaded engine
 * @param {number | 'auto' | undefined} workers
 * @param {number} populationSize
 */
export function plannedThreads(engine, workers, populationSize) {
  return checkWorkersOption(workers) === 'auto' && !engine.specifier ? 1 : workersFor(workers, populationSize);
}

/**
 * Inline, on a pool, or 'auto' (see plannedThreads); worker threads asked
 * for with an engine object are a mistake to name.
 * @param {EvaluatorChoice} choice
 */
function localEvaluator({ engine, model, simulation, workers, populationSize, generations, evaluationTimeout, retries }) {
  const threads = plannedThreads(engine, workers, populationSize);
  if (threads === 1) return createInlineEvaluator(engine, model, simulation, { retries });
  threadSpecifier(engine, ', or workers: 1 to evaluate inline');
  if (checkWorkersOption(workers) === 'auto') return createAutoEvaluator({ engine, model, simulation, workers: threads, generations, evaluationTimeout, retries });
  return createPoolEvaluator({ engine, model, simulation, workers: threads, evaluationTimeout, retries });
}
