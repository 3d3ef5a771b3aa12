// The elite document (elite.json): everything needed to replay an individual
// exactly, and the reference report's import/export format in spirit.
import { validateSkeleton } from '../creature/skeleton.js';
import { controllerSpec, validateControllerChromosome } from '../controllers/index.js';
import { bodyFacts } from '../creature/body-facts.js';
import { validateGenes } from '../genome/chromosome.js';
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
import { bodySpec, bodyPlan } from '../creature/body.js';
import { splitChromosome } from './genes.js';
import { recordedConfig } from './versions.js';

/**
 * 4 measures the feet: its "locomotion" is the profile with the leg length
 * and effort, and its walk verdict has the feet's fields (an older file's
 * "locomotion" is read as "locomotion-v1": lib/run/versions.js). 3 keeps each
 * fact in one place: the controller, the seed and an evolving body's mode and
 * range are the config's, and no longer repeated beside it (`body` holds the
 * genes only). 2 added `controller`; 1 is the report's open loop. Every
 * version loads and replays: an older one's copies are checked against its
 * config, as they always were.
 */
export const ELITE_FORMAT_VERSION = 4;

/**
 * @param {object} args
 * @param {import('../creature/skeleton.js').SkeletonModel} args.model
 * @param {import('./evolve.js').Elite} args.elite
 * @param {import('./config.js').RunConfig} args.config
 * @param {import('../simulation/physics-adapter.js').Engine} args.engine
 */
export function createEliteDocument({ model, elite, config, engine }) {
  // An evolved body is recorded as the skeleton it is, so that whatever
  // replays or draws an elite shows it with nothing new to know; the
  // chromosome is then the controller's part, which drives that skeleton.
  const spec = bodySpec(config);
  const parts = spec ? splitChromosome(elite.chromosome, model, spec) : null;
  return {
    version: ELITE_FORMAT_VERSION,
    skeleton: parts ? bodyPlan(model, /** @type {import('../creature/body.js').BodySpec} */ (spec)).document(parts.body) : model.document,
    ...(parts ? { drawnSkeleton: model.document, body: { genes: parts.body } } : {}),
    chromosome: parts ? parts.controller : elite.chromosome,
    fitness: elite.fitness,
    goalReached: elite.goalReached,
    steps: elite.steps,
    generation: elite.generation,
    ...(elite.gait ? { gait: elite.gait } : {}),
    ...(elite.walk ? { walk: elite.walk } : {}),
    config,
    engine: engineIdentity(engine),
    runtime: runtimeIdentity(),
    skelevo: VERSION,
  };
}

/**
 * An improved elite's line in elites.jsonl: what differs from elite to elite
 * of one run (the skeleton, config and engine are the run's, in elite.json).
 * Here, in the core, so that a run written by the page's own loop has the same lines.
 * @param {{ generation?: number, chromosome: number[], fitness: unknown, goalReached: boolean, steps: number, gait?: unknown, body?: unknown, skeleton?: unknown }} doc
 */
