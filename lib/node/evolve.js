// evolve() for Node: the core run loop plus what needs Node — engines named
// by string, and evaluation on a worker-thread pool (`workers`, default
// os.availableParallelism(); 1 evaluates inline on the calling thread).
import { availableParallelism } from 'node:os';
import { evolveGenerations as coreGenerations, collectRun } from '../evolve.js';
import { resolveConfig, simulationOptions } from '../config.js';
import { loadEngine, DEFAULT_ENGINE } from './engine-loader.js';
import { createPoolEvaluator } from './pool-evaluator.js';
import { createQueueEvaluator } from './queue/lazy.js';

/**
 * @typedef {object} NodeEvolveOptions
 * @property {import('../skeleton.js').SkeletonModel} model
 * @property {string | object} [engine]  name, module path, adapter module or loaded engine (default box2d-wasm)
 * @property {Partial<import('../config.js').RunConfig>} [config]
 * @property {number} [workers]  worker threads (default: os.availableParallelism()); 1 runs inline
 * @property {number} [evaluationTimeout]  ms per evaluation on workers before it is stopped and retried
 * @property {number} [retries]  runs of a failed individual before it is marked failed
 * @property {string} [queue]  redis://… : evaluate on `skelevo worker` processes through BullMQ (overrides workers)
 * @property {object} [queueTuning]  see QUEUE_DEFAULTS
 * @property {import('../evaluator.js').Evaluator} [evaluator]  overrides workers and queue
 * @property {AbortSignal} [signal]
 * @property {import('../genetic-algorithm.js').GeneticAlgorithmState} [resume]  continue from a state a
 *   previous run yielded (`step.state`): the result is that of the uninterrupted run
 */

/**
 * @param {NodeEvolveOptions} options
 */
export async function* evolveGenerations({ engine = DEFAULT_ENGINE, workers = availableParallelism(), evaluationTimeout, retries, evaluator, queue, queueTuning, ...options }) {
  const loaded = await loadEngine(engine);
  const config = resolveConfig(options.config);
  const simulation = simulationOptions(config);
  let own = null;
  if (!evaluator && queue) {
    own = await createQueueEvaluator({ url: queue, engine: loaded, model: options.model, simulation, tuning: queueTuning });
  } else if (!evaluator && workers > 1) {
    own = createPoolEvaluator({ engine: loaded, model: options.model, simulation, workers, evaluationTimeout, retries });
  }
  try {
    yield* coreGenerations({ ...options, engine: loaded, evaluator: evaluator ?? own ?? undefined });
  } finally {
    await own?.close();
  }
}

/**
 * Runs a whole evolution; resolves once every worker thread has stopped.
 * @param {NodeEvolveOptions & { onGeneration?: Function }} options
 */
export function evolve(options) {
  return collectRun(evolveGenerations(options), options);
}
