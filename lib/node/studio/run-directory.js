// Runs as they are on disk: any run directory under the studio's runs
// folder, whether the studio or `skelevo evolve` wrote it, finished, stopped,
// killed half-way or still being written by another process. Nothing here may
// throw for a directory's contents: a folder without skelevo's run marker (or
// a link to one) is not a run (skipped, whatever files it holds:
// run-files.js), and a run whose files cannot be read is listed as
// unreadable with the reason, so that one broken directory never hides the
// others.
//
// A run's history may be far larger than the studio's memory (a run of the
// library's 10^8 generations writes tens of gigabytes of lines): its summary
// is kept per directory and brought up to date by reading only the lines
// appended since (the file only grows between resumes), and its events are
// read a page at a time from a cursor (historyPage), never built whole.
import { readdirSync, lstatSync, existsSync } from 'node:fs';
import { join, basename } from 'node:path';
import { RUN_FILES, isRunDirectory } from '../runs/run-files.js';
import { runLockHolder, describeHolder } from '../runs/run-lock.js';
import { readJsonFile, bytesAt } from '../io/files.js';
import { eachJsonLine } from '../io/jsonl.js';
import { resolveConfig } from '../../run/config.js';
import { recordedConfig } from '../../run/versions.js';
import { goalLevelFor } from '../../fitness/index.js';
import { parseEliteDocument } from '../../run/elite.js';
import { runIsComplete } from '../../run/evolve.js';
import { SkelevoError } from '../../support/errors.js';
import { groundOfDocument } from '../../terrain/index.js';

/**
 * @typedef {object} RunSummary  what GET /api/runs lists for each run
 * @property {string} id           the directory's name
 * @property {string} dir
 * @property {string | null} creature  the skeleton's name
 * @property {string} state  'running', 'paused', 'stopped', 'finished', 'failed', 'unreadable', or 'elsewhere'
 *   (being written by another process: a `skelevo evolve` of it, or another studio)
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
 * @property {string} [writer]     who is writing it, when it is running elsewhere
 */

/**
 * The run directory of `id` under `runsDir`, or null for a name that is not one directory's.
 * @param {string} runsDir
 * @param {unknown} id  as a request gave it
 */
export function runDirOf(runsDir, id) {
  if (typeof id !== 'string' || id === '' || id === '.' || id === '..' || basename(id) !== id || /[\\/\0]/.test(id)) return null;
  return join(runsDir, id);
}

/** @param {unknown} r  a line as parsed */
const isReport = (r) => (r === null || typeof r !== 'object' || !Number.isInteger(/** @type {{ generation?: unknown }} */ (r).generation) ? "is not a generation's report" : null);

/** @param {string} file */
const stat = (file) => {
  try {
    return lstatSync(file, { throwIfNoEntry: false, bigint: true }) ?? null;
  } catch {
    return null;
  }
};

/**
 * @typedef {object} History  what a run's generations.jsonl says, as far as it has been read
 * @property {bigint} ino
 * @property {number} bytes     read so far (complete lines)
 * @property {number} lines
 * @property {any} last         the last report
 * @property {string} tail      the last line read, as written: still there if the file only grew since
 * @property {number | null} firstGoal
 */

const EMPTY = Object.freeze({ ino: 0n, bytes: 0, lines: 0, last: null, tail: '', firstGoal: null });

/**
 * The history `had` brought up to date: only the lines appended since are
 * read. A file replaced, or cut back (a resume cuts it to its checkpoint,
 * and may have written past the old end again since), is read again from
 * its start: its last line read is no longer where it was.
 * @param {string} file
 * @param {History | null} had
 * @returns {History}
 */
