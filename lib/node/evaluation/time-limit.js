// The time limit of one evaluation, counted from the moment a lane starts
// it. A limit started when the generation is posted would also count the
// wait for a free worker, so that whether an evaluation times out would
// depend on the worker count and on scheduling.
//
// A lane writes each start time into the work block (on the process's
// monotonic clock, which every thread shares); the main thread keeps one
// timer per lane and, when it fires, reads what that lane is running and
// since when: overrun, or re-armed for the rest of that evaluation's time.
// So a timer fires about once per limit (30 s by default), not once per
// evaluation: waking the main thread at every start, as this module did
// before, cost 14-24 µs of main-thread time per evaluation, taken from the
// cores the workers run on.
import { monotonicMs } from './work-block.js';

/**
 * @param {{ running(k: number): { item: number, since: number } | null }} block
 * @param {number} lanes  lanes 0 … lanes − 1 are watched
 * @param {number} ms  limit of one evaluation
 * @param {(lane: number, item: number) => void} onOverrun  called once per overrunning item
 * @returns {() => void}  stops watching (call it when the block is done)
 */
export function watchTimeLimits(block, lanes, ms, onOverrun) {
  const timers = new Array(lanes);
  let stopped = false;
  /** @param {number} k */
  const check = (k) => {
    if (stopped) return;
    const r = block.running(k);
    if (!r) { timers[k] = setTimeout(check, ms, k); return; }
    const left = r.since + ms - monotonicMs();
    if (left <= 0) { onOverrun(k, r.item); timers[k] = setTimeout(check, ms, k); return; }
    // + 1: a timer may fire up to a millisecond early
    timers[k] = setTimeout(check, left + 1, k);
  };
  for (let k = 0; k < lanes; k++) timers[k] = setTimeout(check, ms, k);
  return () => {
    stopped = true;
    timers.forEach(clearTimeout);
  };
}
