// One task's time limit, counted per evaluation from the moment the worker
// starts it. A limit started when the task is queued would also count the
// wait for a free worker, so that whether an evaluation times out would
// depend on the worker count and on scheduling. The worker announces each
// start in the task's shared block; Atomics.waitAsync wakes the main thread
// for it without a message, a poll or a thread of its own.

/**
 * @param {ReturnType<import('./task-block.js').createTaskBlock>} block
 * @param {number} ms  limit of one evaluation
 * @param {(index: number) => void} onOverrun  called once, with the index of the late individual
 * @returns {() => void}  stops watching (call it when the task settles)
 */
export function watchTimeLimit(block, ms, onOverrun) {
  let stopped = false;
  let timer = null;
  (async () => {
    let seen = 0;
    while (!stopped) {
      await block.nextStart(seen);
      const now = block.started();
      if (stopped || now === seen) continue;
      seen = now;
      clearTimeout(timer);
      const k = now - 1;
      // Still unfinished when the limit passes: late. (Finished, and the
      // wake-up for the next start not yet handled: not late.)
      timer = setTimeout(() => { if (!stopped && !block.finished(k)) { stopped = true; onOverrun(k); } }, ms);
    }
  })();
  return () => {
    stopped = true;
    clearTimeout(timer);
    block.wake();
  };
}