function historyOf(file, had) {
  const st = stat(file);
  if (!st) return { ...EMPTY };
  const size = Number(st.size);
  const grew = had && had.ino === st.ino && had.bytes <= size
    && bytesAt(file, had.bytes - Buffer.byteLength(had.tail), Buffer.byteLength(had.tail), { links: 'refuse' }).toString('utf8') === had.tail;
  const h = grew ? { ...had } : { ...EMPTY, ino: st.ino };
  if (size === h.bytes) return h;
  const read = eachJsonLine(file, (r, line) => {
    if (h.firstGoal === null && r.goalReached) h.firstGoal = r.generation;
    h.last = r;
    h.tail = line;
  }, { check: isReport, links: 'refuse', start: h.bytes, first: h.lines });
  return { ...h, bytes: h.bytes + read.bytes, lines: h.lines + read.lines };
}

/** @param {string} file */
const mtime = (file) => Number(stat(file)?.mtimeMs ?? 0);

/** Runs' summaries, by directory: a bounded number, the least recently read dropped first. */
const KEPT = 1000;
/**
 * @typedef {object} CacheEntry  a run directory as last read
 * @property {string} others  config.json's, elite.json's and checkpoint.json's identities and sizes
 * @property {ReturnType<typeof settledPart> | null} settled
 * @property {History | null} history
 * @property {RunSummary} summary
 */
/** @type {Map<string, CacheEntry>} */
const cache = new Map();

/**
 * Reads one run directory. Never throws for what is in it.
 * @param {string} dir
 * @returns {{ summary: RunSummary } | null}  null: not a run
 */
export function readRunDirectory(dir) {
  if (!isRunDirectory(dir)) {
    cache.delete(dir);
    return null;
  }
  const files = Object.fromEntries(RUN_FILES.map((f) => [f, join(dir, f)]));
  const others = ['config.json', 'elite.json', 'checkpoint.json'].map((f) => {
    const st = stat(files[f]);
    return st ? `${st.ino}:${st.size}:${st.mtimeNs}` : '-';
  }).join('|');
  const had = cache.get(dir);
  cache.delete(dir);
  const updated = Math.max(...RUN_FILES.map((f) => mtime(files[f])));
  const base = {
    id: basename(dir), dir, creature: null, generations: 0, planned: null, generation: null, bestFitness: null,
    firstGoalGeneration: null, goal: null, seed: null, config: null, terrain: null, resumable: false, live: false, updated,
  };
  /** @type {CacheEntry} */
  let entry;
  try {
    const settled = had && had.others === others && had.settled ? had.settled : settledPart(files, dir);
    const history = historyOf(files['generations.jsonl'], had?.history ?? null);
    entry = { others, settled, history, summary: summaryOf(base, settled, history) };
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e;
    entry = { others, settled: null, history: null, summary: { ...base, state: 'unreadable', error: String(e) } };
  }
  cache.set(dir, entry);
  if (cache.size > KEPT) cache.delete(/** @type {string} */ (cache.keys().next().value)); // (not empty: over KEPT)
  // whoever writes it now: asked every time (a lock comes and goes without a file of the run changing)
  const writer = runLockHolder(dir);
  if (writer && !writer.self && entry.summary.state !== 'unreadable') {
    return { summary: { ...entry.summary, state: 'elsewhere', resumable: false, writer: describeHolder(writer) } };
  }
  return { summary: entry.summary };
}

/**
 * What changes only when config.json, elite.json or checkpoint.json do.
 * @param {Record<string, string>} files  the run's files by name
 * @param {string} dir
 */
function settledPart(files, dir) {
  const doc = /** @type {any} */ (readJsonFile(files['config.json'], { links: 'refuse' }));
  // version 1 named the creature `skeleton`
  const creature = doc?.creature ?? doc?.skeleton;
  if (doc === null || typeof doc !== 'object' || typeof creature !== 'string') {
    throw new SkelevoError('expected a run\'s config.json (with "creature" and "config")', { file: files['config.json'] });
  }
  const config = resolveConfig(recordedConfig(doc.config, 'config', doc.version), { file: files['config.json'] });
  return { creature, config, checkpoint: existsSync(files['checkpoint.json']), terrain: groundOfDocument(skeletonOnDisk(dir, { eliteOnly: true })) };
}

