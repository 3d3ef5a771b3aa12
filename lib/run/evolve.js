// The run loop: ask the optimizer for chromosomes, evaluate them through the
// evaluator seam, tell the fitnesses back, report the generation. It knows
// nothing about files, threads or terminals, nor which optimizer it drives.
import { createRunOptimizer } from './optimizer.js';
import { createInlineEvaluator } from './evaluator.js';
import { createRandom, fromState } from '../support/random.js';
import { resolveConfig, simulationOptions } from './config.js';
import { refuseUnknown } from '../support/options.js';
import { isResolvedConfig } from '../support/resolved.js';
import { ConfigError, EngineError } from '../support/errors.js';
import { simulate } from '../simulation/simulate.js';
import { checkRun } from './check-run.js';
import { chromosomeGenes } from './genes.js';
import { resolveProfile } from '../fitness/index.js';
import { walkVerdict } from '../gait/walk.js';
import { gravityOf } from '../creature/scale.js';
import { championsLine } from './champions.js';
import { generationSpread } from './spread.js';

/** Every option evolve() and evolveGenerations() take. */
export const EVOLVE_OPTIONS = Object.freeze(['model', 'engine', 'config', 'evaluator', 'signal', 'resume', 'onGeneration', 'eigen']);

/**
 * What Node's evolve() (lib/node/runs/evolve.js, the package's main entry)
 * takes beyond these: one contract, of which the core's is the part a
 * browser can run. Given here, they are refused with where to find them.
 */
export const NODE_ONLY = Object.freeze(['workers', 'evaluationTimeout', 'retries', 'queue', 'queueTuning', 'onNotice']);

/** @param {object | undefined} options */
function refuseNodeOnly(options) {
  const k = NODE_ONLY.find((n) => options && Object.hasOwn(options, n));
  if (k) throw new ConfigError('needs Node: import evolve from "skelevo" (the main entry) rather than "skelevo/core", which evaluates inline or on an evaluator you give', { path: k });
}

/**
 * @typedef {object} GenerationReport  one line of generations.jsonl
 * @property {number} generation
 * @property {number} best      best fitness among this generation's evaluated individuals
 * @property {number} mean      mean over them
 * @property {number} worst     worst among them
 * @property {import('./spread.js').GenerationSpread} [spread]  percentiles (p10, p25, p50, p75, p90) of this
 *   generation's scores and of the distances its individuals walked (absent from runs written before it)
 * @property {number} elite     fitness of the best individual of the run so far
 * @property {boolean} goalReached  whether the run's elite has crossed the goal line
 * @property {number} evaluations   individuals simulated in this generation (not cumulative: a run's
 *   evaluations to the goal are the sum over the lines up to the first with goalReached)
 * @property {number} [sigma]       CMA-ES: the step size after this generation
 * @property {number} [populationSize]  CMA-ES: λ of the run under way
 * @property {number} [restarts]    CMA-ES: IPOP restarts so far
 * @property {string} [restartedOn] CMA-ES: the criterion that ended the run after this generation
 * @property {number} [coverage]    MAP-Elites: share of the archive's cells filled
 * @property {number} [qdScore]     MAP-Elites: Σ over filled cells of (score − the failed fitness)
 * @property {number} [cells]       MAP-Elites: filled cells
 * @property {number} [added]       MAP-Elites: individuals of this generation that entered the archive
 * @property {number} seconds       wall-clock time of the generation (not deterministic)
 * @property {{ index: number, error: string }[]} [failed]  individuals whose evaluation failed
 * @property {Omit<import('../gait/metrics.js').GaitMetrics, 'dutyFactors'>} [gait]  the elite's gait (when the run has an engine)
 * @property {import('../gait/walk.js').WalkVerdict} [walk]  the elite's walk verdict (under a profile that judges walks)
 */

/**
 * @typedef {object} Elite
 * @property {number[]} chromosome
 * @property {import('../fitness/index.js').FitnessTerms} fitness
 * @property {number} generation  when it was found
 * @property {number} steps
 * @property {boolean} goalReached
 * @property {import('../gait/metrics.js').GaitMetrics} [gait]  how it moved (measured on its replay)
 * @property {import('../gait/walk.js').WalkVerdict} [walk]  whether it walks naturally (under a profile that
 *   judges walks, e.g. locomotion: lib/gait/walk.js), judged on the same replay
 */

/**
 * @typedef {object} GenerationStep  what a run yields after each generation
 * @property {GenerationReport} report
 * @property {Elite} elite      the best individual of the run so far
 * @property {boolean} improved  whether this generation improved the elite
 * @property {import('./config.js').RunConfig} config
 * @property {import('../optimizers/index.js').OptimizerState} state  the optimizer's state, to resume from
 * @property {number} evaluations  individuals evaluated since the run began, this generation's included
 * @property {import('./champions.js').ChampionsLine | null} champions  this generation's best few and its spread
 *   (null: every individual failed), what champions.jsonl keeps
 */

