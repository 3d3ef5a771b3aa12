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
import { mkdirSync, writeFileSync, readFileSync, existsSync, renameSync, truncateSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { evolveGenerations } from './evolve.js';
import { collectRun, runIsComplete, budgetSpent } from '../evolve.js';
import { refuseUnknown } from '../options.js';
import { NODE_EVOLVE_OPTIONS, plannedThreads } from './evolve.js';
import { createEliteDocument } from '../elite.js';
import { resolveConfig } from '../config.js';
import { checkRunGround } from '../tasks.js';
import { VERSION } from '../version.js';
import { appendJsonLine, readJsonFile, writeJsonAtomic } from './files.js';
import { prepareReplay, renderGif } from './render.js';
import { loadCanvas } from './canvas.js';
import { loadEngine, BUILTIN_ADAPTERS, DEFAULT_ENGINE } from './engine-loader.js';
import { checkDocument } from '../documents.js';
import { validateSkeleton } from '../skeleton.js';
import { controllerGenes, controllerSpec, validateControllerChromosome } from '../controllers/index.js';
import { engineIdentity, sameEngine, describeEngine } from '../engine-identity.js';
import { runtimeIdentity } from '../runtime.js';
import { SkelevoError, FileFormatError, ConfigError } from '../errors.js';
import { createRunOptimizer, stateEvaluations } from '../optimizers/index.js';
import { fromState } from '../random.js';
import { symmetricEigen } from './eigen.js';
import { archiveDocument, writeArchiveMedia, ARCHIVE_FILES } from './archive-files.js';

export const RUN_FILES = ['config.json', 'elite.json', 'elites.jsonl', 'generations.jsonl', 'checkpoint.json', ...ARCHIVE_FILES];

export const CHECKPOINT_FORMAT_VERSION = 2;

/** Every option runEvolution() takes: evolve()'s, and the run directory's. */
const RUN_OPTIONS = Object.freeze([...NODE_EVOLVE_OPTIONS.filter((k) => k !== 'resume'), 'outDir', 'onStart', 'renderEvery', 'render', 'onRender', 'resume', 'force', 'checkpointEvery', 'archiveMedia', 'onNotice']);

/** Where a new run of `model` with `seed` goes unless told otherwise. */
export const defaultRunDir = (model, seed) => join('runs', `${model.name}-seed${seed}`);

/**
 * Whether `dir` already holds (part of) a run.
 * @param {string} dir
 */
function holdsRun(dir) {
  return existsSync(dir) && RUN_FILES.some((f) => existsSync(join(dir, f)));
}

/**
 * Moves an earlier run's files out of the way, into DIR/replaced-N/, so that
 * `force` never destroys an earlier result.
 * @param {string} dir
 * @returns {string | null} where they went
 */
function archiveRun(dir) {
  if (!holdsRun(dir)) return null;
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
  const doc = /** @type {any} */ (checkDocument('checkpoint', readJsonFile(file), { file }));
  // Version 1 called the GA's score `fitness`; the numbers are the same.
  if (doc.version === 1) {
    for (const list of [doc.state.population, doc.state.best]) for (const ind of list) if (ind.score === undefined) ind.score = ind.fitness;
  }
  const model = validateSkeleton(doc.skeleton, { file, path: 'skeleton' });
  const config = resolveConfig(doc.config, { file });
  const kind = doc.state.optimizer ?? 'ga';
  if (kind !== config.optimizer) {
    throw new FileFormatError(`expected the state of the run's optimizer "${config.optimizer}", found one of "${kind}"`, { file, path: 'state.optimizer' });
  }
  for (const [k, list] of [['population', doc.state.population ?? []], ['best', doc.state.best]]) {
    list.forEach((ind, i) => {
      validateControllerChromosome(ind.chromosome, model, controllerSpec(config), { file, path: `state.${k}[${i}].chromosome` });
      if (typeof ind.score !== 'number') throw new FileFormatError('expected a number', { file, path: `state.${k}[${i}].score` });
    });
  }
  // The optimizer checks the rest of its own state: restore it once, here.
  try {
    createRunOptimizer({ config, jointCount: model.joints.length, genes: controllerGenes(model, controllerSpec(config)), random: fromState(doc.state.random), state: doc.state, eigen: symmetricEigen });
  } catch (e) {
    if (e instanceof ConfigError) throw new FileFormatError(e.message, { file, path: e.path });
    throw e;
  }
  return { file, doc, model, config };
}

/**
 * Cuts generations.jsonl back to the lines a checkpoint vouches for,
 * dropping a line written after it and any torn last line.
 */
function repairGenerations(file, keep) {
  const text = existsSync(file) ? readFileSync(file, 'utf8') : '';
  let offset = 0;
  for (let i = 0; i < keep; i++) {
    const nl = text.indexOf('\n', offset);
    if (nl < 0) throw new FileFormatError(`holds ${i} complete lines, the checkpoint expects ${keep}`, { file });
    offset = nl + 1;
  }
  if (offset < text.length) truncateSync(file, Buffer.byteLength(text.slice(0, offset)));
}

/**
 * Cuts elites.jsonl back to the elites of the generations a checkpoint
 * vouches for (generation < keep), dropping a torn last line. A run from
 * before elites.jsonl existed has none, and gets none.
 */
function repairElites(file, keep) {
  if (!existsSync(file)) return;
  const text = readFileSync(file, 'utf8');
  let offset = 0;
  for (;;) {
    const nl = text.indexOf('\n', offset);
    if (nl < 0) break;
    let line;
    try { line = JSON.parse(text.slice(offset, nl)); } catch { break; }
    if (!(line?.generation < keep)) break;
    offset = nl + 1;
  }
  if (offset < text.length) truncateSync(file, Buffer.byteLength(text.slice(0, offset)));
}

/**
 * The engine a resumed run must use: the one its checkpoint records. A
 * built-in engine is loaded by name; a custom adapter from the module the run
 * recorded, or from `given` when the user names it (it must be that build).
 */
async function resumeEngine(cp, given) {
  const rec = cp.doc.engine;
  let spec = given;
  if (spec === undefined) {
    if (BUILTIN_ADAPTERS[rec.name]) spec = rec.name;
    else if (cp.doc.engineModule) spec = cp.doc.engineModule;
    else {
      throw new ConfigError(`the run used engine "${rec.name}", which is not built in: give its adapter module (--engine PATH)`, { file: cp.file, path: 'engine' });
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
 * @property {import('../skeleton.js').SkeletonModel} [model]  required for a new run; a resumed run keeps its own
 * @property {string | object} [engine]  name, module path, adapter module or engine (default box2d-wasm; on
 *   resume, the run's own)
 * @property {Partial<import('../config.js').RunConfig>} [config]  a new run's settings; on resume only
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
 * @property {(run: { model: import('../skeleton.js').SkeletonModel, engine: import('../physics-adapter.js').Engine,
 *   config: import('../config.js').RunConfig, outDir: string, resumed: boolean, archived: string | null, threads: number | null }) => void} [onStart]
 *   called once everything is checked, before generation 0 (or the first resumed one); `threads`:
 *   the worker threads evaluating here (1: inline; null: a queue or a given evaluator)
 * @property {(g: { report: import('../evolve.js').GenerationReport, elite: import('../evolve.js').Elite, improved: boolean, evaluations: number }) => unknown} [onGeneration]
 *   awaited: a caller may hold the run between generations (the studio's pause)
 * @property {AbortSignal} [signal]  stops the run after the generation under way
 * @property {number | 'auto'} [workers]  see evolve()
 * @property {number} [evaluationTimeout]
 * @property {number} [retries]
 * @property {string} [queue]
 * @property {object} [queueTuning]
 * @property {import('../evaluator.js').Evaluator} [evaluator]  evaluate here instead (overrides workers and queue)
 */

/**
 * Runs an evolution into a directory, or resumes one.
 * @param {RunOptions} runOptions
 * @returns {Promise<import('../evolve.js').RunSummary & { files: Record<string, string>, outDir: string }>}
 */
export async function runEvolution(runOptions) {
  refuseUnknown(runOptions, RUN_OPTIONS);
  const {
    model: givenModel, engine: engineSpec, config: options, outDir: givenDir, signal, onGeneration, onStart,
    renderEvery = 0, render = {}, onRender, resume = false, force = false, checkpointEvery = 1,
    archiveMedia = true, onNotice, ...evaluation
  } = runOptions;
  let cp = null;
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
    engine = await resumeEngine(cp, engineSpec);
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
    outDir ??= defaultRunDir(model, config.seed);
    if (holdsRun(outDir) && !force) {
      throw new SkelevoError('already holds a run: pass --resume to continue it, --force to start over (its files move to replaced-N/), or choose another --out', { file: outDir });
    }
    engine = await loadEngine(engineSpec ?? DEFAULT_ENGINE);
  }
  // Rendering needs node-canvas: find out now, not after hours of evolution.
  if (renderEvery > 0) await loadCanvas();
  const archived = !resume && force ? archiveRun(outDir) : null;
  const files = {
    config: join(outDir, 'config.json'),
    elite: join(outDir, 'elite.json'),
    elites: join(outDir, 'elites.jsonl'),
    generations: join(outDir, 'generations.jsonl'),
    checkpoint: join(outDir, 'checkpoint.json'),
    ...(config.optimizer === 'map-elites' ? { archive: join(outDir, 'archive.json') } : {}),
  };
  const identity = engineIdentity(engine);
  const writeConfig = () => writeJsonAtomic(files.config, { version: 1, skelevo: VERSION, skeleton: model.name, config, engine: identity, runtime: runtimeIdentity() });
  let createdDir = false;
  let generationsWritten = 0;
  let state;
  if (cp) {
    state = cp.doc.state;
    generationsWritten = cp.doc.generationsWritten;
    repairGenerations(files.generations, generationsWritten);
    repairElites(files.elites, generationsWritten);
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
    createdDir = !existsSync(outDir);
    mkdirSync(outDir, { recursive: true });
    writeConfig();
    writeFileSync(files.generations, '');
    writeFileSync(files.elites, '');
  }
  // A custom adapter is recorded by module, so that resume can load it again.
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
        // a run from before elites.jsonl keeps going without one (its film has its last elite only)
        if (!cp || existsSync(files.elites)) appendJsonLine(files.elites, eliteLine(doc));
        if (renderEvery > 0) unrendered = doc;
      }
      appendJsonLine(files.generations, step.report);
      generationsWritten += 1;
      ran += 1;
      if (firstGoalGeneration === null && step.report.goalReached) firstGoalGeneration = step.report.generation;
      const last = step.report.generation === config.generations - 1 || (config.stopAtGoal && step.elite.goalReached)
        || budgetSpent(config, step.evaluations);
      if ((step.report.generation + 1) % checkpointEvery === 0 || last) {
        // The archive first, like the elite: the checkpoint never vouches
        // for an archive that is not on disk.
        if (files.archive) writeJsonAtomic(files.archive, archiveDocument({ model, config, engine, state: step.state }));
        writeJsonAtomic(files.checkpoint, {
          version: CHECKPOINT_FORMAT_VERSION, kind: 'skelevo-checkpoint', skelevo: VERSION, engine: identity,
          ...(engineModule ? { engineModule } : {}), runtime: runtimeIdentity(),
          skeleton: model.document, config, generationsWritten, firstGoalGeneration, state: step.state,
        });
      }
      if (unrendered && step.report.generation - lastRendered >= renderEvery) await renderElite(unrendered);
      yield step;
    }
  }

  let summary;
  try {
    summary = await collectRun(withFiles(evolveGenerations({ model, engine, config, signal, resume: state, ...evaluation })),
      { config, resume: state, onGeneration });
  } catch (e) {
    // A new run that fails before its first generation (no Redis, an engine
    // that will not start) leaves nothing behind, so that it can simply be
    // run again; a run with results keeps them.
    if (!cp && ran === 0) {
      for (const f of [files.config, files.generations, files.elites]) rmSync(f, { force: true });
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
  return { generation, fitness, goalReached, steps, ...(gait ? { gait } : {}), chromosome };
}

/** The Elite of a checkpointed individual. */
function pickElite(ind) {
  const d = ind.details ?? {};
  return { fitness: d.fitness, generation: ind.generation, steps: d.steps, goalReached: d.goalReached };
}
