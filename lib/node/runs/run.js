// A run on disk: evolve() plus the files it leaves in the output directory,
// and the rules for starting, replacing and resuming one. elite.json,
// config.json and checkpoint.json are replaced atomically;
// generations.jsonl gets one line per finished generation, and elites.jsonl
// one per improved elite (its generation, chromosome and fitness: what the
// evolution film replays), and champions.jsonl one per generation kept
// (lib/run/champions.js: its best few and its spread, for a timelapse).
// Each generation writes, in order: the elite (if it improved) and its
// elites.jsonl line, its generations line, its champions line, the checkpoint.
// A kill at any instant therefore leaves a checkpoint and at most one line
// (perhaps torn) past it in each file, which resume cuts off and recomputes
// identically.
import { mkdirSync, existsSync, renameSync, rmSync, rmdirSync } from 'node:fs';
import { join } from 'node:path';
import { runNodeGenerations } from './evolve.js';
import { plannedThreads } from '../evaluation/choose-evaluator.js';
import { checkWorkersOption } from '../evaluation/worker-count.js';
import { collectRun, runIsComplete, budgetSpent, NODE_ONLY } from '../../run/evolve.js';
import { keepsChampions } from '../../run/champions.js';
import { refuseUnknown } from '../../support/options.js';
import { createEliteDocument, eliteLine } from '../../run/elite.js';
import { VERSION } from '../../support/version.js';
import { appendJsonLine, readJsonFile, writeJsonAtomic, ensureDirectory, createEmptyFile, truncateFile } from '../io/files.js';
import { RUN_FILES, RUN_MARKER, holdsRun, isMarkedRun, writeRunMarker, runFilesOf, runFilesState } from './run-files.js';
import { lockRun } from './run-lock.js';
import { emptyChain, extendChain, eliteHash, sealCheckpoint } from '../documents/checkpoint-integrity.js';
import { isPreparedRun, defaultRunDir, RUN_REQUEST } from './prepare.js';
import { prepareReplay, renderGif } from '../render/render.js';
import { loadCanvas } from '../render/canvas.js';
import { BUILTIN_ADAPTERS } from '../engines/engine-loader.js';
import { engineIdentity } from '../../simulation/engine-identity.js';
import { runtimeIdentity } from '../../support/runtime.js';
import { ConfigError, SkelevoError } from '../../support/errors.js';
import { stateEvaluations } from '../../run/optimizer.js';
import { archiveDocument } from '../../run/archive-document.js';
import { writeArchiveMedia } from '../render/archive-media.js';
export { readCheckpoint, parseCheckpoint } from '../documents/checkpoint-file.js';
import { eliteOfIndividual } from '../documents/checkpoint-file.js';

export { RUN_FILES };

/** The size of the GIFs renderEvery draws while a run goes: smaller than a render's, to cost the run little. */
export const PROGRESS_RENDER = Object.freeze({ width: 480, height: 270 });

/**
 * config.json's version: 3 measures the feet (its "locomotion" is today's:
 * lib/run/versions.js); 2 names the creature `creature` (1 called it
 * `skeleton`, the word elites and checkpoints use for the whole document).
 */
export const CONFIG_FILE_VERSION = 3;

/**
 * 4 measures the feet (its "locomotion" is today's: lib/run/versions.js) and
 * hashes `integrity`'s list of files with the content; 3 added `integrity`
 * (checkpoint-integrity.js); versions 1 and 2, which have none, still resume,
 * with a notice.
 */
export const CHECKPOINT_FORMAT_VERSION = 4;

/**
 * What runEvolution() takes beside the prepared run: how and where it
 * evaluates and what it tells its caller, none of which changes its result.
 */
const RUNTIME_OPTIONS = Object.freeze([
  'run', 'signal', 'onStart', 'onGeneration', 'onNotice', 'onRender', 'renderEvery', 'render', 'checkpointEvery', 'archiveMedia',
  ...NODE_ONLY, 'evaluator', 'eigen',
]);

export { defaultRunDir };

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
 * Cuts a JSON-lines file back to the lines a checkpoint vouches for, dropping any written after it (and a torn last line).
 * @param {string} file
 * @param {import('../documents/checkpoint-integrity.js').LineChain | null} chain
 */
