// One prepared run: what a user gives — a preset's name or a skeleton file or
// a creature, a ground over it, settings, an engine, a directory, or a run to
// resume — turned into one frozen description, each part checked once, here,
// with the library's one-line errors. The command line, the studio and
// runEvolution() all go through it; everything downstream takes it as it is.
// The rules of a resume live here too: where its checkpoint is, that the run
// files are what it vouches for, and that only its limits change.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { loadPreset, loadSkeletonFile, DEFAULT_PRESET } from './presets.js';
import { resolveConfig } from '../../run/config.js';
import { checkRun } from '../../run/check-run.js';
import { checkRunLimits } from '../../run/run-limits.js';
import { runParts } from '../../run/run-request.js';
import { loadEngine, DEFAULT_ENGINE } from '../engines/engine-loader.js';
import { readCheckpoint, verifyRunFiles, resumeEngine } from '../documents/checkpoint-file.js';
import { runFilesOf, holdsRun, runFilesState } from './run-files.js';
import { statOrNull } from '../io/files.js';
import { refuseUnknown } from '../../support/options.js';
import { slug } from './slug.js';
import { SkelevoError, ConfigError } from '../../support/errors.js';

/**
 * Where a new run of `model` with `seed` goes unless told otherwise: its name made safe as a path (slug.js).
 * @type {(model: { name: string }, seed: number) => string}
 */
export const defaultRunDir = (model, seed) => join('runs', `${slug(model.name)}-seed${seed}`);

/** The options a resumed run may change: the rest would change its result. */
const RESUMABLE = Object.freeze(['generations', 'evaluations']);

/** Every part of a run request. */
export const RUN_REQUEST = Object.freeze(['preset', 'skeleton', 'model', 'terrain', 'config', 'engine', 'outDir', 'resume', 'force', 'limits']);

/**
 * @typedef {object} RunRequest  a run as a user asks for it
 * @property {string} [preset]    a built-in creature (listPresets()); the default when no creature is given
 * @property {string} [skeleton]  or a skeleton file
 * @property {import('../../creature/skeleton.js').SkeletonModel} [model]  or a creature already read
 * @property {{ kind?: string, seed?: number }} [terrain]  the ground, over the creature's own
 * @property {Partial<import('../../run/config.js').RunConfig>} [config]  a new run's settings; on resume only
 *   `generations` and `evaluations` (to run longer)
 * @property {import('../../simulation/physics-adapter.js').EngineSpec} [engine]  name, module path, adapter module or loaded engine (default
 *   box2d-wasm; on resume, the run's own, by name, or the module given here)
 * @property {string} [outDir]  default runs/<creature>-seed<seed>; with `resume: true`, the run's directory
 * @property {boolean | string} [resume]  continue a run from its checkpoint: the one in outDir (true), or
 *   in this directory (a path, as `--resume DIR` gives it; then no outDir)
 * @property {boolean} [force]  start over in a directory that holds a run (its files move to replaced-N/)
 * @property {import('../../support/limits.js').Limits} [limits]  a profile tighter than the library's that the
 *   creature, its ground and the settings must keep (the studio's STUDIO_LIMITS)
 */

/**
 * @typedef {object} PreparedRun
 * @property {import('../../creature/skeleton.js').SkeletonModel} model  on its ground
 * @property {import('../../run/config.js').RunConfig} config  resolved (frozen)
 * @property {import('../../simulation/physics-adapter.js').Engine} engine  loaded
 * @property {string} outDir
 * @property {boolean} force
 * @property {null | { checkpoint: ReturnType<typeof readCheckpoint>, chains: ReturnType<typeof verifyRunFiles>, state: string }} resume
 *   the checkpoint it continues from, the run files as far as it vouches for them, and their state
 *   when they were checked (runFilesState)
 */

const PREPARED = new WeakSet();

/**
 * Whether `run` is prepareRun()'s (and so checked, whole and frozen).
 * @param {unknown} run
 * @returns {run is Readonly<PreparedRun>}
 */
export const isPreparedRun = (run) => typeof run === 'object' && run !== null && PREPARED.has(run);

/**
 * @param {RunRequest} request
 * @returns {Promise<Readonly<PreparedRun>>}
 */
export async function prepareRun(request) {
  refuseUnknown(request, RUN_REQUEST);
  const { resume = false, force = false } = request;
  const prepared = resume ? await prepareResume(request) : await prepareNew(request);
  const run = Object.freeze({ ...prepared, force: Boolean(force) && !resume });
  PREPARED.add(run);
  return run;
}

