// The memory one pool task shares between the main thread and its worker.
// Shared rather than sent, because it must outlive the worker: when a worker
// dies, is stopped at a time limit or retires after a trap, the main thread
// still reads which individuals finished (and their results), which one was
// running, and why it failed, so that nobody else is blamed or re-run.
/** @typedef {import('./result-packing.js').ResultLayout} ResultLayout */

// What became of an individual.
const PENDING = 0;
const EVALUATED = 1;
const THREW = 2;    // the engine threw; its text is in the block
const TRAPPED = 3;  // the engine trapped; the worker retired

const TEXT_BYTES = 904; // a failure text is at most 300 UTF-16 units: 900 bytes of UTF-8

/**
 * Layout: Int32 [started, (padding), status × count, text length × count],
 * then Float64 results × count, then text bytes × count.
 * @param {SharedArrayBuffer} buffer
 * @param {number} count  individuals in the task
 * @param {ResultLayout} layout
 */
function views(buffer, count, layout) {
  const ints = new Int32Array(buffer, 0, 2 + 2 * count);
  return {
    ints,
    status: ints.subarray(2, 2 + count),
    lengths: ints.subarray(2 + count),
    results: new Float64Array(buffer, ints.byteLength, count * layout.width),
    texts: new Uint8Array(buffer, ints.byteLength + count * layout.width * 8, count * TEXT_BYTES),
  };
}

/**
 * The main thread's side.
 * @param {number} count
 * @param {ResultLayout} layout  how the run's results are packed
 */
export function createTaskBlock(count, layout) {
  const buffer = new SharedArrayBuffer(4 * (2 + 2 * count) + count * (layout.width * 8 + TEXT_BYTES));
  const { ints, status, lengths, results, texts } = views(buffer, count, layout);
  return {
    buffer,
    /** individuals the worker has started so far */
    started: () => Atomics.load(ints, 0),
    /** @param {number} k */
    finished: (k) => Atomics.load(status, k) !== PENDING,
    /**
     * @param {number} k
     * @returns {{ result?: import('../evaluator.js').EvaluationResult, fault?: string, trapped?: boolean } | null}  null: not finished
     */
    outcome(k) {
      const s = Atomics.load(status, k);
      if (s === PENDING) return null;
      if (s === EVALUATED) return { result: layout.unpack(results, k * layout.width) };
      const bytes = texts.slice(k * TEXT_BYTES, k * TEXT_BYTES + Atomics.load(lengths, k));
      return { fault: new TextDecoder().decode(bytes), trapped: s === TRAPPED };
    },
    /**
     * Resolves once the worker has started more than `seen` individuals, or
     * when wake() is called.
     * @param {number} seen
     */
    nextStart(seen) {
      // (TypeScript's ES2022 library does not declare waitAsync; Node has it since 16.)
      const w = /** @type {any} */ (Atomics).waitAsync(ints, 0, seen);
      return w.async ? w.value : Promise.resolve(w.value);
    },
    /** Releases a pending nextStart(). */
    wake: () => { Atomics.notify(ints, 0); },
  };
}

/**
 * The worker's side of the same block.
 * @param {SharedArrayBuffer} buffer
 * @param {number} count
 * @param {ResultLayout} layout
 */
export function openTaskBlock(buffer, count, layout) {
  const { ints, status, lengths, results, texts } = views(buffer, count, layout);
  const fail = (k, text, s) => {
    const { written } = new TextEncoder().encodeInto(text, texts.subarray(k * TEXT_BYTES, (k + 1) * TEXT_BYTES));
    Atomics.store(lengths, k, written);
    Atomics.store(status, k, s);
  };
  return {
    /** where individual k's result is packed (see result-packing.js) */
    results,
    /** @param {number} k */
    start(k) { Atomics.store(ints, 0, k + 1); Atomics.notify(ints, 0); },
    /** @param {number} k  once its result is packed */
    evaluated(k) { Atomics.store(status, k, EVALUATED); },
    /** @param {number} k @param {string} text */
    threw: (k, text) => fail(k, text, THREW),
    /** @param {number} k @param {string} text */
    trapped: (k, text) => fail(k, text, TRAPPED),
  };
}
