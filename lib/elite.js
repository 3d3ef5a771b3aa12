// The elite document (elite.json): everything needed to replay an individual
// exactly, and the reference report's import/export format in spirit.
import { validateSkeleton } from './skeleton.js';
import { validateChromosome } from './chromosome.js';
import { resolveConfig } from './config.js';
import { FileFormatError } from './errors.js';
import { VERSION } from './version.js';

export const ELITE_FORMAT_VERSION = 1;

/**
 * @param {object} args
 * @param {import('./skeleton.js').SkeletonModel} args.model
 * @param {import('./evolve.js').Elite} args.elite
 * @param {import('./config.js').RunConfig} args.config
 * @param {import('./physics-adapter.js').Engine} args.engine
 */
export function createEliteDocument({ model, elite, config, engine }) {
  return {
    version: ELITE_FORMAT_VERSION,
    skeleton: model.document,
    chromosome: elite.chromosome,
    fitness: elite.fitness,
    goalReached: elite.goalReached,
    steps: elite.steps,
    generation: elite.generation,
    seed: config.seed,
    config,
    engine: { name: engine.name, version: engine.version, ...(engine.build ? { build: engine.build } : {}) },
    skelevo: VERSION,
  };
}

const FITNESS_KEYS = ['total', 'distance', 'backtrack', 'headContact', 'time'];

/**
 * Checks an elite document and returns its parts, ready to replay.
 * @param {unknown} doc
 * @param {{ file?: string }} [where]
 */
export function parseEliteDocument(doc, { file } = {}) {
  const d = /** @type {any} */ (doc);
  if (typeof d !== 'object' || d === null || Array.isArray(d)) throw new FileFormatError('expected an elite object', { file });
  if (d.version !== ELITE_FORMAT_VERSION) {
    throw new FileFormatError(`expected ${ELITE_FORMAT_VERSION}, found ${JSON.stringify(d.version)}`, { file, path: 'version' });
  }
  if (d.skeleton === undefined) throw new FileFormatError('required field is missing (is this an elite file?)', { file, path: 'skeleton' });
  let model;
  try {
    model = validateSkeleton(d.skeleton, { file });
  } catch (e) {
    if (e.path !== undefined) e.path = `skeleton.${e.path}`;
    throw e;
  }
  validateChromosome(d.chromosome, model.joints.length, { file });
  if (typeof d.fitness !== 'object' || d.fitness === null) throw new FileFormatError('expected an object of fitness terms', { file, path: 'fitness' });
  for (const k of FITNESS_KEYS) {
    if (typeof d.fitness[k] !== 'number') throw new FileFormatError(`expected a number, found ${JSON.stringify(d.fitness[k])}`, { file, path: `fitness.${k}` });
  }
  if (typeof d.config !== 'object' || d.config === null) throw new FileFormatError('expected the run configuration object', { file, path: 'config' });
  const config = resolveConfig(d.config, { file });
  return { model, chromosome: d.chromosome, fitness: d.fitness, config, engine: d.engine, generation: d.generation };
}
