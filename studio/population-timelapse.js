// @ts-check
// The timelapse's source: every generation's champion of the run on screen
// (GET /api/runs/ID/champions, lib/node/studio/champions.js), in order, one
// at a time, as population events the view simulates and plays like any
// generation: the champion, with the best champion before it as the amber
// ghost, so that each generation is seen against the one it had to beat.
// None is skipped: while the run goes, the list grows and the timelapse
// plays on into it; after the run, any generation can be picked to play from.
import { api, runPath } from './api.js';

/** ms between asks for more champions while a live run has none new for the timelapse */
const POLL_MS = 1000;

/**
 * @param {(state: string) => void} onChange  the list grew, or a problem: the view says so
 */
export function createTimelapse(onChange) {
  /** @type {{ generation: number, fitness: number, chromosome: number[] }[]} */
  let list = [];
  /** @type {string | null} */
  let id = null;
  let live = false;
  let more = true;
  let source = '';
  let stride = 1;
  /** @type {Promise<void> | null} */
  let fetching = null;
  let problem = '';
  /** index in `list` of the next champion to play */
  let next = 0;
  let token = 0;
  let lastAsk = 0;

  async function fetchMore() {
    if (fetching || !id) return;
    const mine = token;
    const from = list.length ? list[list.length - 1].generation + 1 : 0;
    lastAsk = performance.now();
    fetching = /** @type {Promise<{ champions: typeof list, more: boolean, source: string, stride: number }>} */ (api(runPath(id, `/champions?from=${from}`))).then((r) => {
      if (mine !== token) return;
      // the in-memory list may have been thinned since: keep what is in order
      list.push(...r.champions.filter((c) => !list.length || c.generation > list[list.length - 1].generation));
      more = r.more;
      source = r.source;
      stride = r.stride;
      problem = '';
      onChange('grew');
    }, (/** @type {unknown} */ e) => {
      if (mine !== token) return;
      problem = `could not read the run's champions: ${e instanceof Error ? e.message : String(e)}`;
      onChange('problem');
    }).finally(() => { if (mine === token) fetching = null; });
  }

  /**
   * The best champion in list[0 .. i) (the one to beat), or null.
   * @param {number} i
   */
  function bestBefore(i) {
    /** @type {typeof list[number] | null} */
    let best = null;
    for (let k = 0; k < i; k++) if (!best || list[k].fitness > best.fitness) best = list[k];
    return best;
  }

  return {
    /**
     * The run whose champions are played: `s` a run summary, or null.
     * @param {{ id: string, live?: boolean } | null} s
     */
    setRun(s) {
      token += 1;
      id = s?.id ?? null;
      live = Boolean(s?.live);
      list = [];
      next = 0;
      more = true;
      problem = '';
      fetching = null;
      if (id) fetchMore();
    },
    /** The run is over: what is on the server now is the whole list. */
    set live(/** @type {boolean} */ on) { live = on; if (!on) more = true; },
    get problem() { return problem; },
    get source() { return source; },
    get stride() { return stride; },
    get count() { return list.length; },
    /** the generations the list holds so far, first and last */
    get span() { return list.length ? [list[0].generation, list[list.length - 1].generation] : null; },
    /** whether a next champion is on hand (else more is being asked for, or there is none yet) */
    get waiting() { return next >= list.length; },
    /** The timelapse plays on from generation `g` (the first champion at or after it). */
    /** @param {number} g */
    playFrom(g) {
      const i = list.findIndex((c) => c.generation >= g);
      next = i < 0 ? Math.max(0, list.length - 1) : i;
    },
    /**
     * The next champion as a population event, or null (none on hand yet:
     * more is asked for, now or, for a live run, again in a moment).
     */
    take() {
      if (next >= list.length) {
        if ((more || live) && performance.now() - lastAsk > (more ? 0 : POLL_MS)) fetchMore();
        return null;
      }
      // ask ahead, so that the list never runs dry while one plays
      if (list.length - next < 3 && (more || live) && performance.now() - lastAsk > POLL_MS) fetchMore();
      const c = list[next];
      const before = bestBefore(next);
      next += 1;
      return {
        generation: c.generation, size: 1, shown: 1, timelapse: true,
        // the best before it is drawn beside it; the first champion has none but itself
        elite: before ? { generation: before.generation, fitness: before.fitness, chromosome: before.chromosome } : { generation: c.generation, fitness: c.fitness, chromosome: c.chromosome },
        individuals: [{ index: 0, fitness: c.fitness, chromosome: c.chromosome }],
      };
    },
    /** Whether the last champion on hand has been taken and no more will come. */
    get ended() { return !live && !more && !fetching && next >= list.length; },
  };
}