/**
 * @typedef {object} EvolveOptions
 * @property {import('../creature/skeleton.js').SkeletonModel} model
 * @property {import('../simulation/physics-adapter.js').Engine} engine
 * @property {Partial<import('./config.js').RunConfig>} [config]
 * @property {import('./evaluator.js').Evaluator} [evaluator]  default: inline on `engine`
 * @property {AbortSignal} [signal]  stops the run after the generation under way
 * @property {import('../optimizers/index.js').OptimizerState} [resume]  continue from a state a previous run yielded (`step.state`): the result is
 *   that of the uninterrupted run
 * @property {import('../optimizers/cmaes/cmaes.js').SymmetricEigen} [eigen]  the eigensolver CMA-ES needs (the core
 *   has none of its own; skelevo's Node entry passes ml-matrix's)
 */

/**
 * The elite's gait metrics, from a measured replay on this thread. The
 * replay must score exactly what the evaluation did (wherever it ran): if it
 * does not, the run's results are not reproducible, which is worth stopping
 * for rather than recording an elite that will not replay.
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {Elite} elite
 * @param {ReturnType<typeof simulationOptions>} sim
 * @param {import('./evaluator.js').EvaluationResult & { gait?: import('../gait/metrics.js').GaitMetrics, walk?: import('../gait/walk.js').WalkVerdict }} details  the elite's, kept with the measures
 * @param {{ seconds: number } | null} judge  a walk to judge, for so long
 * @returns {import('../gait/metrics.js').GaitMetrics | null}  null for a failed evaluation
 */
function measureGait(engine, model, elite, sim, details, judge) {
  // A failed evaluation's fitness is the fixed failed one, not a score its
  // replay could reproduce: it has no gait to measure (see allFailed).
  if (details.failed) return null;
  if (!Number.isFinite(elite.fitness.total)) {
    throw new EngineError(`the elite of generation ${elite.generation} scored ${elite.fitness.total}, which is not a fitness: its simulation went wrong `
      + '(please report it, with the skeleton and settings)', { path: 'engine' });
  }
  const replay = simulate(engine, model, elite.chromosome, { ...sim, gait: true, ...(judge ? { recordEvery: 1, contacts: true } : {}) });
  if (replay.fitness.total !== elite.fitness.total) {
    throw new EngineError(`the elite of generation ${elite.generation} scored ${elite.fitness.total} where it was evaluated and ${replay.fitness.total} `
      + 'replayed here: its evaluators run another engine build or JavaScript runtime, so the run would not replay', { path: 'engine' });
  }
  details.gait = replay.gait;
  if (judge) details.walk = walkVerdict(/** @type {any} */ (replay.trajectory), { seconds: judge.seconds, gravity: gravityOf(model) });
  // asked for (gait: true), so measured
  return /** @type {import('../gait/metrics.js').GaitMetrics} */ (replay.gait);
}

/**
 * Stops a run whose every evaluation of a generation ran out of time: the
 * time limit is too short for this creature, and breeding from nothing but
 * failures would only hide that.
 * @param {import('./evaluator.js').EvaluationResult[]} results
 * @param {number} generation
 */
function checkNotAllTimedOut(results, generation) {
  if (!results.length || !results.every((r) => typeof r.failed === 'string' && r.failed.startsWith('timeout:'))) return;
  throw new ConfigError(`every evaluation of generation ${generation} ran out of time (${results[0].failed}): raise the time limit of one evaluation`, { path: 'evaluationTimeout' });
}

/**
 * The score the GA maximises: the fitness total, except that a failed
 * evaluation never ranks above the generation's worst successful one.
 * @param {import('./evaluator.js').EvaluationResult[]} results
 */
function selectionScores(results) {
  const worstOk = Math.min(...results.filter((r) => !r.failed).map((r) => r.fitness.total));
  return results.map((r) => (r.failed ? Math.min(r.fitness.total, worstOk) : r.fitness.total));
}

// Yield to the event loop between generations: an inline evaluator runs
// synchronously, and without this a signal handler, a server's request or a
// page's UI would wait for the whole run. setImmediate where there is one
// (Node), a zero timeout elsewhere.
const immediate = typeof setImmediate === 'function' ? setImmediate : undefined;
const yieldToEventLoop = immediate
  ? () => new Promise((resolve) => immediate(resolve))
  : () => new Promise((resolve) => setTimeout(resolve, 0));

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/**
 * A run's options checked, and its config resolved and checked against its
 * creature: once, at the door (evolve(), evolveGenerations()); the loop
 * below takes the result as it is.
 * @param {EvolveOptions} evolveOptions
 */