/**
 * @param {Omit<RunSummary, 'state'>} base  what a run has before it is read
 * @param {ReturnType<typeof settledPart>} settled
 * @param {History} history
 * @returns {RunSummary}
 */
function summaryOf(base, { creature, config, checkpoint, terrain }, history) {
  const last = history.last;
  const complete = runIsComplete(config, history.lines, { goalReached: Boolean(last?.goalReached) });
  return {
    ...base,
    creature,
    state: complete ? 'finished' : 'stopped',
    generations: history.lines,
    planned: config.generations,
    generation: last?.generation ?? null,
    bestFitness: last?.elite ?? null,
    firstGoalGeneration: history.firstGoal,
    goal: goalLevelFor(config),
    seed: config.seed,
    config,
    terrain,
    resumable: !complete && checkpoint,
  };
}

/**
 * The skeleton document a run directory holds (its elite's, else its
 * checkpoint's), or null. Read as JSON only: it is shown, not run.
 * @param {string} dir
 * @param {{ eliteOnly?: boolean }} [options]  the elite's only (a listing: a checkpoint may be large)
 */
export function skeletonOnDisk(dir, { eliteOnly = false } = {}) {
  for (const f of eliteOnly ? ['elite.json'] : ['elite.json', 'checkpoint.json']) {
    try {
      const doc = /** @type {any} */ (readJsonFile(join(dir, f), { links: 'refuse' }));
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
  const dirs = new Set(names.filter((n) => !n.startsWith('.')).map((n) => join(runsDir, n)));
  // a run deleted (by hand, or by another studio) is forgotten
  for (const dir of cache.keys()) if (dir.startsWith(runsDir) && !dirs.has(dir)) cache.delete(dir);
  return /** @type {RunSummary[]} */ ([...dirs].map((d) => readRunDirectory(d)?.summary).filter(Boolean)).sort((a, b) => b.updated - a.updated);
}

/** Summaries kept now (for tests of the bound). */
export const cachedRuns = () => cache.size;

/**
 * An elite of a run directory: elite.json (its best so far) if it is from
 * `generation`, else the improved elite of that generation from
 * elites.jsonl, on elite.json's skeleton, config and engine (what a film
 * replays). Null when there is none, or it cannot be read.
 * @param {string} dir
 * @param {number} [generation]  any: elite.json's
 */
export function eliteOnDisk(dir, generation) {
  const file = join(dir, 'elite.json');
  if (!existsSync(file)) return null;
  try {
    const doc = /** @type {any} */ (readJsonFile(file, { links: 'refuse' }));
    parseEliteDocument(doc, { file });
    if (generation === undefined || doc.generation === generation) return doc;
    /** @type {object | null} */
    let found = null;
    const lines = join(dir, 'elites.jsonl');
    eachJsonLine(lines, (line) => {
      if (line?.generation === generation) found = line;
      return found !== null || line?.generation > generation;
    }, { links: 'refuse' });
    if (!found) return null;
    const { gait: _gait, ...rest } = doc;
    const composed = { ...rest, .../** @type {object} */ (found) };
    parseEliteDocument(composed, { file: lines });
    return composed;
  } catch (e) {
    if (e instanceof SkelevoError) return null;
    throw e;
  }
}

/**
 * Where a reader of a run's history is: the generation it has had last and
 * the bytes of generations.jsonl and elites.jsonl read up to it. An event's
 * id is its cursor, so that a page that reconnects (EventSource sends the
 * last id) goes on from where it was, however long the history.
 * @typedef {{ generation: number, lines: number, elites: number }} Cursor
 */

/** The cursor of a first connection. */
export const START = Object.freeze({ generation: -1, lines: 0, elites: 0 });

/** A cursor as an event id: `GENERATION.BYTES.BYTES`. @param {Cursor} c */
export const cursorId = (c) => `${c.generation}.${c.lines}.${c.elites}`;

/**
 * The cursor an event id names, if it is one this run's files can hold
 * (each offset at a line's start), else the start: a client's header is
 * never trusted further.
 * @param {string} dir
 * @param {unknown} id
 * @returns {Cursor}
 */
export function cursorOf(dir, id) {
  const m = /^(-1|\d{1,15})\.(\d{1,15})\.(\d{1,15})$/.exec(typeof id === 'string' ? id : '');
  if (!m) return START;
  const c = { generation: Number(m[1]), lines: Number(m[2]), elites: Number(m[3]) };
  /** @param {string} file @param {number} offset */
  const atLineStart = (file, offset) => {
    if (offset === 0) return true;
    const st = stat(file);
    return Boolean(st) && offset <= Number(/** @type {NonNullable<typeof st>} */ (st).size) && bytesAt(file, offset - 1, 1, { links: 'refuse' })[0] === 10;
  };
  return atLineStart(join(dir, 'generations.jsonl'), c.lines) && atLineStart(join(dir, 'elites.jsonl'), c.elites) ? c : START;
}

/**
 * The next page of a run's history from a cursor: its generations' reports
 * and, after each, the elite it improved to (elites.jsonl; a run from before
 * that file has elite.json's only), each event with the cursor after it as
 * its id. Reads at most `lines` lines of generations.jsonl, and never a
 * line past the last complete one.
 * @param {string} dir
 * @param {Cursor} cursor
 * @param {{ lines?: number, upTo?: number }} [page]  upTo: no generation past this one (a live run's last announced)
 * @returns {{ events: { id: string, type: string, data: any }[], cursor: Cursor, more: boolean }}  more: the page was full
 */
export function historyPage(dir, cursor, { lines = 256, upTo = Infinity } = {}) {
  /** @type {{ r: { generation: number }, after: number }[]} */
  const reports = [];
  let bytes = cursor.lines;
  eachJsonLine(join(dir, 'generations.jsonl'), (r, line) => {
    if (r.generation > upTo) return true;
    reports.push({ r, after: (bytes += Buffer.byteLength(line)) });
    return reports.length >= lines;
  }, { check: isReport, links: 'refuse', start: cursor.lines, first: cursor.generation + 1 });
  /** @type {{ id: string, type: string, data: unknown }[]} */
  const events = [];
  let c = cursor;
  const lastGeneration = reports.length ? /** @type {(typeof reports)[number]} */ (reports.at(-1)).r.generation : cursor.generation;
  /** @type {{ e: { generation: number, fitness?: unknown, goalReached?: unknown }, after: number }[]} */
  const elites = [];
  const elitesFile = join(dir, 'elites.jsonl');
  if (existsSync(elitesFile)) {
    let at = cursor.elites;
    eachJsonLine(elitesFile, (e, line) => {
      if (!Number.isInteger(e?.generation) || e.generation > lastGeneration) return true;
      elites.push({ e, after: (at += Buffer.byteLength(line)) });
      return false;
    }, { links: 'refuse', start: cursor.elites });
  } else {
    const e = eliteOnDisk(dir);
    if (e && e.generation > cursor.generation && e.generation <= lastGeneration) elites.push({ e, after: 0 });
  }
  let k = 0;
  // an elite at or before the cursor's generation that the page has not had (it went away between the two) comes first
  /** @param {number} generation */
  const elitesUpTo = (generation) => {
    while (k < elites.length && elites[k].e.generation <= generation) {
      const { e, after: eliteBytes } = elites[k++];
      c = { ...c, elites: eliteBytes || c.elites };
      events.push({ id: cursorId(c), type: 'elite', data: { generation: e.generation, fitness: e.fitness, goalReached: e.goalReached } });
    }
  };
  elitesUpTo(cursor.generation);
  for (const { r, after } of reports) {
    elitesUpTo(r.generation - 1);
    c = { generation: r.generation, lines: after, elites: c.elites };
    events.push({ id: cursorId(c), type: 'generation', data: r });
    elitesUpTo(r.generation);
  }
  return { events, cursor: c, more: reports.length >= lines };
}
