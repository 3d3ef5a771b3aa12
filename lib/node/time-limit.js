// One task's time limit, counted per evaluation from the moment the worker
// starts it. A limit started when the task is queued would also count the
// wait for a free worker, so that whether an evaluation times out would
// depend on the worker count and on scheduling. The worker announces each
// start in the task's shared block; Atomics.waitAsync wakes the main thread
// for it without a message, a poll or a thread of its own (measured: 14-24 µs
// of main-thread time per evaluation on the 2-core VM).

/**
 * @param {ReturnType<import('./task-block.js').createTaskBlock>} block
 * @param {number} ms  limit of one evaluation
 * @param {(index: number) => void} onOverrun  called once, with the index of the late individual
 * @returns {() => void}  stops watching (call it when the task settles)
 */
export function watchTimeLimit(block, ms, onOverrun) {
  let stopped = false;
  let timer = null;
  let running = -1;
  const expire = () => {
    // Still unfinished when the limit passes: late. (Finished, and the
    // wake-up for the next start not yet handled: not late.)
    if (!stopped && !block.finished(running)) { stopped = true; onOverrun(running); }
  };
  const onStart = () => {
    if (stopped) return;
    const started = block.started();
    if (started - 1 !== running) {
      running = started - 1;
      // one timer per task, restarted (not re-made) at every start
      if (timer) timer.refresh(); else timer = setTimeout(expire, ms);
    }
    block.nextStart(started).then(onStart);
  };
  block.nextStart(0).then(onStart);
  return () => {
    stopped = true;
    clearTimeout(timer);
    block.wake();
  };
}
