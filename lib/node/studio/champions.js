// Every generation's champion, for the page's timelapse: the best
// individual each generation evaluated (its genome and fitness), so that a
// user can watch generation 1 stumble and generation 60 walk, during the run
// or after it, and after the studio restarts. The population feed sends only
// the latest generation, and misses generations a slow page has not taken;
// this list misses none.
//
// A run's champions.jsonl (lib/run/champions.js, written by the run with its
// other files) is where they are read from: it has each generation's best few
// and its spread, bounded by thinning long runs. A run from before that file
// has two stand-ins: a list kept in memory by the run this studio is running
// (bounded by thinning the same way: once it holds `max` generations, every
// other one is let go), and on disk its improved elites (elites.jsonl), each
// the champion of the generation that found it.
import { join } from 'node:path';
import { existsSync, statSync } from 'node:fs';
import { eachJsonLine } from '../io/jsonl.js';
import { SkelevoError } from '../../support/errors.js';
import { championsLineProblem, championStride } from '../../run/champions.js';

/** The bounds (docs/studio.md says them to users). */
export const CHAMPIONS = Object.freeze({
  /** generations kept per run before the list is thinned to every other one */
  max: 2000,
  /** champions one GET answers with at most (the page asks again for the rest) */
  page: 100,
});

/** @typedef {{ generation: number, fitness: number, chromosome: number[], spread?: object }} Champion */

/**
 * @param {Partial<typeof CHAMPIONS>} [bounds]
 */
export function createChampions(bounds = {}) {
  const b = { ...CHAMPIONS, ...bounds };
  /** @type {{ generation: number, fitness: number, chromosome: number[] }[]} */
  let kept = [];
  let stride = 1;
  return {
    get stride() { return stride; },
    get size() { return kept.length; },
    /** the first generation kept, or null */
    get first() { return kept.length ? kept[0].generation : null; },
    /**
     * A generation evaluated: its best individual that did not fail is kept
     * (a generation whose every individual failed has no champion).
     * @param {{ generation: number, chromosomes: number[][], results: { fitness: { total: number }, failed?: string }[] }} g
     */
    add(g) {
      if (g.generation % stride !== 0) return;
      let best = -1;
      for (let i = 0; i < g.results.length; i++) {
        if (g.results[i].failed) continue;
        if (best < 0 || g.results[i].fitness.total > g.results[best].fitness.total) best = i;
      }
      if (best < 0) return;
      // a resumed run evaluates again from its checkpoint: a generation seen before is replaced
      kept = kept.filter((c) => c.generation < g.generation);
      kept.push({ generation: g.generation, fitness: g.results[best].fitness.total, chromosome: g.chromosomes[best] });
      if (kept.length > b.max) {
        stride *= 2;
        kept = kept.filter((c) => c.generation % stride === 0);
      }
    },
    /**
     * The champions of generation `from` on, oldest first, a page at a time.
     * @param {number} from
     */
    from(from) {
      const start = kept.findIndex((c) => c.generation >= from);
      const list = start < 0 ? [] : kept.slice(start, start + b.page);
      return { source: 'memory', stride, champions: list, more: start >= 0 && start + b.page < kept.length };
    },
  };
}

/**
 * A run directory's champions from its improved
 * elites, from generation `from` on. Each is the best of its generation (an
 * improvement is), so the timelapse shows every step the run took up.
 * @param {string} dir
 * @param {number} from
 * @param {Partial<typeof CHAMPIONS>} [bounds]
 */
export function eliteChampionsOnDisk(dir, from, bounds = {}) {
  const b = { ...CHAMPIONS, ...bounds };
  const file = join(dir, 'elites.jsonl');
  /** @type {Champion[]} */
  const champions = [];
  let more = false;
  if (existsSync(file)) {
    try {
      eachJsonLine(file, (e) => {
        if (!Number.isInteger(e?.generation) || e.generation < from || !Array.isArray(e.chromosome) || typeof e.fitness?.total !== 'number') return false;
        if (champions.length >= b.page) { more = true; return true; }
        champions.push({ generation: e.generation, fitness: e.fitness.total, chromosome: e.chromosome });
        return false;
      }, { links: 'refuse' });
    } catch (e) {
      if (!(e instanceof SkelevoError)) throw e;
      // a damaged line: the champions before it are still the run's
    }
  }
  return { source: /** @type {const} */ ('elites'), stride: 1, champions, more };
}

