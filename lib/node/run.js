// A run on disk: evolve() plus the files it leaves in the output directory.
// elite.json, config.json and checkpoint.json are replaced atomically;
// generations.jsonl gets one line per finished generation. Each generation
// writes, in order: the elite (if it improved), its line, the checkpoint. A
// kill at any instant therefore leaves a checkpoint and at most one line
// (perhaps torn) past it, which resume cuts off and recomputes identically.
import { mkdirSync, writeFileSync, readFileSync, existsSync, renameSync, truncateSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { evolveGenerations } from './evolve.js';
import { createEliteDocument } from '../elite.js';
import { resolveConfig } from '../config.js';
import { VERSION } from '../version.js';
import { appendJsonLine, readJsonFile, writeJsonAtomic } from './files.js';
import { prepareReplay, renderGif } from './render.js';
import { checkDocument } from '../documents.js';
import { validateSkeleton } from '../skeleton.js';
import { validateChromosome } from '../chromosome.js';
import { SkelevoError, FileFormatError } from '../errors.js';

export const RUN_FILES = ['config.json', 'elite.json', 'generations.jsonl', 'checkpoint.json'];

const engineId = (engine) => ({ name: engine.name, version: engine.version, ...(engine.build ? { build: engine.build } : {}) });

/**
 * Whether `dir` already holds (part of) a run.
 * @param {string} dir
 */
export function holdsRun(dir) {
  return existsSync(dir) && RUN_FILES.some((f) => existsSync(join(dir, f)));
}

/**
 * Moves an earlier run's files out of the way, into DIR/replaced-N/, so that
 * --force never destroys an earlier result.
 * @param {string} dir
 * @returns {string | null} where they went
 */
export function archiveRun(dir) {
  if (!holdsRun(dir)) return null;
  let n = 1;
  while (existsSync(join(dir, `replaced-${n}`))) n += 1;
  const to = join(dir, `replaced-${n}`);
  mkdirSync(to);
  for (const f of [...RUN_FILES, 'renders']) if (existsSync(join(dir, f))) renameSync(join(dir, f), join(to, f));
  return to;
}

/**
 * Reads and checks a run directory's checkpoint.
 * @param {string} dir
 */
export function readCheckpoint(dir) {
  const file = join(dir, 'checkpoint.json');
  if (!existsSync(file)) {
    throw new SkelevoError(`no checkpoint.json: nothing to resume (was the run started by skelevo ${VERSION.split('.')[0]}.x, and did it finish a generation?)`, { file: dir });
  }
  const doc = checkDocument('checkpoint', readJsonFile(file), { file });
  const model = validateSkeleton(doc.skeleton, { file, path: 'skeleton' });
  const config = resolveConfig(doc.config, { file });
  for (const [k, list] of [['population', doc.state.population], ['best', doc.state.best]]) {
    list.forEach((ind, i) => validateChromosome(ind.chromosome, model.joints.length, { file, path: `state.${k}[${i}].chromosome` }));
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
 * @param {object} options
 * @param {import('../skeleton.js').SkeletonModel} options.model
 * @param {import('../physics-adapter.js').Engine} options.engine
 * @param {Partial<import('../config.js').RunConfig>} [options.config]
 * @param {string} options.outDir
 * @param {AbortSignal} [options.signal]
 * @param {(g: { report: import('../evolve.js').GenerationReport, elite: import('../evolve.js').Elite, improved: boolean }) => void} [options.onGeneration]
 * @param {number} [options.workers]  worker threads, see evolve()
 * @param {number} [options.evaluationTimeout]
 * @param {number} [options.retries]
 * @param {number} [options.renderEvery]  render the elite to renders/generation-NNNNN.gif when it
 *   improves, at most every this many generations, and the final elite at the end (0: never)
 * @param {object} [options.render]  renderGif options for those GIFs
 * @param {(file: string) => void} [options.onRender]
 * @param {boolean} [options.resume]  continue the run in outDir from its checkpoint (model and
 *   config come from the checkpoint; `generations` in config may raise the limit)
 * @param {number} [options.checkpointEvery]  generations between checkpoints (1)
 */
export async function runEvolution({
  model: givenModel, engine, config: options, outDir, signal, onGeneration, renderEvery = 0, render = {}, onRender,
  resume = false, checkpointEvery = 1, ...evaluation
}) {
  const files = {
    config: join(outDir, 'config.json'),
    elite: join(outDir, 'elite.json'),
    generations: join(outDir, 'generations.jsonl'),
    checkpoint: join(outDir, 'checkpoint.json'),
  };
  let model = givenModel;
  let createdDir = false;
  let config;
  let state;
  let generationsWritten = 0;
  let firstGoalGeneration = null;
  if (resume) {
    const cp = readCheckpoint(outDir);
    const rec = cp.doc.engine;
    if (rec.name !== engine.name || rec.version !== engine.version || (rec.build ?? engine.build) !== engine.build) {
      throw new SkelevoError(`the run used engine ${rec.name} ${rec.version}${rec.build ? ` (${rec.build})` : ''}, `
        + `not ${engine.name} ${engine.version}: resuming on another engine would not give the run's result`, { file: cp.file, path: 'engine' });
    }
    model = cp.model;
    // Only the generation limit may change on resume; everything else would
    // make the result differ from the uninterrupted run.
    config = resolveConfig({ ...cp.config, ...(options?.generations ? { generations: options.generations } : {}) });
    state = cp.doc.state;
    generationsWritten = cp.doc.generationsWritten;
    firstGoalGeneration = cp.doc.firstGoalGeneration ?? null;
    repairGenerations(files.generations, generationsWritten);
    if (config.generations !== cp.config.generations) {
      writeJsonAtomic(files.config, { version: 1, skelevo: VERSION, skeleton: model.name, config, engine: engineId(engine) });
    }
  } else {
    config = resolveConfig(options);
    createdDir = !existsSync(outDir);
    mkdirSync(outDir, { recursive: true });
    writeJsonAtomic(files.config, { version: 1, skelevo: VERSION, skeleton: model.name, config, engine: engineId(engine) });
    writeFileSync(files.generations, '');
  }
  let elite = state?.best[0] ? { chromosome: state.best[0].chromosome, ...pickElite(state.best[0]) } : null;
  let generations = 0;
  let lastRendered = -Infinity;
  let unrendered = null;
  const renderElite = async (doc) => {
    const file = join(outDir, 'renders', `generation-${String(doc.generation).padStart(5, '0')}.gif`);
    await renderGif(prepareReplay(doc, engine), file, render);
    lastRendered = doc.generation;
    unrendered = null;
    onRender?.(file);
  };
  try {
    for await (const step of evolveGenerations({ model, engine, config, signal, resume: state, ...evaluation })) {
      // The elite file first: generations.jsonl never names an elite that is
      // not on disk yet.
      if (step.improved) {
        const doc = createEliteDocument({ model, elite: step.elite, config, engine });
        writeJsonAtomic(files.elite, doc);
        if (renderEvery > 0) unrendered = doc;
      }
      appendJsonLine(files.generations, step.report);
      generationsWritten += 1;
      elite = step.elite;
      generations += 1;
      if (firstGoalGeneration === null && step.report.goalReached) firstGoalGeneration = step.report.generation;
      const last = step.report.generation === config.generations - 1 || (config.stopAtGoal && step.elite.goalReached);
      if ((step.report.generation + 1) % checkpointEvery === 0 || last) {
        writeJsonAtomic(files.checkpoint, {
          version: 1, kind: 'skelevo-checkpoint', skelevo: VERSION, engine: engineId(engine),
          skeleton: model.document, config, generationsWritten, firstGoalGeneration, state: step.state,
        });
      }
      if (unrendered && step.report.generation - lastRendered >= renderEvery) await renderElite(unrendered);
      // awaited: a caller may hold the run between generations (the studio's pause)
      await onGeneration?.(step);
    }
  } catch (e) {
    // A new run that fails before its first generation (no Redis, an engine
    // that will not start) leaves nothing behind, so that it can simply be
    // run again; a run with results keeps them.
    if (!resume && generations === 0) {
      for (const f of [files.config, files.generations]) rmSync(f, { force: true });
      if (createdDir) rmSync(outDir, { recursive: true, force: true });
    }
    throw e;
  }
  if (unrendered) await renderElite(unrendered);
  const done = (state?.generation ?? 0) + generations;
  return { elite, generations: done, firstGoalGeneration, files, stopped: done < config.generations && !(config.stopAtGoal && elite?.goalReached) };
}

/** The Elite of a checkpointed individual. */
function pickElite(ind) {
  const d = ind.details ?? {};
  return { fitness: d.fitness, generation: ind.generation, steps: d.steps, goalReached: d.goalReached };
}

/**
 * Reads an elite file's JSON (parseEliteDocument checks it).
 * @param {string} file
 */
export function readEliteFile(file) {
  return readJsonFile(file);
}