export function eliteLine(doc) {
  const { generation, chromosome, fitness, goalReached, steps, gait } = doc;
  // an evolving body differs from elite to elite too: a film shows it change
  const body = doc.body ? { skeleton: doc.skeleton, body: doc.body } : {};
  return { generation, fitness, goalReached, steps, ...(gait ? { gait } : {}), chromosome, ...body };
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
 * @property {import('../creature/skeleton.js').SkeletonModel} [drawnModel]  with an evolving body: the body as
 *   drawn (model is the evolved one, and config's body is 'fixed', since its genes are already applied)
 */

const parsed = new WeakSet();

/** Whether `x` came from parseEliteDocument (so it need not be checked again). @param {unknown} x */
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
    config = resolveConfig(recordedConfig(d.config, 'elite', d.version), { file, run: false, ...(limits ? { limits } : {}) });
    checkRunLimits(model, config, { file, run: false, ...(limits ? { limits } : {}) });
  } catch (e) {
    if (limits && e instanceof ConfigError && e.path) e.path = `config.${e.path}`;
    throw e;
  }
  const drawnModel = evolvedBody(d, config, file, limits);
  // The skeleton is the evolved body: replaying it is replaying a drawn one.
  if (drawnModel) {
    const { bodyRange: _range, ...rest } = config;
    config = /** @type {import('./config.js').RunConfig} */ ({ ...rest, body: 'fixed' });
  }
  const controller = controllerSpec(config);
  // The controller an older document names must be its config's (a hand edit of one alone would replay another).
  if (d.controller !== undefined && (d.controller.kind !== controller.kind || JSON.stringify(d.controller.settings) !== JSON.stringify(controller.settings))) {
    throw new FileFormatError(`the controller (${d.controller.kind}) differs from the one its config runs (${controller.kind}, ${JSON.stringify(controller.settings)})`, { file, path: 'controller' });
  }
  try {
    validateControllerChromosome(d.chromosome, model, controller, bodyFacts(model), { file });
  } catch (e) {
    // the config against this skeleton (a cpg's reset bone must be one of its bones): the config's field, in this file
    if (e instanceof ConfigError && !e.file) throw new ConfigError(e.message, { file, path: `config.${e.path}` });
    throw e;
  }
  const profile = resolveScoring(config.fitness, config.task, { file });
  for (const t of profile.terms) {
    if (typeof d.fitness[t] !== 'number') throw new FileFormatError(`required field is missing (a term of the "${profile.name}" fitness profile)`, { file, path: `fitness.${t}` });
  }
  const stray = Object.keys(d.fitness).find((t) => !profile.terms.includes(t));
  if (stray) throw new FileFormatError(`unknown term: the "${profile.name}" fitness profile has ${profile.terms.join(', ')}`, { file, path: `fitness.${stray}` });
  const out = {
    model, chromosome: d.chromosome, controller, fitness: d.fitness, config, engine: d.engine, runtime: d.runtime,
    generation: d.generation, gait: d.gait, walk: d.walk, document: d, file, ...(drawnModel ? { drawnModel } : {}),
  };
  parsed.add(out);
  return out;
}

/**
 * An elite's drawn body, checked against its evolved one, when the run
 * evolved the body (null otherwise): the skeleton must be the body its
 * genes build from the drawn one, since a hand edit of one alone would
 * replay a body the run never evolved.
 * @param {any} d  the elite document as given (its schema checked)
 * @param {import('./config.js').RunConfig} config
 * @param {string | undefined} file
 * @param {import('../support/limits.js').Limits | undefined} limits
 * @returns {import('../creature/skeleton.js').SkeletonModel | null}
 */
function evolvedBody(d, config, file, limits) {
  const spec = bodySpec(config);
  const parts = [d.drawnSkeleton, d.body].filter((x) => x !== undefined).length;
  if (!spec) {
    if (parts) throw new FileFormatError('a drawn skeleton and body genes belong to a run whose body evolves, and this config\'s body is fixed', { file, path: d.body ? 'body' : 'drawnSkeleton' });
    return null;
  }
  if (parts < 2) throw new FileFormatError('required field is missing (the run evolved its body)', { file, path: d.drawnSkeleton === undefined ? 'drawnSkeleton' : 'body' });
  const drawn = validateSkeleton(d.drawnSkeleton, { file, path: 'drawnSkeleton', ...(limits ? { limits } : {}) });
  // (before version 3 the body repeated its config's mode and range)
  if ((d.body.mode !== undefined || d.body.range !== undefined) && (d.body.mode !== spec.mode || d.body.range !== spec.range)) {
    throw new FileFormatError(`the body (${d.body.mode}, range ${d.body.range}) differs from the one its config evolves (${spec.mode}, range ${spec.range})`, { file, path: 'body' });
  }
  const plan = bodyPlan(drawn, spec);
  validateGenes(d.body.genes, plan.genes, { file, path: 'body.genes' });
  if (JSON.stringify(plan.document(d.body.genes)) !== JSON.stringify(d.skeleton)) {
    throw new FileFormatError('the skeleton is not the body its genes build from the drawn skeleton', { file, path: 'skeleton' });
  }
  return drawn;
}