/**
 * Where each line of a champions.jsonl starts, by generation: built by one
 * read, and carried on from its end as the file grows, so that a page of
 * champions reads that page's lines and not the whole file.
 * @type {Map<string, { ino: number, bytes: number, lines: number, at: { generation: number, byte: number }[] }>}
 */
const indexes = new Map();
/** Indexes kept at most (one per run directory read lately). */
const INDEXES = 64;

/**
 * The index of `file` as it is now; null if it is missing or holds no line.
 * @param {string} file
 */
function indexOf(file) {
  const st = statSync(file, { throwIfNoEntry: false });
  if (!st?.isFile() || st.size === 0) return null;
  let ix = indexes.get(file);
  // a file cut back (a resume) or replaced is read again from its start
  if (!ix || ix.ino !== st.ino || ix.bytes > st.size) ix = { ino: st.ino, bytes: 0, lines: 0, at: [] };
  if (ix.bytes < st.size) {
    let byte = ix.bytes;
    const r = eachJsonLine(file, (v, line) => {
      const problem = championsLineProblem(v);
      if (problem) throw new SkelevoError(`line ${ix.lines + 1} ${problem}`, { file });
      // a resumed run's file is cut back before it is written again: generations only grow
      if (!ix.at.length || v.generation > /** @type {{ generation: number }} */ (ix.at.at(-1)).generation) ix.at.push({ generation: v.generation, byte });
      byte += Buffer.byteLength(line);
      ix.lines += 1;
    }, { links: 'refuse', start: ix.bytes, first: ix.lines });
    if (r.lines) ix.bytes = byte; // a torn last line (a kill's, or one being written) is read once it is whole
  }
  indexes.delete(file);
  indexes.set(file, ix);
  if (indexes.size > INDEXES) indexes.delete(/** @type {string} */ (indexes.keys().next().value)); // (not empty: over INDEXES)
  return ix.at.length ? ix : null;
}

/**
 * A run directory's champions, from generation `from` on, a page at a time:
 * from its champions.jsonl, or, for a run from before that file, its
 * improved elites. Each champion with its generation's spread.
 * @param {string} dir
 * @param {number} from
 * @param {Partial<typeof CHAMPIONS>} [bounds]
 * @returns {{ source: 'champions' | 'elites', stride: number, champions: { generation: number, fitness: number, chromosome: number[], spread?: object }[], more: boolean }}
 */
export function championsOnDisk(dir, from, bounds = {}) {
  const b = { ...CHAMPIONS, ...bounds };
  const file = join(dir, 'champions.jsonl');
  let ix;
  try {
    ix = indexOf(file);
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e;
    indexes.delete(file);
    ix = null; // a damaged file: the improved elites still show the run's steps up
  }
  if (!ix) return eliteChampionsOnDisk(dir, from, bounds);
  const start = ix.at.findIndex((a) => a.generation >= from);
  if (start < 0) return { source: 'champions', stride: 1, champions: [], more: false };
  /** @type {Champion[]} */
  const champions = [];
  eachJsonLine(file, (v) => {
    if (champions.length >= b.page) return true;
    if (champions.length && v.generation <= /** @type {Champion} */ (champions.at(-1)).generation) return false;
    const [best] = v.champions;
    champions.push({ generation: v.generation, fitness: best.fitness, chromosome: best.chromosome, spread: v.spread });
    return false;
  }, { links: 'refuse', start: ix.at[start].byte, first: start });
  // a long run's lines are every 2^k-th generation from some point on (lib/run/champions.js)
  const stride = champions.length ? championStride(/** @type {Champion} */ (champions.at(-1)).generation) : 1;
  return { source: 'champions', stride, champions, more: start + champions.length < ix.at.length };
}
