// Every generation's champion, for the page's timelapse: the best
// individual each generation evaluated (its genome and fitness), so that a
// user can watch generation 1 stumble and generation 60 walk, during the run
// or after it. The population feed sends only the latest generation, and
// misses generations a slow page has not taken; this list misses none.
//
// Kept in memory by the run (a genome is a few hundred numbers: 2,000 of a
// human's are about 3 MB), bounded by thinning: once it holds `max`
// generations, every other one is let go and only every 2nd (then 4th, …)
// generation is kept from then on, so that a run of any length keeps an even
// share of its whole span. A run that is only on disk (the studio restarted,
// or the CLI wrote it) has no list: its improved elites (elites.jsonl) are
// its champions there, each the champion of the generation that found it.
import { join } from 'node:path';
import { existsSync } from 'node:fs';
import { eachJsonLine } from '../io/jsonl.js';
import { SkelevoError } from '../../support/errors.js';

/** The bounds (docs/studio.md says them to users). */
export const CHAMPIONS = Object.freeze({
  /** generations kept per run before the list is thinned to every other one */
  max: 2000,
  /** champions one GET answers with at most (the page asks again for the rest) */
  page: 100,
});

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
 * A run directory's champions when no list is in memory: its improved
 * elites, from generation `from` on. Each is the best of its generation (an
 * improvement is), so the timelapse shows every step the run took up.
 * @param {string} dir
 * @param {number} from
 * @param {Partial<typeof CHAMPIONS>} [bounds]
 */
export function championsOnDisk(dir, from, bounds = {}) {
  const b = { ...CHAMPIONS, ...bounds };
  const file = join(dir, 'elites.jsonl');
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
  return { source: 'elites', stride: 1, champions, more };
}
