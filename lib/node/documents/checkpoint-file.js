// A run's checkpoint as resume reads it: the document checked against its
// schema, hash and limits, its optimizer state restored once, the run files
// it vouches for checked against it, and the engine it must go on with.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { readJsonFile } from '../io/files.js';
import { checkDocument } from '../../support/documents.js';
import { validateSkeleton } from '../../creature/skeleton.js';
import { resolveConfig } from '../../run/config.js';
import { checkRunLimits } from '../../run/run-limits.js';
import { controllerSpec } from '../../controllers/index.js';
import { chromosomeGenes, validateRunChromosome } from '../../run/genes.js';
import { bodySpec } from '../../creature/body.js';
import { createRunOptimizer } from '../../run/optimizer.js';
import { optimizerOfState } from '../../optimizers/index.js';
import { fromState } from '../../support/random.js';
import { symmetricEigen } from '../engines/eigen.js';
import { loadEngine, BUILTIN_ADAPTERS } from '../engines/engine-loader.js';
import { sameEngine, describeEngine } from '../../simulation/engine-identity.js';
import { VERSION } from '../../support/version.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';
import { createEliteDocument } from '../../run/elite.js';
import { SkelevoError, FileFormatError, ConfigError } from '../../support/errors.js';
import { verifyCheckpointContent, verifyLines, verifyElite } from './checkpoint-integrity.js';
import { recordedConfig } from '../../run/versions.js';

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
  return parseCheckpoint(readJsonFile(file, { links: 'refuse', maxBytes: LIBRARY_LIMITS.checkpointBytes }), { file });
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
  const config = resolveConfig(recordedConfig(doc.config, 'checkpoint', doc.version), { file });
  checkRunLimits(model, config, { file });
  const kind = optimizerOfState(doc.state);
  if (kind !== config.optimizer) {
    throw new FileFormatError(`expected the state of the run's optimizer "${config.optimizer}", found one of "${kind}"`, { file, path: 'state.optimizer' });
  }
  checkStateConsistency(doc, config, file);
  const chromosomeSpec = { controller: controllerSpec(config), body: bodySpec(config) };
  const genes = chromosomeGenes(model, chromosomeSpec);
  for (const [k, list] of /** @type {[string, { chromosome: unknown, score: unknown }[]][]} */ ([['population', doc.state.population ?? []], ['best', doc.state.best]])) {
    list.forEach((ind, i) => {
      validateRunChromosome(ind.chromosome, model, chromosomeSpec, { file, path: `state.${k}[${i}].chromosome` });
      if (typeof ind.score !== 'number' || Number.isNaN(ind.score)) throw new FileFormatError('expected a number', { file, path: `state.${k}[${i}].score` });
    });
  }
  // The optimizer checks the rest of its own state: restore it once, here.
  asFileError(file, () => createRunOptimizer({ config, jointCount: model.joints.length, genes, random: fromState(doc.state.random), state: doc.state, eigen: symmetricEigen }));
  return { file, doc, model, config, sealed: Boolean(doc.integrity) };
}

/**
 * What `f` gives, with a ConfigError it throws turned into the checkpoint
 * file's error: the settings it names are the file's.
 * @template T
 * @param {string | undefined} file
 * @param {() => T} f
 * @returns {T}
 */
function asFileError(file, f) {
  try {
    return f();
  } catch (e) {
    if (e instanceof ConfigError) throw new FileFormatError(e.message, { file, path: e.path });
    throw e;
  }
}

/**
 * What any checkpoint must agree with, hash or no hash (a checkpoint from
 * before the integrity hash is checked this far only): its generation count
 * within the run's and the lines it vouches for, a random state the generator
 * can leave (sfc32's is never all zero). The optimizer checks its own state (a
 * GA's population of the run's size) when parseCheckpoint restores it.
 * @param {any} doc
 * @param {import('../../run/config.js').RunConfig} config
 * @param {string | undefined} file
 */
