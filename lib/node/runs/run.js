// A run on disk: evolve() plus the files it leaves in the output directory,
// and the rules for starting, replacing and resuming one. elite.json,
// config.json and checkpoint.json are replaced atomically;
// generations.jsonl gets one line per finished generation, and elites.jsonl
// one per improved elite (its generation, chromosome and fitness: what the
// evolution film replays). Each generation writes, in order: the elite (if it
// improved) and its elites.jsonl line, its generations line, the checkpoint.
// A kill at any instant therefore leaves a checkpoint and at most one line
// (perhaps torn) past it in each file, which resume cuts off and recomputes
// identically.
import { mkdirSync, writeFileSync, existsSync, renameSync, truncateSync, rmSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { evolveGenerations } from './evolve.js';
import { collectRun, runIsComplete, budgetSpent } from '../../run/evolve.js';
import { refuseUnknown } from '../../support/options.js';
import { NODE_EVOLVE_OPTIONS, plannedThreads } from './evolve.js';
import { createEliteDocument } from '../../run/elite.js';
import { resolveConfig } from '../../run/config.js';
import { checkRunGround } from '../../fitness/tasks.js';
import { checkRunLimits } from '../../run/run-limits.js';
import { VERSION } from '../../support/version.js';
import { appendJsonLine, readJsonFile, writeJsonAtomic, ensureDirectory, statOrNull } from '../io/files.js';
import { RUN_FILES, RUN_MARKER, holdsRun, isMarkedRun, writeRunMarker } from './run-files.js';
import { emptyChain, extendChain, eliteHash, sealCheckpoint, verifyCheckpointContent, verifyLines, verifyElite } from './checkpoint-integrity.js';
import { slug } from './slug.js';
import { prepareReplay, renderGif } from '../render/render.js';
import { loadCanvas } from '../render/canvas.js';
import { loadEngine, BUILTIN_ADAPTERS, DEFAULT_ENGINE } from '../engines/engine-loader.js';
import { checkDocument } from '../../support/documents.js';
import { validateSkeleton } from '../../creature/skeleton.js';
import { controllerSpec } from '../../controllers/index.js';
import { chromosomeGenes, validateRunChromosome } from '../../run/genes.js';
import { bodySpec } from '../../creature/body.js';
import { engineIdentity, sameEngine, describeEngine } from '../../simulation/engine-identity.js';
import { runtimeIdentity } from '../../support/runtime.js';
import { SkelevoError, FileFormatError, ConfigError } from '../../support/errors.js';
import { createRunOptimizer, stateEvaluations } from '../../optimizers/index.js';
import { fromState } from '../../support/random.js';
import { symmetricEigen } from '../engines/eigen.js';
import { archiveDocument, writeArchiveMedia } from './archive-files.js';

export { RUN_FILES };

/** 3 adds `integrity` (checkpoint-integrity.js); versions 1 and 2, which have none, still resume, with a notice. */
export const CHECKPOINT_FORMAT_VERSION = 3;

/** Every option runEvolution() takes: evolve()'s, and the run directory's. */
const RUN_OPTIONS = Object.freeze([...NODE_EVOLVE_OPTIONS.filter((k) => k !== 'resume'), 'outDir', 'onStart', 'renderEvery', 'render', 'onRender', 'resume', 'force', 'checkpointEvery', 'archiveMedia']);

/**
 * Where a new run of `model` with `seed` goes unless told otherwise: its name made safe as a path (slug.js).
 * @type {(model: { name: string }, seed: number) => string}
 */
export const defaultRunDir = (model, seed) => join('runs', `${slug(model.name)}-seed${seed}`);

/**
 * Moves an earlier run's files out of the way, into DIR/replaced-N/, so that
 * `force` never destroys an earlier result.
 * @param {string} dir
 * @returns {string | null} where they went
 */
function archiveRun(dir) {
  if (!existsSync(dir) || !holdsRun(dir)) return null;
  let n = 1;
  while (existsSync(join(dir, `replaced-${n}`))) n += 1;
  const to = join(dir, `replaced-${n}`);
  mkdirSync(to);
  for (const f of [...RUN_FILES, 'renders']) if (existsSync(join(dir, f))) renameSync(join(dir, f), join(to, f));
  return to;
}

/**
 * Reads and checks a run directory's checkpoint (once: resume passes the
 * result along rather than reading it again).
 * @param {string} dir
 */
export function readCheckpoint(dir) {
  const file = join(dir, 'checkpoint.json');
  if (!existsSync(file)) {
    throw new SkelevoError(`no checkpoint.json: nothing to resume (was the run started by skelevo ${VERSION.split('.')[0]}.x, and did it finish a generation?)`, { file: dir });
  }
  return parseCheckpoint(readJsonFile(file), { file });
}

/**
 * Checks a checkpoint document as resume reads it: its schema and hash, its
 * skeleton and config within the limits, its state against them and against
 * itself, and the optimizer's restore of it.
 * @param {unknown} value
 * @param {{ file?: string }} [where]
 */
export function parseCheckpoint(value, { file } = {}) {
  const doc = /** @type {any} */ (checkDocument('checkpoint', value, { file }));
  verifyCheckpointContent(doc, file);
  // Version 1 called the GA's score `fitness`; the numbers are the same.
  if (doc.version === 1) {
    for (const list of [doc.state.population, doc.state.best]) for (const ind of list) if (ind.score === undefined) ind.score = ind.fitness;
  }
  const model = validateSkeleton(doc.skeleton, { file, path: 'skeleton' });
  const config = resolveConfig(doc.config, { file });
  checkRunLimits(model, config, { file });
  const kind = doc.state.optimizer ?? 'ga';
  if (kind !== config.optimizer) {
    throw new FileFormatError(`expected the state of the run's optimizer "${config.optimizer}", found one of "${kind}"`, { file, path: 'state.optimizer' });
  }
  checkStateConsistency(doc, config, file);
  const chromosomeSpec = { controller: controllerSpec(config), body: bodySpec(config) };
  for (const [k, list] of [['population', doc.state.population ?? []], ['best', doc.state.best]]) {
    list.forEach((ind, i) => {
      validateRunChromosome(ind.chromosome, model, chromosomeSpec, { file, path: `state.${k}[${i}].chromosome` });
      if (typeof ind.score !== 'number' || Number.isNaN(ind.score)) throw new FileFormatError('expected a number', { file, path: `state.${k}[${i}].score` });
    });
  }
  // The optimizer checks the rest of its own state: restore it once, here.
  try {
    createRunOptimizer({ config, jointCount: model.joints.length, genes: chromosomeGenes(model, chromosomeSpec), random: fromState(doc.state.random), state: doc.state, eigen: symmetricEigen });
  } catch (e) {
    if (e instanceof ConfigError) throw new FileFormatError(e.message, { file, path: e.path });
    throw e;
  }
  return { file, doc, model, config, sealed: Boolean(doc.integrity) };
}

/**
 * What any checkpoint must agree with, hash or no hash (a checkpoint from
 * before the integrity hash is checked this far only): its generation count
 * within the run's and the lines it vouches for, a random state the generator
 * can leave (sfc32's is never all zero), and a GA population of the run's size.
 * @param {any} doc
 * @param {import('../../run/config.js').RunConfig} config
 * @param {string} file
 */
function checkStateConsistency(doc, config, file) {
  const { state } = doc;
  if (state.generation > config.generations) {
    throw new FileFormatError(`expected at most the run's ${config.generations} generations, found ${state.generation}`, { file, path: 'state.generation' });
  }
  if (doc.generationsWritten !== state.generation) {
    throw new FileFormatError(`expected the ${state.generation} lines of its ${state.generation} generations, found ${doc.generationsWritten}`, { file, path: 'generationsWritten' });
  }
  if (state.random.every((w) => w === 0)) throw new FileFormatError('expected a state the random generator can be in, found all zeros', { file, path: 'state.random' });
  if (config.optimizer === 'ga' && state.population.length !== config.populationSize) {
    throw new FileFormatError(`expected the run's population of ${config.populationSize}, found ${state.population.length}`, { file, path: 'state.population' });
  }
  if (state.generation > 0 && !state.best.length) throw new FileFormatError('expected the run-best individual of its generations, found none', { file, path: 'state.best' });
}

/**
 * The run files a checkpoint vouches for, checked against it before
 * anything is written: the lines of generations.jsonl and elites.jsonl up to
 * the checkpoint (against its hash chains, or line by line for a checkpoint
 * without them), and elite.json. Returns each file's chain as far as the
 * checkpoint goes, which resume cuts the file back to and continues from.
 * @param {{ file: string, doc: any }} cp
 * @param {{ generations: string, elites: string }} files
 */
function verifyRunFiles(cp, files, dir) {
  const recorded = cp.doc.integrity?.files ?? {};
  const keep = cp.doc.generationsWritten;
  const generations = verifyLines(files.generations, {
    lines: keep, recorded: recorded['generations.jsonl'], keep: (v, k) => v?.generation === k, name: 'generations.jsonl',
  });
  // a run from before elites.jsonl has none, and gets none
  const elites = existsSync(files.elites)
    ? verifyLines(files.elites, { recorded: recorded['elites.jsonl'], keep: (v) => Number.isInteger(v?.generation) && v.generation < keep, name: 'elites.jsonl' })
    : null;
  verifyElite(dir, cp.doc);
  return { generations, elites };
}

/**
 * The files of the run in `dir`.
 * @param {string} dir
 * @param {{ optimizer: string }} [config]  with MAP-Elites, its archive too
 */
function runFilesOf(dir, config) {
  return {
    config: join(dir, 'config.json'),
    elite: join(dir, 'elite.json'),
    elites: join(dir, 'elites.jsonl'),
    generations: join(dir, 'generations.jsonl'),
    checkpoint: join(dir, 'checkpoint.json'),
    ...(config?.optimizer === 'map-elites' ? { archive: join(dir, 'archive.json') } : {}),
  };
}

/** Cuts a JSON-lines file back to the lines a checkpoint vouches for, dropping any written after it (and a torn last line). */
function cutBack(file, chain) {
  if (chain && (statSync(file, { throwIfNoEntry: false })?.size ?? 0) > chain.bytes) truncateSync(file, chain.bytes);
}

/**
 * The engine a resumed run must use: the one its checkpoint records. A
 * built-in engine is loaded by name; a custom adapter only from `given`, the
 * module the user names (it must be that build).
 */
async function resumeEngine(cp, given) {
  const rec = cp.doc.engine;
  let spec = given;
  if (spec === undefined) {
    // Code is loaded only from what the user names: the module a checkpoint
    // records is a hint to them, never imported (a run directory is data).
    if (Object.hasOwn(BUILTIN_ADAPTERS, rec.name)) spec = rec.name;
    else {
      const hint = typeof cp.doc.engineModule === 'string' ? ` (the run recorded ${JSON.stringify(cp.doc.engineModule.replace(/\s+/g, ' ').slice(0, 200))}; skelevo never loads code named in a file)` : '';
      throw new ConfigError(`the run used engine "${rec.name}", which is not built in: give its adapter module (--engine PATH)${hint}`, { file: cp.file, path: 'engine' });
    }
  }
  const engine = await loadEngine(spec);
  if (!sameEngine(rec, engine)) {
    throw new SkelevoError(`the run used engine ${describeEngine(rec)}, not ${describeEngine(engine)}: resuming on another engine would not give the run's result`, { file: cp.file, path: 'engine' });
  }
  return engine;
}

/** The options a resumed run may change: the rest would change its result. */
const RESUMABLE = ['generations', 'evaluations'];

/**
 * @typedef {object} RunOptions
 * @property {import('../../creature/skeleton.js').SkeletonModel} [model]  required for a new run; a resumed run keeps its own
 * @property {import('../../simulation/physics-adapter.js').EngineSpec} [engine]  name, module path, adapter module or engine (default box2d-wasm; on
 *   resume, the run's own)
 * @property {Partial<import('../../run/config.js').RunConfig>} [config]  a new run's settings; on resume only
 *   `generations` and `evaluations` may be given (to run longer)
 * @property {string} [outDir]  default runs/<creature>-seed<seed>; required with resume
 * @property {boolean} [resume]  continue the run in outDir from its checkpoint, to the result it would
 *   have had uninterrupted
 * @property {boolean} [force]  start a new run in a directory that holds one: its files move to replaced-N/
 * @property {number} [checkpointEvery]  generations between checkpoints (1)
 * @property {number} [renderEvery]  render the elite to renders/generation-NNNNN.gif when it improves, at
 *   most every this many generations, and the final elite at the end (0: never; needs node-canvas)
 * @property {object} [render]  renderGif options for those GIFs
 * @property {(file: string) => void} [onRender]
 * @property {boolean} [archiveMedia]  with MAP-Elites, draw archive.png and gallery.gif at the end (true; needs
 *   node-canvas, and is skipped with a notice without it)
 * @property {(message: string) => void} [onNotice]  something the user should know that is not an error (a
 *   skipped picture)
 * @property {(run: { model: import('../../creature/skeleton.js').SkeletonModel, engine: import('../../simulation/physics-adapter.js').Engine,
 *   config: import('../../run/config.js').RunConfig, outDir: string, resumed: boolean, archived: string | null, threads: number | null }) => void} [onStart]
 *   called once everything is checked, before generation 0 (or the first resumed one); `threads`:
 *   the worker threads evaluating here (1: inline; null: a queue or a given evaluator)
 * @property {import('../../run/evolve.js').OnGeneration} [onGeneration]  after each generation's files are written; its promise is
 *   awaited: a caller may hold the run between generations (the studio's pause)
 * @property {AbortSignal} [signal]  stops the run after the generation under way
 * @property {number | 'auto'} [workers]  see evolve()
 * @property {number} [evaluationTimeout]
 * @property {number} [retries]
 * @property {string} [queue]
 * @property {object} [queueTuning]
 * @property {import('../../run/evaluator.js').Evaluator} [evaluator]  evaluate here instead (overrides workers and queue)
 */

/**
 * Runs an evolution into a directory, or resumes one.
 * @param {RunOptions} runOptions
 * @returns {Promise<import('../../run/evolve.js').RunSummary & { files: Record<string, string>, outDir: string }>}
 */
export async function runEvolution(runOptions) {
  refuseUnknown(runOptions, RUN_OPTIONS);
  const {
    model: givenModel, engine: engineSpec, config: options, outDir: givenDir, signal, onGeneration, onStart,
    renderEvery = 0, render = {}, onRender, resume = false, force = false, checkpointEvery = 1,
    archiveMedia = true, onNotice, ...evaluation
  } = runOptions;
  let cp = null;
  let chains = null;
  let model = givenModel;
  let engine;
  let config;
  let outDir = givenDir;
  if (resume) {
    if (!outDir) throw new ConfigError('give the directory of the run to resume', { path: 'outDir' });
    if (model) throw new ConfigError('a resumed run keeps its own skeleton: give no model', { path: 'model' });
    if (force) throw new ConfigError('cannot be combined with resume: force starts over, resume continues', { path: 'force' });
    const changed = Object.keys(options ?? {}).find((k) => options[k] !== undefined && !RESUMABLE.includes(k));
    if (changed) {
      throw new ConfigError(`cannot be changed on resume: a resumed run keeps its own settings (only ${RESUMABLE.join(', ')} may change)`, { path: changed });
    }
    cp = readCheckpoint(outDir);
    model = cp.model;
    chains = verifyRunFiles(cp, runFilesOf(outDir), outDir);
    engine = await resumeEngine(cp, engineSpec);
    if (!cp.sealed) {
      onNotice?.(`${cp.file} has no integrity hash (it was written by skelevo before version 3 of the checkpoint format): it and the run's files were checked for consistency only`);
    }
    // Only the limits may change on resume; everything else would make the
    // result differ from the uninterrupted run. A generation limit that was
    // set from the budget alone follows a new budget.
    const limits = {};
    if (options?.generations) limits.generations = options.generations;
    if (options?.evaluations) {
      limits.evaluations = options.evaluations;
      if (!options.generations && cp.config.generations === cp.config.evaluations) limits.generations = options.evaluations;
    }
    config = resolveConfig({ ...cp.config, ...limits });
  } else {
    if (!model) throw new ConfigError('required option is missing', { path: 'model' });
    config = resolveConfig(options);
    checkRunGround(model, config);
    checkRunLimits(model, config);
    outDir ??= defaultRunDir(model, config.seed);
    if (statOrNull(outDir)?.isDirectory() === false) {
      throw new SkelevoError('is not a directory (a file of that name is in the way): choose another --out', { file: outDir });
    }
    if (existsSync(outDir) && holdsRun(outDir) && !force) {
      throw new SkelevoError('already holds a run: pass --resume to continue it, --force to start over (its files move to replaced-N/), or choose another --out', { file: outDir });
    }
    engine = await loadEngine(engineSpec ?? DEFAULT_ENGINE);
  }
  // Rendering needs node-canvas: find out now, not after hours of evolution.
  if (renderEvery > 0) await loadCanvas();
  const archived = !resume && force ? archiveRun(outDir) : null;
  const files = runFilesOf(outDir, config);
  const identity = engineIdentity(engine);
  const writeConfig = () => writeJsonAtomic(files.config, { version: 1, skelevo: VERSION, skeleton: model.name, config, engine: identity, runtime: runtimeIdentity() });
  let createdDir = false;
  let generationsWritten = 0;
  let state;
  // what the next checkpoint vouches for: the JSON-lines files as far as they
  // are written, and elite.json (checkpoint-integrity.js)
  let generationsChain = emptyChain();
  let elitesChain = /** @type {import('./checkpoint-integrity.js').LineChain | null} */ (emptyChain());
  let eliteFileHash = null;
  if (cp) {
    // Everything has been checked: only now is anything written.
    state = cp.doc.state;
    generationsWritten = cp.doc.generationsWritten;
    ({ generations: generationsChain, elites: elitesChain } = chains);
    cutBack(files.generations, generationsChain);
    cutBack(files.elites, elitesChain);
    if (existsSync(files.elite)) eliteFileHash = eliteHash(readJsonFile(files.elite));
    if (!isMarkedRun(outDir)) writeRunMarker(outDir); // a run from before the marker
    if (config.generations !== cp.config.generations || config.evaluations !== cp.config.evaluations) {
      writeConfig();
      // The elite on disk names the run's settings too: with the new limit, it
      // is what the uninterrupted run with that limit would have written.
      if (existsSync(files.elite)) {
        const doc = /** @type {any} */ (readJsonFile(files.elite));
        if (doc && typeof doc === 'object' && doc.config) writeJsonAtomic(files.elite, { ...doc, config });
      }
    }
  } else {
    createdDir = ensureDirectory(outDir);
    writeRunMarker(outDir);
    writeConfig();
    writeFileSync(files.generations, '');
    writeFileSync(files.elites, '');
  }
  // A custom adapter's module is recorded as a hint for the user who resumes
  // the run (resume never loads it: --engine PATH names it).
  const engineModule = engine.specifier && !Object.values(BUILTIN_ADAPTERS).includes(engine.specifier) ? engine.specifier : undefined;
  let firstGoalGeneration = cp?.doc.firstGoalGeneration ?? null;
  let ran = 0;
  let lastRendered = -Infinity;
  let unrendered = null;
  const renderElite = async (doc) => {
    const file = join(outDir, 'renders', `generation-${String(doc.generation).padStart(5, '0')}.gif`);
    await renderGif(prepareReplay(doc, engine), file, render);
    lastRendered = doc.generation;
    unrendered = null;
    onRender?.(file);
  };
  onStart?.({
    model, engine, config, outDir, resumed: Boolean(cp), archived,
    threads: evaluation.queue || evaluation.evaluator ? null : plannedThreads(engine, evaluation.workers, config.populationSize),
  });

  async function* withFiles(steps) {
    for await (const step of steps) {
      // The elite file first: generations.jsonl never names an elite that is
      // not on disk yet.
      if (step.improved) {
        const doc = createEliteDocument({ model, elite: step.elite, config, engine });
        writeJsonAtomic(files.elite, doc);
        eliteFileHash = eliteHash(doc);
        // a run from before elites.jsonl keeps going without one (its film has its last elite only)
        if (elitesChain) elitesChain = extendChain(elitesChain, appendJsonLine(files.elites, eliteLine(doc)));
        if (renderEvery > 0) unrendered = doc;
      }
      generationsChain = extendChain(generationsChain, appendJsonLine(files.generations, step.report));
      generationsWritten += 1;
      ran += 1;
      if (firstGoalGeneration === null && step.report.goalReached) firstGoalGeneration = step.report.generation;
      const last = step.report.generation === config.generations - 1 || (config.stopAtGoal && step.elite.goalReached)
        || budgetSpent(config, step.evaluations);
      if ((step.report.generation + 1) % checkpointEvery === 0 || last) {
        // The archive first, like the elite: the checkpoint never vouches
        // for an archive that is not on disk.
        if (files.archive) writeJsonAtomic(files.archive, archiveDocument({ model, config, engine, state: step.state }));
        writeJsonAtomic(files.checkpoint, sealCheckpoint({
          version: CHECKPOINT_FORMAT_VERSION, kind: 'skelevo-checkpoint', skelevo: VERSION, engine: identity,
          ...(engineModule ? { engineModule } : {}), runtime: runtimeIdentity(),
          skeleton: model.document, config, generationsWritten, firstGoalGeneration, state: step.state,
        }, { generations: generationsChain, elites: elitesChain, elite: eliteFileHash }));
      }
      if (unrendered && step.report.generation - lastRendered >= renderEvery) await renderElite(unrendered);
      yield step;
    }
  }

  let summary;
  try {
    summary = await collectRun(withFiles(evolveGenerations({ model, engine, config, signal, resume: state, onNotice, ...evaluation })),
      { config, resume: state, onGeneration });
  } catch (e) {
    // A new run that fails before its first generation (no Redis, an engine
    // that will not start) leaves nothing behind, so that it can simply be
    // run again; a run with results keeps them.
    if (!cp && ran === 0) {
      for (const f of [files.config, files.generations, files.elites, join(outDir, RUN_MARKER)]) rmSync(f, { force: true });
      if (createdDir) rmSync(outDir, { recursive: true, force: true });
    }
    throw e;
  }
  if (unrendered) await renderElite(unrendered);
  const elite = summary.elite ?? (state?.best[0] ? { chromosome: state.best[0].chromosome, ...pickElite(state.best[0]) } : null);
  const evaluations = summary.reports.length ? summary.evaluations : state ? stateEvaluations(config, state) : 0;
  const stopped = !runIsComplete(config, summary.generations, elite, evaluations);
  if (files.archive && !stopped && archiveMedia && existsSync(files.archive)) {
    const written = await writeArchiveMedia({ archiveFile: files.archive, engine, outDir, onNotice });
    for (const f of written) onRender?.(f);
  }
  return { ...summary, evaluations, elite, firstGoalGeneration, stopped, files, outDir };
}

/**
 * An improved elite's line in elites.jsonl: what differs from elite to elite
 * of one run (the skeleton, config and engine are the run's, in elite.json).
 * @param {ReturnType<typeof createEliteDocument>} doc
 */
export function eliteLine(doc) {
  const { generation, chromosome, fitness, goalReached, steps, gait } = doc;
  // an evolving body differs from elite to elite too: a film shows it change
  const body = doc.body ? { skeleton: doc.skeleton, body: doc.body } : {};
  return { generation, fitness, goalReached, steps, ...(gait ? { gait } : {}), chromosome, ...body };
}

/** The Elite of a checkpointed individual. */
function pickElite(ind) {
  const d = ind.details ?? {};
  return { fitness: d.fitness, generation: ind.generation, steps: d.steps, goalReached: d.goalReached };
}
