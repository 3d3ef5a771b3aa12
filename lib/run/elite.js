// The elite document (elite.json): everything needed to replay an individual
// exactly, and the reference report's import/export format in spirit.
import { validateSkeleton } from '../creature/skeleton.js';
import { controllerSpec, validateControllerChromosome } from '../controllers/index.js';
import { resolveConfig } from './config.js';
import { FileFormatError, SkeletonError, ConfigError } from '../support/errors.js';
import { LIBRARY_LIMITS } from '../support/limits.js';
import { checkBoneCount } from '../support/limit-checks.js';
import { checkRunLimits } from './run-limits.js';
import { VERSION } from '../support/version.js';
import { checkDocument } from '../support/documents.js';
import { engineIdentity } from '../simulation/engine-identity.js';
import { runtimeIdentity } from '../support/runtime.js';
import { resolveScoring } from '../fitness/index.js';

/** 2 adds `controller` (its kind and settings); version-1 elites (the report's open loop) still load and replay. */
export const ELITE_FORMAT_VERSION = 2;

/**
 * @param {object} args
 * @param {import('../creature/skeleton.js').SkeletonModel} args.model
 * @param {import('./evolve.js').Elite} args.elite
 * @param {import('./config.js').RunConfig} args.config
 * @param {import('../simulation/physics-adapter.js').Engine} args.engine
 */
export function createEliteDocument({ model, elite, config, engine }) {
  return {
    version: ELITE_FORMAT_VERSION,
    skeleton: model.document,
    controller: controllerSpec(config),
    chromosome: elite.chromosome,
    fitness: elite.fitness,
    goalReached: elite.goalReached,
    steps: elite.steps,
    generation: elite.generation,
    ...(elite.gait ? { gait: elite.gait } : {}),
    ...(elite.walk ? { walk: elite.walk } : {}),
    seed: config.seed,
    config,
    engine: engineIdentity(engine),
    runtime: runtimeIdentity(),
    skelevo: VERSION,
  };
}

/**
 * @typedef {object} ParsedElite  an elite document, checked and ready to replay
 * @property {import('../creature/skeleton.js').SkeletonModel} model
 * @property {number[]} chromosome
 * @property {import('../controllers/index.js').ControllerSpec} controller  (version 1: the report's open loop)
 * @property {import('../fitness/index.js').FitnessTerms} fitness  the recorded terms
 * @property {import('./config.js').RunConfig} config
 * @property {import('../simulation/engine-identity.js').EngineIdentity} [engine]
 * @property {import('../support/runtime.js').RuntimeIdentity} [runtime]
 * @property {number} [generation]
 * @property {import('../gait/metrics.js').GaitMetrics} [gait]  as recorded
 * @property {import('../gait/walk.js').WalkVerdict} [walk]  as recorded
 * @property {object} document  the document as given
 * @property {string} [file]
 */

const parsed = new WeakSet();

/** Whether `x` came from parseEliteDocument (so it need not be checked again). */
export const isParsedElite = (x) => typeof x === 'object' && x !== null && parsed.has(x);

/**
 * Checks an elite document and returns its parts, ready to replay.
 * @param {unknown} doc
 * @param {{ file?: string, limits?: import('../support/limits.js').Limits }} [where]  limits: a profile tighter
 *   than the library's (lib/support/limits.js) the elite must keep too (its config's errors then name `config.`)
 * @returns {ParsedElite}
 */
export function parseEliteDocument(doc, { file, limits } = {}) {
  if (isParsedElite(doc) && !limits) return /** @type {ParsedElite} */ (doc);
  const d = /** @type {any} */ (doc);
  if (typeof d !== 'object' || d === null || Array.isArray(d)) throw new FileFormatError('expected an elite object', { file });
  if (d.skeleton === undefined) throw new FileFormatError('required field is missing (is this an elite file?)', { file, path: 'skeleton' });
  checkBoneCount(d.skeleton, limits ?? LIBRARY_LIMITS, (message, path) => { throw new SkeletonError(message, { file, path: `skeleton.${path}` }); });
  checkDocument('elite', d, { file });
  const model = validateSkeleton(d.skeleton, { file, path: 'skeleton', ...(limits ? { limits } : {}) });
  let config;
  try {
    config = resolveConfig(d.config, { file, run: false, ...(limits ? { limits } : {}) });
    checkRunLimits(model, config, { file, run: false, ...(limits ? { limits } : {}) });
  } catch (e) {
    if (limits && e instanceof ConfigError && e.path) e.path = `config.${e.path}`;
    throw e;
  }
  const controller = controllerSpec(config);
  // The controller a document names must be its config's (a hand edit of one alone would replay another).
  if (d.controller !== undefined && (d.controller.kind !== controller.kind || JSON.stringify(d.controller.settings) !== JSON.stringify(controller.settings))) {
    throw new FileFormatError(`the controller (${d.controller.kind}) differs from the one its config runs (${controller.kind}, ${JSON.stringify(controller.settings)})`, { file, path: 'controller' });
  }
  validateControllerChromosome(d.chromosome, model, controller, { file });
  const profile = resolveScoring(config.fitness, config.task, { file });
  for (const t of profile.terms) {
    if (typeof d.fitness[t] !== 'number') throw new FileFormatError(`required field is missing (a term of the "${profile.name}" fitness profile)`, { file, path: `fitness.${t}` });
  }
  const stray = Object.keys(d.fitness).find((t) => !profile.terms.includes(t));
  if (stray) throw new FileFormatError(`unknown term: the "${profile.name}" fitness profile has ${profile.terms.join(', ')}`, { file, path: `fitness.${stray}` });
  const out = {
    model, chromosome: d.chromosome, controller, fitness: d.fitness, config, engine: d.engine, runtime: d.runtime,
    generation: d.generation, gait: d.gait, walk: d.walk, document: d, file,
  };
  parsed.add(out);
  return out;
}