function resolveEvolveOptions(evolveOptions) {
  refuseNodeOnly(evolveOptions);
  refuseUnknown(evolveOptions, EVOLVE_OPTIONS);
  const { model, engine, evaluator } = evolveOptions;
  if (!model) throw new ConfigError('required option is missing', { path: 'model' });
  if (!engine && !evaluator) throw new ConfigError('required option is missing (an engine, or an evaluator)', { path: 'engine' });
  const config = resolveConfig(evolveOptions.config, { model });
  checkRun(model, config);
  return { ...evolveOptions, config };
}

/**
 * Runs the evolution, yielding after every generation. Breaking out of the
 * loop, or aborting the signal, stops it cleanly.
 * @param {EvolveOptions} evolveOptions
 * @returns {AsyncGenerator<GenerationStep, void, undefined>}
 */
export async function* evolveGenerations(evolveOptions) {
  yield* runGenerations(resolveEvolveOptions(evolveOptions));
}

/**
 * The run loop over a config already resolved and checked against its
 * creature (resolveConfig and checkRun, where the run was prepared: Node's
 * prepareRun, or evolveGenerations above): it never resolves one itself.
 * @param {EvolveOptions & { config: import('./config.js').RunConfig }} run
 * @returns {AsyncGenerator<GenerationStep, void, undefined>}
 */
export async function* runGenerations({ model, engine, config, evaluator, signal, resume, eigen }) {
  if (!isResolvedConfig(config)) throw new ConfigError('expected a resolved config (resolveConfig()): the run loop takes it as it is', { path: 'config' });
  const sim = simulationOptions(config);
  const ev = evaluator ?? createInlineEvaluator(engine, model, sim);
  const optimizer = createRunOptimizer({
    config, jointCount: model.joints.length, eigen, genes: chromosomeGenes(model, { controller: sim.controller, body: sim.body }),
    random: resume ? fromState(resume.random) : createRandom(config.seed),
    state: resume,
  });
  let previous = resume?.best.length ? resume.best[0].score : null;
  // the elite's gait, measured once per improvement (kept in its details, so a checkpoint has it)
  let gait = /** @type {any} */ (resume?.best[0]?.details)?.gait ?? null;
  let walk = /** @type {any} */ (resume?.best[0]?.details)?.walk ?? null;
  // A profile that runs for a fixed time judges its elites' walks on the same replay.
  const profile = typeof config.fitness === 'string' ? resolveProfile(config.fitness) : null;
  const judge = profile?.judgesWalk ? { seconds: config.maxSteps * config.timeStep } : null;
  try {
    for (let g = optimizer.generation; g < config.generations; g++) {
      if (signal?.aborted) return;
      if (budgetSpent(config, optimizer.evaluations)) return;
      const t0 = now();
      const chromosomes = optimizer.ask();
      let results;
      try {
        results = await ev.evaluate(chromosomes, { signal });
      } catch (e) {
        // An evaluator that can stop mid-generation (the worker pool) rejects
        // on abort: the generation is dropped, the completed ones stand.
        if (signal?.aborted) return;
        throw e;
      }
      checkNotAllTimedOut(results, g);
      const { evaluated, elite: best, report: extra } = optimizer.tell(selectionScores(results), results);
      const totals = evaluated.map((i) => i.score);
      const r = /** @type {import('./evaluator.js').EvaluationResult} */ (best.details);
      /** @type {Elite} */
      const elite = { chromosome: best.chromosome, fitness: r.fitness, generation: best.generation, steps: r.steps, goalReached: r.goalReached };
      /** @type {GenerationReport} */
      const report = {
        generation: g,
        best: Math.max(...totals),
        mean: totals.reduce((a, b) => a + b, 0) / totals.length,
        worst: Math.min(...totals),
        spread: generationSpread(totals, results),
        elite: elite.fitness.total,
        goalReached: elite.goalReached,
        evaluations: chromosomes.length,
        ...extra,
        seconds: (now() - t0) / 1000,
      };
      const failed = results.flatMap((res, index) => (res.failed ? [{ index, error: res.failed }] : []));
      if (failed.length) report.failed = failed;
      const improved = previous === null || elite.fitness.total > previous;
      previous = elite.fitness.total;
      if (improved && engine) {
        gait = measureGait(engine, model, elite, sim, r, judge);
        walk = /** @type {any} */ (r).walk ?? null;
      }
      if (walk) {
        elite.walk = walk;
        report.walk = walk;
      }
      if (gait) {
        elite.gait = gait;
        const { dutyFactors, ...summary } = gait;
        report.gait = summary;
      }
      yield { report, elite, improved, config, state: optimizer.getState(), evaluations: optimizer.evaluations, champions: championsLine(g, chromosomes, results) };
      await yieldToEventLoop();
      if (config.stopAtGoal && elite.goalReached) return;
    }
  } finally {
    if (!evaluator) await ev.close();
  }
}

