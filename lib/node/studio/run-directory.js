// Runs as they are on disk: any run directory under the studio's runs
// folder, whether the studio or `skelevo evolve` wrote it, finished, stopped
// or killed half-way. Nothing here may throw for a directory's contents: a
// folder without skelevo's run marker is not a run (skipped, whatever files
// it holds: run-files.js), and a run whose files cannot be read is listed as
// unreadable with the reason, so that one broken directory never hides the
// others.
import { readdirSync, statSync, existsSync } from 'node:fs';
import { join, basename } from 'node:path';
import { RUN_FILES, isMarkedRun } from '../runs/run-files.js';
import { readJsonFile } from '../io/files.js';
import { readJsonLines } from '../io/jsonl.js';
import { resolveConfig } from '../../run/config.js';
import { recordedConfig } from '../../run/versions.js';
import { goalLevelFor } from '../../fitness/index.js';
import { parseEliteDocument } from '../../run/elite.js';
import { runIsComplete } from '../../run/evolve.js';
import { SkelevoError } from '../../support/errors.js';

/**
 * @typedef {object} RunSummary  what GET /api/runs lists for each run
 * @property {string} id           the directory's name
 * @property {string} dir
 * @property {string | null} creature  the skeleton's name
 * @property {string} state  'running', 'paused', 'stopped', 'finished', 'failed' or 'unreadable'
 * @property {number} generations  generations finished
 * @property {number | null} planned   generations the run was asked for
 * @property {number | null} generation  the last finished generation
 * @property {number | null} bestFitness  the run's elite after it
 * @property {number | null} firstGoalGeneration
 * @property {number | null} goal   the run's goal level: the total of a head on the goal line, under its fitness profile
 * @property {number | null} seed
 * @property {object | null} config  the run's resolved config: a page that opens the run shows its settings
 * @property {{ kind: string, seed?: number } | null} terrain  the ground it runs on (its skeleton's world.terrain; flat without one)
 * @property {boolean} resumable   stopped with a checkpoint to continue from
 * @property {boolean} live        running or paused in this studio
 * @property {number} updated      ms since the epoch of its last write
 * @property {string} [error]      why it is unreadable, or why it failed
 */

/** The run directory of `id` under `runsDir`, or null for a name that is not one directory's. */
export function runDirOf(runsDir, id) {
  if (typeof id !== 'string' || id === '' || id === '.' || id === '..' || basename(id) !== id || /[\\/\0]/.test(id)) return null;
  return join(runsDir, id);
}

/**
 * The finished generations' reports. A torn last line is a kill in the middle
 * of a write, which resume cuts off: it is not a generation. Any other bad
 * line is not something skelevo writes (jsonl.js).
 * @param {string} file
 */
function readReports(file) {
  return readJsonLines(file, {
    check: (r) => (r === null || typeof r !== 'object' || !Number.isInteger(r.generation) ? "is not a generation's report" : null),
  }).values;
}

const mtime = (file) => statSync(file, { throwIfNoEntry: false })?.mtimeMs ?? 0;

// Listing reads every run's reports; a run not written to since the last
// listing is answered from here.
const cache = new Map();

/**
 * Reads one run directory. Never throws for what is in it.
 * @param {string} dir
 * @returns {{ summary: RunSummary, reports: object[] } | null}  null: not a run
 */
