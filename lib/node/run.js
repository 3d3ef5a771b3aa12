// A run on disk: evolve() plus the files it leaves in the output directory.
// elite.json and config.json are replaced atomically; generations.jsonl gets
// one line per finished generation, so a run stopped at any point leaves the
// files of its last completed generation intact.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { evolveGenerations } from './evolve.js';
import { createEliteDocument } from '../elite.js';
import { resolveConfig } from '../config.js';
import { VERSION } from '../version.js';
import { appendJsonLine, readJsonFile, writeJsonAtomic } from './files.js';
import { replayElite } from '../replay.js';
import { prepareReplay, renderGif } from './render.js';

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
 */
export async function runEvolution({ model, engine, config: options, outDir, signal, onGeneration, renderEvery = 0, render = {}, onRender, ...evaluation }) {
  const config = resolveConfig(options);
  mkdirSync(outDir, { recursive: true });
  const files = {
    config: join(outDir, 'config.json'),
    elite: join(outDir, 'elite.json'),
    generations: join(outDir, 'generations.jsonl'),
  };
  writeJsonAtomic(files.config, {
    version: 1, skelevo: VERSION, skeleton: model.name, config,
    engine: { name: engine.name, version: engine.version, ...(engine.build ? { build: engine.build } : {}) },
  });
  writeFileSync(files.generations, '');
  let elite = null;
  let firstGoalGeneration = null;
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
  for await (const step of evolveGenerations({ model, engine, config, signal, ...evaluation })) {
    // The elite file first: generations.jsonl never names an elite that is
    // not on disk yet.
    if (step.improved) {
      const doc = createEliteDocument({ model, elite: step.elite, config, engine });
      writeJsonAtomic(files.elite, doc);
      if (renderEvery > 0) unrendered = doc;
    }
    appendJsonLine(files.generations, step.report);
    if (unrendered && step.report.generation - lastRendered >= renderEvery) await renderElite(unrendered);
    elite = step.elite;
    generations += 1;
    if (firstGoalGeneration === null && step.report.goalReached) firstGoalGeneration = step.report.generation;
    onGeneration?.(step);
  }
  if (unrendered) await renderElite(unrendered);
  return { elite, generations, firstGoalGeneration, files, stopped: generations < config.generations && !(config.stopAtGoal && elite?.goalReached) };
}

/**
 * Reads and checks an elite file.
 * @param {string} file
 */
export function readEliteFile(file) {
  return readJsonFile(file);
}

export { replayElite };