/**
 * Whether a run has used its evaluation budget (it has none unless
 * `config.evaluations` is set).
 * @param {import('./config.js').RunConfig} config
 * @param {number} evaluations
 */
export function budgetSpent(config, evaluations) {
  return config.evaluations !== undefined && evaluations >= config.evaluations;
}

/**
 * Called after each generation, before the next starts; a promise it returns
 * is awaited, so a slow consumer holds the run rather than falling behind.
 * @typedef {(step: GenerationStep) => unknown} OnGeneration
 */

/**
 * Runs a whole evolution. Without a signal or a resume state it always runs
 * its first generation (config.generations is at least 1), so its summary has
 * an elite; with either it may run none (aborted before the first generation
 * ended, or resumed where the run was already over), and `elite` is then null.
 * @overload
 * @param {EvolveOptions & { signal?: undefined, resume?: undefined, onGeneration?: OnGeneration }} options
 * @returns {Promise<CompleteRunSummary>}
 */
/**
 * @overload
 * @param {EvolveOptions & { onGeneration?: OnGeneration }} options
 * @returns {Promise<RunSummary>}
 */
/**
 * @param {EvolveOptions & { onGeneration?: OnGeneration }} options
 * @returns {Promise<RunSummary>}
 */
export async function evolve(options) {
  const { onGeneration, ...evolveOptions } = options;
  const run = resolveEvolveOptions(evolveOptions);
  return collectRun(runGenerations(run), { config: run.config, resume: run.resume, onGeneration });
}

/**
 * @typedef {object} RunSummary
 * @property {Elite | null} elite   the best individual of the run; null only when this call ran no
 *   generation: its signal stopped it before the first one ended, or it resumed a run that was over
 * @property {GenerationReport[]} reports  one per generation this call ran (a resumed run's earlier
 *   generations are in its generations.jsonl)
 * @property {number} generations   generations the run has completed, counting any before a resume
 * @property {import('./config.js').RunConfig} config
 * @property {number | null} firstGoalGeneration
 * @property {number | null} firstNaturalGeneration  the first generation whose elite walked naturally (under a
 *   profile that judges walks; null otherwise, or when this call did not see it first)
 * @property {number | null} firstGoalEvaluations  evaluations up to and including that generation's
 *   (null when this call did not see the goal first reached)
 * @property {number} evaluations  individuals evaluated since the run began (0 when this call ran none)
 * @property {boolean} stopped  true when the signal ended the run before its end (the generation
 *   limit, the evaluation budget, or the goal with stopAtGoal); false when it ran to its end
 */

/**
 * A summary with an elite: what evolve() gives when neither a signal nor a
 * resume state could have kept it from running a generation.
 * @typedef {RunSummary & { elite: Elite }} CompleteRunSummary
 */

/**
 * Whether a run that has completed `generations` generations, with this
 * elite, is over by its own rules (as opposed to stopped by its signal).
 * @param {import('./config.js').RunConfig} config
 * @param {number} generations
 * @param {{ goalReached: boolean } | null} elite
 * @param {number} [evaluations]  individuals evaluated so far
 */
export function runIsComplete(config, generations, elite, evaluations = 0) {
  return generations >= config.generations || budgetSpent(config, evaluations) || Boolean(config.stopAtGoal && elite?.goalReached);
}

/**
 * Drains a run's generations into a summary, calling onGeneration for each.
 * @param {AsyncIterable<GenerationStep>} steps
 * @param {{ config: import('./config.js').RunConfig, resume?: { generation: number, evaluations?: number }, onGeneration?: OnGeneration }} options
 *   config: the run's, resolved (what a run that yields no step reports)
 * @returns {Promise<RunSummary>}
 */
export async function collectRun(steps, { config: resolved, resume, onGeneration }) {
  const reports = [];
  let elite = null;
  let config = resolved;
  let firstGoalGeneration = null;
  let firstGoalEvaluations = null;
  let firstNaturalGeneration = null;
  let evaluations = resume?.evaluations ?? 0;
  for await (const step of steps) {
    reports.push(step.report);
    elite = step.elite;
    config = step.config;
    evaluations = step.evaluations ?? evaluations + step.report.evaluations;
    if (firstGoalGeneration === null && step.report.goalReached) {
      firstGoalGeneration = step.report.generation;
      firstGoalEvaluations = evaluations;
    }
    if (firstNaturalGeneration === null && step.report.walk?.natural) firstNaturalGeneration = step.report.generation;
    await onGeneration?.(step);
  }
  const generations = reports.length ? /** @type {GenerationReport} */ (reports.at(-1)).generation + 1 : resume?.generation ?? 0;
  return {
    elite, reports, generations, config, firstGoalGeneration, firstGoalEvaluations, firstNaturalGeneration, evaluations,
    stopped: !runIsComplete(config, generations, elite, evaluations),
  };
}
