// evolve() for Node: the core run loop plus what needs Node — engines named
// by string, and evaluation on a worker-thread pool (`workers`: 'auto' by
// default, see auto-evaluator.js and autoWorkers(); a count asks for that
// many, never more than the population; 1 evaluates inline on the calling
// thread; the choosing is evaluation/choose-evaluator.js's).
import { runGenerations, collectRun, EVOLVE_OPTIONS, NODE_ONLY } from '../../run/evolve.js';
import { checkRun } from '../../run/check-run.js';
import { refuseUnknown } from '../../support/options.js';

/** Every option Node's evolve() takes: the core's, and where to evaluate. */
export const NODE_EVOLVE_OPTIONS = Object.freeze([...EVOLVE_OPTIONS, ...NODE_ONLY]);
import { ConfigError } from '../../support/errors.js';
import { resolveConfig, simulationOptions } from '../../run/config.js';
import { loadEngine, DEFAULT_ENGINE } from '../engines/engine-loader.js';
import { chooseEvaluator } from '../evaluation/choose-evaluator.js';
import { createQueueEvaluator } from '../queue/lazy.js';
import { symmetricEigen } from '../engines/eigen.js';

/**
 * @typedef {object} NodeEvolveOptions
 * @property {import('../../creature/skeleton.js').SkeletonModel} model
 * @property {import('../../simulation/physics-adapter.js').EngineSpec} [engine]
 *   name ('box2d-wasm', 'planck'), module path ('./my-adapter.js'), adapter module or loaded engine (default box2d-wasm)
 * @property {Partial<import('../../run/config.js').RunConfig>} [config]
 * @property {number | 'auto'} [workers]  worker threads: 'auto' (the default) starts one per core, never
 *   more than the population, once the run is long enough for them to pay, and evaluates on the
 *   calling thread until they are warm; an engine given as an object evaluates inline. A count (at
 *   most the larger of 8 and the cores; more than the population starts only as many as the
 *   population) evaluates every individual on a worker from the first; 1 runs inline
 * @property {number} [evaluationTimeout]  ms one evaluation on a worker may take, from its start,
 *   before it is stopped and counts as failed (workers only)
 * @property {number} [retries]  re-runs of a failed individual after its first failure before it
 *   is marked failed (default 2; 0: none)
 * @property {string} [queue]  redis://… : evaluate on `skelevo worker` processes through BullMQ (overrides workers)
 * @property {object} [queueTuning]  see QUEUE_DEFAULTS
 * @property {(message: string) => void} [onNotice]  something the user should know that is not an error
 *   (queue jobs waiting with no worker connected)
 * @property {import('../../run/evaluator.js').Evaluator} [evaluator]  overrides workers and queue
 * @property {AbortSignal} [signal]
 * @property {import('../../optimizers/index.js').OptimizerState} [resume]  continue from a state a previous run yielded (`step.state`): the result is
 *   that of the uninterrupted run
 * @property {import('../../optimizers/cmaes/cmaes.js').SymmetricEigen} [eigen]  CMA-ES's eigensolver (default ml-matrix's)
 */

/**
 * Node's options checked, the engine loaded and the config resolved and
 * checked against the creature: once, at the door (evolve(),
 * evolveGenerations()).
 * @param {NodeEvolveOptions} evolveOptions
 */
async function resolveNodeOptions(evolveOptions) {
  refuseUnknown(evolveOptions, NODE_EVOLVE_OPTIONS);
  const { engine = DEFAULT_ENGINE, model } = evolveOptions;
  if (!model) throw new ConfigError('required option is missing', { path: 'model' });
  const loaded = await loadEngine(engine);
  const config = resolveConfig(evolveOptions.config, { model });
  checkRun(model, config);
  return { ...evolveOptions, engine: loaded, config };
}

/**
 * @param {NodeEvolveOptions} evolveOptions
 * @returns {AsyncGenerator<import('../../run/evolve.js').GenerationStep, void, undefined>}
 */
export async function* evolveGenerations(evolveOptions) {
  yield* runNodeGenerations(await resolveNodeOptions(evolveOptions));
}

/**
 * The run on its evaluator (a queue, worker threads or inline, or the one
 * given), over a loaded engine and a config resolved and checked where the
 * run was prepared (runEvolution's prepareRun, or the doors above): nothing
 * here resolves it again.
 * @param {NodeEvolveOptions & { engine: import('../../simulation/physics-adapter.js').Engine, config: import('../../run/config.js').RunConfig }} run
 * @returns {AsyncGenerator<import('../../run/evolve.js').GenerationStep, void, undefined>}
 */
export async function* runNodeGenerations(run) {
  const { engine, config, workers, evaluationTimeout, retries, evaluator, queue, queueTuning, onNotice, ...options } = run;
  const own = evaluator ? null : await chooseEvaluator({
    engine, model: options.model, simulation: simulationOptions(config), populationSize: config.populationSize,
    generations: config.generations - (options.resume?.generation ?? 0),
    workers, evaluationTimeout, retries, queue, queueTuning, onNotice, createQueueEvaluator,
  });
  try {
    // CMA-ES's eigendecomposition is ml-matrix's here (the core takes one in).
    yield* runGenerations({ ...options, config, eigen: options.eigen ?? symmetricEigen, engine, evaluator: evaluator ?? own ?? undefined });
  } finally {
    await own?.close();
  }
}

/**
 * Runs a whole evolution; resolves once every worker thread has stopped.
 * Without a signal or a resume state it always runs its first generation, so
 * its summary has an elite; with either it may run none, and `elite` is then
 * null (RunSummary says when).
 * @overload
 * @param {NodeEvolveOptions & { signal?: undefined, resume?: undefined, onGeneration?: import('../../run/evolve.js').OnGeneration }} options
 * @returns {Promise<import('../../run/evolve.js').CompleteRunSummary>}
 */
/**
 * @overload
 * @param {NodeEvolveOptions & { onGeneration?: import('../../run/evolve.js').OnGeneration }} options
 * @returns {Promise<import('../../run/evolve.js').RunSummary>}
 */
/**
 * @param {NodeEvolveOptions & { onGeneration?: import('../../run/evolve.js').OnGeneration }} options
 * @returns {Promise<import('../../run/evolve.js').RunSummary>}
 */
export async function evolve(options) {
  const { onGeneration, ...evolveOptions } = options;
  const run = await resolveNodeOptions(evolveOptions);
  return collectRun(runNodeGenerations(run), { config: run.config, resume: run.resume, onGeneration });
}