function cutBack(file, chain) {
  if (chain && existsSync(file)) truncateFile(file, chain.bytes);
}

/**
 * @typedef {object} RunOptions  a prepared run and what it needs at run time (none of it changes the result)
 * @property {Readonly<import('./prepare.js').PreparedRun>} run  the run, as prepareRun() made it (its creature,
 *   settings, engine, directory, and the checkpoint it resumes from, all checked once there)
 * @property {number} [checkpointEvery]  generations between checkpoints (1)
 * @property {number} [renderEvery]  render the elite to renders/generation-NNNNN.gif when it improves, at
 *   most every this many generations, and the final elite at the end (0: never; needs node-canvas)
 * @property {object} [render]  renderGif options for those GIFs (default PROGRESS_RENDER)
 * @property {(file: string) => void} [onRender]
 * @property {boolean} [archiveMedia]  with MAP-Elites, draw archive.png and gallery.gif at the end (true; needs
 *   node-canvas, and is skipped with a notice without it)
 * @property {(message: string) => void} [onNotice]  something the user should know that is not an error (a
 *   skipped picture)
 * @property {(run: { model: import('../../creature/skeleton.js').SkeletonModel, engine: import('../../simulation/physics-adapter.js').Engine,
 *   config: import('../../run/config.js').RunConfig, outDir: string, resumed: boolean, archived: string | null, threads: number | null,
 *   workers: number | 'auto' }) => void} [onStart]
 *   called once everything is checked, before generation 0 (or the first resumed one); `threads`:
 *   the worker threads evaluating here (1: inline; null: a queue or a given evaluator); `workers`: the
 *   option as it applies ('auto' unless a count was given)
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
 * What runEvolution() gives: evolve()'s summary, and where the run's files are.
 * Its `elite` is null only when `signal` stopped a new run before its first
 * generation ended (a resumed run always has at least its checkpoint's elite).
 * @typedef {import('../../run/evolve.js').RunSummary & { files: import('./run-files.js').RunFiles, outDir: string }} RunOnDisk
 */

/**
 * A run on disk with an elite: what runEvolution() gives without a signal,
 * since every new run then finishes its first generation and every resumed
 * one has its checkpoint's.
 * @typedef {RunOnDisk & { elite: import('../../run/evolve.js').Elite }} CompleteRunOnDisk
 */

/**
 * Runs an evolution into a directory, or resumes one. Without a signal the
 * result always has an elite; with one, `elite` is null when the signal
 * stopped a new run before its first generation ended.
 * @overload
 * @param {RunOptions & { signal?: undefined }} runOptions
 * @returns {Promise<CompleteRunOnDisk>}
 */
/**
 * @overload
 * @param {RunOptions} runOptions
 * @returns {Promise<RunOnDisk>}
 */
/**
 * @param {RunOptions} runOptions
 * @returns {Promise<RunOnDisk>}
 */
export async function runEvolution(runOptions) {
  refuseRunParts(runOptions);
  refuseUnknown(runOptions, RUNTIME_OPTIONS);
  const {
    run, signal, onGeneration, onStart, renderEvery = 0, render = PROGRESS_RENDER, onRender, checkpointEvery = 1,
    archiveMedia = true, onNotice, ...evaluation
  } = runOptions;
  // Rendering needs node-canvas: find out now, not after hours of evolution.
  if (renderEvery > 0) await loadCanvas();
  const createdDir = run.resume ? false : ensureDirectory(run.outDir);
  let lock;
  try {
    lock = lockRun(run.outDir, run.resume ? 'resume' : 'evolve');
  } catch (e) {
    // the directory it made, if it is still empty: a writer that holds it now has put its lock there
    if (createdDir) try { rmdirSync(run.outDir); } catch { /* not empty: another run's */ }
    throw e;
  }
  try {
    refuseChangedSince(run);
    return await writeRun(run, {
      createdDir, signal, onGeneration, onStart, renderEvery, render, onRender, checkpointEvery, archiveMedia, onNotice, evaluation,
    });
  } finally {
    lock.release();
  }
}

/**
 * What another writer may have done between the run's checks and its lock:
 * started a run in the directory, or added a generation to the one resumed.
 * @param {Readonly<import('./prepare.js').PreparedRun>} run
 */