/** @param {RunRequest} request */
async function prepareNew({ preset, skeleton, model: given, terrain, config: options, engine: spec, outDir, force, limits }) {
  const named = Object.entries({ preset, skeleton, model: given }).filter(([, v]) => v !== undefined).map(([k]) => k);
  if (named.length > 1) throw new ConfigError(`give one creature: ${named.join(' and ')} were both given`, { path: named[1] });
  const drawn = given ?? (skeleton !== undefined ? loadSkeletonFile(skeleton) : loadPreset(preset ?? DEFAULT_PRESET));
  const { model, config } = runParts({ model: drawn, terrain, config: options, limits });
  const dir = outDir ?? defaultRunDir(model, config.seed);
  if (statOrNull(dir)?.isDirectory() === false) {
    throw new SkelevoError('is not a directory (a file of that name is in the way): choose another --out', { file: dir });
  }
  if (existsSync(dir) && holdsRun(dir) && !force) {
    throw new SkelevoError('already holds a run: pass --resume to continue it, --force to start over (its files move to replaced-N/), or choose another --out', { file: dir });
  }
  const engine = await loadEngine(spec ?? DEFAULT_ENGINE);
  return { model, config, engine, outDir: dir, resume: null };
}

/** What a resume may not be given: a resumed run keeps its own creature, ground and directory. */
/** @type {readonly ('preset' | 'skeleton' | 'model' | 'terrain' | 'force')[]} */
const NOT_ON_RESUME = Object.freeze(['preset', 'skeleton', 'model', 'terrain', 'force']);

/**
 * The directory of the run a request resumes.
 * @param {RunRequest} request
 */
function resumedDir({ resume, outDir }) {
  if (typeof resume === 'string') {
    if (outDir !== undefined) throw new ConfigError('cannot be combined with resume: a resumed run keeps its own directory', { path: 'outDir' });
    if (!resume) throw new ConfigError('expected the directory of the run to resume, found ""', { path: 'resume' });
    return resume;
  }
  if (resume !== true) throw new ConfigError(`expected true or the directory of the run to resume, found ${JSON.stringify(resume)?.slice(0, 40)}`, { path: 'resume' });
  if (!outDir) throw new ConfigError('give the directory of the run to resume', { path: 'outDir' });
  return outDir;
}

/** @param {RunRequest} request */
async function prepareResume(request) {
  const { config: options, engine: spec, limits } = request;
  const outDir = resumedDir(request);
  const mixed = NOT_ON_RESUME.find((k) => request[k] !== undefined && request[k] !== false);
  if (mixed) {
    // a ground asked for by its seed alone is named by it (the CLI's --terrain-seed)
    const path = mixed === 'terrain' && request.terrain?.kind === undefined && request.terrain?.seed !== undefined ? 'terrainSeed' : mixed;
    throw new ConfigError(`cannot be combined with resume: a resumed run keeps its own ${mixed === 'force' ? 'files (force starts over, resume continues)' : 'skeleton, terrain and directory'}`, { path });
  }
  const changed = Object.keys(options ?? {}).find((k) => /** @type {Record<string, unknown>} */ (options)[k] !== undefined && !RESUMABLE.includes(k));
  if (changed) {
    throw new ConfigError(`cannot be changed on resume: a resumed run keeps its own settings (only ${RESUMABLE.join(', ')} may change)`, { path: changed });
  }
  // what the checks below read: the run refuses to start if it changed before it took the lock
  const state = runFilesState(outDir);
  const checkpoint = readCheckpoint(outDir);
  // (readCheckpoint always names its file: parseCheckpoint's is optional)
  const chains = verifyRunFiles(/** @type {typeof checkpoint & { file: string }} */ (checkpoint), runFilesOf(outDir), outDir);
  const engine = await resumeEngine(checkpoint, spec);
  // Only the limits may change on resume; everything else would make the
  // result differ from the uninterrupted run. A generation limit that was
  // set from the budget alone follows a new budget.
  const raised = {};
  if (options?.generations) raised.generations = options.generations;
  if (options?.evaluations) {
    raised.evaluations = options.evaluations;
    if (!options.generations && checkpoint.config.generations === checkpoint.config.evaluations) raised.generations = options.evaluations;
  }
  // the checkpoint's own config as it is, unless a limit changes
  const config = Object.keys(raised).length ? resolveConfig({ ...checkpoint.config, ...raised }, limits ? { limits } : {}) : checkpoint.config;
  checkRun(checkpoint.model, config);
  if (limits) checkRunLimits(checkpoint.model, config, { limits });
  return { model: checkpoint.model, config, engine, outDir, resume: { checkpoint, chains, state } };
}