function checkStateConsistency(doc, config, file) {
  const { state } = doc;
  if (state.generation > config.generations) {
    throw new FileFormatError(`expected at most the run's ${config.generations} generations, found ${state.generation}`, { file, path: 'state.generation' });
  }
  if (doc.generationsWritten !== state.generation) {
    throw new FileFormatError(`expected the ${state.generation} lines of its ${state.generation} generations, found ${doc.generationsWritten}`, { file, path: 'generationsWritten' });
  }
  if (state.random.every(/** @param {unknown} w */ (w) => w === 0)) throw new FileFormatError('expected a state the random generator can be in, found all zeros', { file, path: 'state.random' });
  if (state.generation > 0 && !state.best.length) throw new FileFormatError('expected the run-best individual of its generations, found none', { file, path: 'state.best' });
}

/**
 * The elite document of one of a checkpoint's best individuals, as the run
 * wrote it when it found that individual.
 * @param {{ doc: any, model: any, config: any }} cp
 * @param {any} ind  one of cp.doc.state.best
 * @param {any} [config]  the run's config now (a resume may have raised its limits)
 */
export function eliteOfIndividual(cp, ind, config = cp.config) {
  const d = ind.details ?? {};
  const elite = {
    chromosome: ind.chromosome, fitness: d.fitness, generation: ind.generation, steps: d.steps, goalReached: d.goalReached,
    ...(d.gait ? { gait: d.gait } : {}), ...(d.walk ? { walk: d.walk } : {}),
  };
  return createEliteDocument({ model: cp.model, elite, config, engine: cp.doc.engine });
}

/**
 * The run files a checkpoint vouches for, checked against it before
 * anything is written: the lines of generations.jsonl and elites.jsonl up to
 * the checkpoint (against its hash chains, or line by line for a checkpoint
 * without them), and elite.json (checkpoint-integrity.js: the run's own, or
 * one found after the checkpoint, which resume replaces). Returns each
 * file's chain as far as the checkpoint goes, which resume cuts the file
 * back to and continues from, and what to do with elite.json.
 * @param {{ file: string, doc: any, model: any, config: any }} cp
 * @param {{ generations: string, elites: string, champions: string }} files
 * @param {string} dir
 */
export function verifyRunFiles(cp, files, dir) {
  const recorded = cp.doc.integrity?.files ?? {};
  const keep = cp.doc.generationsWritten;
  const generations = verifyLines(files.generations, {
    lines: keep, recorded: recorded['generations.jsonl'], keep: (v, k) => v?.generation === k, name: 'generations.jsonl',
  });
  // a run from before elites.jsonl (or champions.jsonl) has none, and gets none
  /** @param {string} file @param {string} name */
  const byGeneration = (file, name) => {
    if (!existsSync(file)) return null;
    if (cp.doc.integrity && !recorded[name] && keep > 0) {
      throw new FileFormatError(`its integrity block vouches for no ${name}, which its run has written: was it edited by hand, or damaged? (resume changes nothing until the run's files agree with their checkpoint)`, { file: cp.file, path: 'integrity.files' });
    }
    return verifyLines(file, { recorded: recorded[name], keep: (v) => Number.isInteger(v?.generation) && v.generation < keep, name });
  };
  const elites = byGeneration(files.elites, 'elites.jsonl');
  const champions = byGeneration(files.champions, 'champions.jsonl');
  const elite = verifyElite(dir, cp.doc, cp.doc.state.best.map(/** @param {unknown} ind */ (ind) => eliteOfIndividual(cp, ind)));
  return { generations, elites, champions, elite };
}

/**
 * The engine a resumed run must use: the one its checkpoint records. A
 * built-in engine is loaded by name; a custom adapter only from `given`, the
 * module the user names (it must be that build).
 * @param {{ file?: string, doc: any }} cp  as readCheckpoint gives it
 * @param {Parameters<typeof loadEngine>[0]} given
 */
export async function resumeEngine(cp, given) {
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