export function readRunDirectory(dir) {
  if (!statSync(dir, { throwIfNoEntry: false })?.isDirectory() || !isMarkedRun(dir)) return null;
  const files = Object.fromEntries(RUN_FILES.map((f) => [f, join(dir, f)]));
  const key = RUN_FILES.map((f) => `${mtime(files[f])}:${statSync(files[f], { throwIfNoEntry: false })?.size ?? -1}`).join('|');
  const cached = cache.get(dir);
  if (cached?.key === key) return cached.value;
  const updated = Math.max(...RUN_FILES.map((f) => mtime(files[f])));
  const base = {
    id: basename(dir), dir, creature: null, generations: 0, planned: null, generation: null, bestFitness: null,
    firstGoalGeneration: null, goal: null, seed: null, config: null, terrain: null, resumable: false, live: false, updated,
  };
  let value;
  try {
    const doc = /** @type {any} */ (readJsonFile(files['config.json']));
    // version 1 named the creature `skeleton`
    const creature = doc?.creature ?? doc?.skeleton;
    if (doc === null || typeof doc !== 'object' || typeof creature !== 'string') {
      throw new SkelevoError('expected a run\'s config.json (with "creature" and "config")', { file: files['config.json'] });
    }
    const config = resolveConfig(recordedConfig(doc.config, 'config', doc.version), { file: files['config.json'] });
    const reports = readReports(files['generations.jsonl']);
    const last = reports.at(-1);
    const eliteReached = Boolean(last?.goalReached);
    const complete = runIsComplete(config, reports.length, { goalReached: eliteReached });
    const checkpoint = existsSync(files['checkpoint.json']);
    value = {
      reports,
      summary: {
        ...base,
        creature,
        state: complete ? 'finished' : 'stopped',
        generations: reports.length,
        planned: config.generations,
        generation: last?.generation ?? null,
        bestFitness: last?.elite ?? null,
        firstGoalGeneration: reports.find((r) => r.goalReached)?.generation ?? null,
        goal: goalLevelFor(config),
        seed: config.seed,
        config,
        terrain: terrainOf(skeletonOnDisk(dir)),
        resumable: !complete && checkpoint,
      },
    };
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e;
    value = { reports: [], summary: { ...base, state: 'unreadable', error: String(e) } };
  }
  cache.set(dir, { key, value });
  return value;
}

/** The ground a skeleton document stands on: its world.terrain, flat without one; null for no document. */
export function terrainOf(doc) {
  if (doc === null || typeof doc !== 'object') return null;
  const t = doc.world?.terrain;
  if (t === null || typeof t !== 'object' || typeof t.kind !== 'string') return { kind: 'flat' };
  return Number.isInteger(t.seed) ? { kind: t.kind, seed: t.seed } : { kind: t.kind };
}

/**
 * The skeleton document a run directory holds (its elite's, else its
 * checkpoint's), or null. Read as JSON only: it is shown, not run.
 * @param {string} dir
 */
export function skeletonOnDisk(dir) {
  for (const f of ['elite.json', 'checkpoint.json']) {
    try {
      const doc = /** @type {any} */ (readJsonFile(join(dir, f)));
      if (doc?.skeleton !== null && typeof doc?.skeleton === 'object') return doc.skeleton;
    } catch (e) {
      if (!(e instanceof SkelevoError)) throw e;
    }
  }
  return null;
}

/**
 * Every run under `runsDir`, newest first. A missing folder has none.
 * @param {string} runsDir
 * @returns {RunSummary[]}
 */
export function listRunDirectories(runsDir) {
  let names;
  try {
    names = readdirSync(runsDir);
  } catch {
    return [];
  }
  return names.filter((n) => !n.startsWith('.')).map((n) => readRunDirectory(join(runsDir, n))?.summary).filter(Boolean)
    .sort((a, b) => b.updated - a.updated);
}

/**
 * The elite a run directory holds (elite.json: its best so far), if it is
 * from `generation` and can be read.
 * @param {string} dir
 * @param {number} [generation]  any when absent
 */
export function eliteOnDisk(dir, generation) {
  const file = join(dir, 'elite.json');
  if (!existsSync(file)) return null;
  try {
    const doc = /** @type {any} */ (readJsonFile(file));
    parseEliteDocument(doc, { file });
    return generation === undefined || doc.generation === generation ? doc : null;
  } catch (e) {
    if (e instanceof SkelevoError) return null;
    throw e;
  }
}

/**
 * A run on disk as the event stream a page reads for a live run: its
 * generations, its elite where it was found, and how it ended.
 * @param {string} dir
 */
export function eventsOnDisk(dir) {
  const read = readRunDirectory(dir);
  if (!read) return [];
  const { summary, reports } = read;
  const elite = eliteOnDisk(dir);
  const events = [];
  for (const r of reports) {
    events.push({ type: 'generation', data: r });
    if (elite && elite.generation === r.generation) {
      events.push({ type: 'elite', data: { generation: elite.generation, fitness: elite.fitness, goalReached: elite.goalReached } });
    }
  }
  if (summary.state === 'unreadable') events.push({ type: 'failed', data: { error: summary.error } });
  else events.push({ type: 'done', data: { state: summary.state, generations: summary.generations, firstGoalGeneration: summary.firstGoalGeneration, dir } });
  return events.map((e, id) => ({ id, ...e }));
}