function refuseChangedSince(run) {
  if (run.resume) {
    if (runFilesState(run.outDir) !== run.resume.state) {
      throw new SkelevoError('changed after it was checked for resume (another writer was at work): resume it again', { file: run.outDir });
    }
  } else if (!run.force && holdsRun(run.outDir)) {
    throw new SkelevoError('already holds a run (started after this one was checked): pass --resume to continue it, --force to start over, or choose another --out', { file: run.outDir });
  }
}

/**
 * The run, its lock held.
 * @param {Readonly<import('./prepare.js').PreparedRun>} run
 * @param {{ createdDir: boolean, renderEvery: number, render: object, checkpointEvery: number, archiveMedia: boolean,
 *   evaluation: Pick<RunOptions, 'workers' | 'evaluationTimeout' | 'retries' | 'queue' | 'queueTuning' | 'evaluator'> }
 *   & Pick<RunOptions, 'signal' | 'onGeneration' | 'onStart' | 'onRender' | 'onNotice'>} options  runEvolution's, defaults filled in
 */
async function writeRun(run, { createdDir, signal, onGeneration, onStart, renderEvery, render, onRender, checkpointEvery, archiveMedia, onNotice, evaluation }) {
  const { model, config, engine, outDir } = run;
  const cp = run.resume?.checkpoint ?? null;
  const chains = run.resume?.chains ?? null;
  if (cp && !cp.sealed) {
    onNotice?.(`${cp.file} has no integrity hash (it was written by skelevo before version 3 of the checkpoint format): it and the run's files were checked for consistency only`);
  }
  const archived = run.force ? archiveRun(outDir) : null;
  const files = runFilesOf(outDir, config);
  const identity = engineIdentity(engine);
  const writeConfig = () => writeJsonAtomic(files.config, { version: CONFIG_FILE_VERSION, skelevo: VERSION, creature: model.name, config, engine: identity, runtime: runtimeIdentity() });
  // A new run that fails before its first generation (a full disk, no
  // Redis, an engine that will not start) leaves nothing behind, so that it
  // can simply be run again; a run with results keeps them.
  const forgetNewRun = () => {
    for (const f of [files.config, files.generations, files.elites, files.champions, join(outDir, RUN_MARKER)]) rmSync(f, { force: true });
    if (createdDir) rmSync(outDir, { recursive: true, force: true });
  };
  let generationsWritten = 0;
  let state;
  // what the next checkpoint vouches for: the JSON-lines files as far as they
  // are written, and elite.json (checkpoint-integrity.js)
  let generationsChain = emptyChain();
  let elitesChain = /** @type {import('../documents/checkpoint-integrity.js').LineChain | null} */ (emptyChain());
  let championsChain = /** @type {import('../documents/checkpoint-integrity.js').LineChain | null} */ (emptyChain());
  /** @type {string | null} */
  let eliteFileHash = null;
  if (cp) {
    // Everything has been checked: only now is anything written.
    state = cp.doc.state;
    generationsWritten = cp.doc.generationsWritten;
    // (a resumed run has its chains)
    ({ generations: generationsChain, elites: elitesChain, champions: championsChain } = /** @type {NonNullable<typeof chains>} */ (chains));
    cutBack(files.generations, generationsChain);
    cutBack(files.elites, elitesChain);
    cutBack(files.champions, championsChain);
    if (/** @type {NonNullable<typeof chains>} */ (chains).elite === 'after') {
      // found after the checkpoint, and found again by the generations resume recomputes:
      // until then, elite.json is the checkpoint's own
      const best = cp.doc.state.best[0];
      if (best) writeJsonAtomic(files.elite, eliteOfIndividual(cp, best, config));
      else rmSync(files.elite, { force: true });
    }
    if (existsSync(files.elite)) eliteFileHash = eliteHash(readJsonFile(files.elite, { links: 'refuse' }));
    if (!isMarkedRun(outDir)) writeRunMarker(outDir); // a run from before the marker
    if (config.generations !== cp.config.generations || config.evaluations !== cp.config.evaluations) {
      writeConfig();
      // The elite on disk names the run's settings too: with the new limit, it
      // is what the uninterrupted run with that limit would have written.
      if (existsSync(files.elite)) {
        const doc = /** @type {any} */ (readJsonFile(files.elite, { links: 'refuse' }));
        if (doc && typeof doc === 'object' && doc.config) writeJsonAtomic(files.elite, { ...doc, config });
      }
    }
  } else {
    try {
      writeRunMarker(outDir);
      writeConfig();
      createEmptyFile(files.generations);
      createEmptyFile(files.elites);
      createEmptyFile(files.champions);
    } catch (e) {
      forgetNewRun();
      throw e;
    }
  }
  // A custom adapter's module is recorded as a hint for the user who resumes
  // the run (resume never loads it: --engine PATH names it).
  const engineModule = engine.specifier && !Object.values(BUILTIN_ADAPTERS).includes(engine.specifier) ? engine.specifier : undefined;
  let firstGoalGeneration = cp?.doc.firstGoalGeneration ?? null;
  let ran = 0;
  let lastRendered = -Infinity;
  /** @type {ReturnType<typeof createEliteDocument> | null} */
  let unrendered = null;
  /** @param {ReturnType<typeof createEliteDocument>} doc */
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
    workers: checkWorkersOption(evaluation.workers),
  });

  /** @param {ReturnType<typeof runNodeGenerations>} steps */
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
      // a run from before champions.jsonl keeps going without one (its timelapse has its improved elites)
      if (championsChain && step.champions && keepsChampions(step.report.generation)) {
        championsChain = extendChain(championsChain, appendJsonLine(files.champions, step.champions));
      }
      generationsWritten += 1;
      ran += 1;
      if (firstGoalGeneration === null && step.report.goalReached) firstGoalGeneration = step.report.generation;
      const last = step.report.generation === config.generations - 1 || (config.stopAtGoal && step.elite.goalReached)
        || budgetSpent(config, step.evaluations);
      if ((step.report.generation + 1) % checkpointEvery === 0 || last) {
        // The archive first, like the elite: the checkpoint never vouches
        // for an archive that is not on disk.
        // (a run with an archive is a MAP-Elites run)
        if (files.archive) writeJsonAtomic(files.archive, archiveDocument({ model, config, engine, state: /** @type {import('../../optimizers/map-elites/map-elites.js').MapElitesState} */ (step.state) }));
        writeJsonAtomic(files.checkpoint, sealCheckpoint({
          version: CHECKPOINT_FORMAT_VERSION, kind: 'skelevo-checkpoint', skelevo: VERSION, engine: identity,
          ...(engineModule ? { engineModule } : {}), runtime: runtimeIdentity(),
          skeleton: model.document, config, generationsWritten, firstGoalGeneration, state: step.state,
        }, { generations: generationsChain, elites: elitesChain, champions: championsChain, elite: eliteFileHash }), { compact: true });
      }
      if (unrendered && step.report.generation - lastRendered >= renderEvery) await renderElite(unrendered);
      yield step;
    }
  }

  let summary;
  try {
    summary = await collectRun(withFiles(runNodeGenerations({ model, engine, config, signal, resume: state, onNotice, ...evaluation })),
      { config, resume: state, onGeneration });
  } catch (e) {
    if (!cp && ran === 0) forgetNewRun();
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
 * Only a prepared run starts: its parts (a creature, settings, a directory,
 * resume) are prepareRun()'s to check, so there is one door to a run.
 * @param {unknown} runOptions
 */
function refuseRunParts(runOptions) {
  const o = /** @type {Record<string, unknown>} */ (runOptions ?? {});
  const part = RUN_REQUEST.find((k) => o[k] !== undefined);
  if (part) throw new ConfigError('is part of a run request: give it to prepareRun() and pass its result as runEvolution({ run })', { path: part });
  if (o.run === undefined) throw new ConfigError('required: the run from prepareRun() (runEvolution({ run: await prepareRun({ model, config, outDir }) }))', { path: 'run' });
  if (!isPreparedRun(o.run)) throw new ConfigError('expected a run from prepareRun()', { path: 'run' });
}

/**
 * The Elite of a checkpointed individual.
 * @param {{ generation: number, details?: unknown }} ind  its details: its evaluation's result
 */
function pickElite(ind) {
  // (a checkpoint's individuals carry their evaluation's result)
  const d = /** @type {import('../../run/evaluator.js').EvaluationResult} */ (ind.details ?? {});
  return { fitness: d.fitness, generation: ind.generation, steps: d.steps, goalReached: d.goalReached };
}
