// The memory one evaluate() call shares with every worker thread (and with
// the main thread while it helps at start-up): the generation's chromosomes,
// a queue of work items that any lane claims one at a time, and what became
// of each item and individual.
//
// Why one block for the whole generation, claimed item by item: a message
// round trip to a worker costs about 0.3 ms against an evaluation of about
// 1.5 ms, and evaluations last from 5 to 1,200 steps. Claiming from shared
// memory costs a compare-and-swap, so no batching is needed, and no worker
// sits idle while another still holds a queue of unstarted individuals.
//
// Why shared rather than sent: the block outlives a worker. When a worker
// dies, is stopped at a time limit or retires after a trap, the main thread
// still reads which items finished (and their results), which one that
// worker was running and why it failed, so that nobody else is blamed or
// re-run. A claim is one atomic write of the item's status that names the
// lane, so "claimed" and "started" are the same instant: an item is either
// free (nobody's), or some lane's.
/** @typedef {import('./result-packing.js').ResultLayout} ResultLayout */

// Item status: kind in the high bits, the claiming lane in the low 16.
export const FREE = 0;
const RUNNING = 1;
const EVALUATED = 2;
const THREW = 3;    // the engine threw on every try; the text is the individual's
const TRAPPED = 4;  // the engine trapped; that worker retires
const SETTLED = 5;  // the main thread has dealt with the item (a dead lane's)
const LANE_BITS = 16;
const LANE_MASK = (1 << LANE_BITS) - 1;
const KINDS = ['free', 'running', 'evaluated', 'threw', 'trapped', 'settled'];

const TEXT_BYTES = 904; // a failure text is at most 300 UTF-16 units: 900 bytes of UTF-8

// Header, Int32 words.
const TAIL = 0;      // items posted (only the main thread appends)
const HEAD = 1;      // a hint: items before it are all claimed
const PROGRESS = 2;  // bumped (and notified) by a lane that found nothing left to claim
const CLOSED = 3;    // the main thread is done with the block: lanes drop it
const TRIES = 4;     // evaluations an individual may have in all: 1 + retries
const HEADER = 8;

/**
 * @typedef {object} BlockShape
 * @property {number} count     individuals
 * @property {number} genes     per chromosome
 * @property {number} capacity  work items the block can hold (first tries, re-tries and re-queues)
 * @property {number} lanes     lane slots: worker lanes, plus one for the main thread
 * @property {number} width     numbers per packed result
 */

/**
 * Byte offsets of each part of a block of this shape, and its size.
 * @param {BlockShape} shape
 */
function offsets({ count, genes, capacity, lanes, width }) {
  /** @type {Record<string, number>} */
  const o = {};
  let at = 0;
  /** @param {string} name @param {number} bytes */
  const take = (name, bytes, align = 4) => { at = Math.ceil(at / align) * align; o[name] = at; at += bytes; };
  take('header', 4 * HEADER);
  take('individual', 4 * capacity);
  take('status', 4 * capacity);
  take('current', 4 * lanes);     // item + 1 each lane is running, 0 when none
  take('startedAt', 4 * lanes);   // ms after the epoch when that item started
  take('lengths', 4 * count);     // failure text bytes per individual
  take('used', 4 * count);        // tries each individual has had, on any lane
  take('epoch', 8, 8);            // monotonicMs() when the block was made
  take('chromosomes', 8 * count * genes, 8);
  take('results', 8 * count * width, 8);
  take('texts', TEXT_BYTES * count);
  return { o, bytes: at };
}

/**
 * @param {SharedArrayBuffer} buffer
 * @param {BlockShape} shape
 */
function views(buffer, shape) {
  const { count, genes, capacity, lanes, width } = shape;
  const { o } = offsets(shape);
  return {
    header: new Int32Array(buffer, o.header, HEADER),
    individual: new Int32Array(buffer, o.individual, capacity),
    status: new Int32Array(buffer, o.status, capacity),
    current: new Int32Array(buffer, o.current, lanes),
    startedAt: new Int32Array(buffer, o.startedAt, lanes),
    lengths: new Int32Array(buffer, o.lengths, count),
    used: new Int32Array(buffer, o.used, count),
    epoch: new Float64Array(buffer, o.epoch, 1),
    chromosomes: new Float64Array(buffer, o.chromosomes, count * genes),
    results: new Float64Array(buffer, o.results, count * width),
    texts: new Uint8Array(buffer, o.texts, count * TEXT_BYTES),
  };
}

/** Milliseconds on the process's monotonic clock, the same on every thread. */
export function monotonicMs() {
  const [s, ns] = process.hrtime();
  return s * 1e3 + ns / 1e6;
}

/**
 * The main thread's side: creates a block and fills in the chromosomes.
 * @param {number[][]} chromosomes
 * @param {{ capacity: number, lanes: number, layout: ResultLayout, tries: number }} options
 *   tries: evaluations an individual may have in all, whatever becomes of them
 */
export function createWorkBlock(chromosomes, { capacity, lanes, layout, tries }) {
  const count = chromosomes.length;
  const genes = count ? chromosomes[0].length : 0;
  /** @type {BlockShape} */
  const shape = { count, genes, capacity, lanes, width: layout.width };
  const buffer = new SharedArrayBuffer(offsets(shape).bytes);
  const v = views(buffer, shape);
  chromosomes.forEach((c, i) => v.chromosomes.set(c, i * genes));
  v.epoch[0] = monotonicMs();
  v.header[TRIES] = tries;
  const decoder = new TextDecoder();

  /** @param {number} s */
  const kind = (s) => s >>> LANE_BITS;
  return {
    buffer,
    shape,
    /** Appends an item for individual `i`; returns its item number. Main thread only. @param {number} i */
    post(i) {
      const t = Atomics.load(v.header, TAIL);
      if (t >= capacity) throw new Error(`work block full (${capacity} items): a fault loop the pool should have stopped`);
      v.individual[t] = i;
      Atomics.store(v.header, TAIL, t + 1);
      return t;
    },
    posted: () => Atomics.load(v.header, TAIL),
    /** individual of item `t` @param {number} t */
    individualOf: (t) => v.individual[t],
    /**
     * What item `t` is: { kind, lane } with kind one of free, running,
     * evaluated, threw, trapped, settled.
     * @param {number} t
     */
    state(t) {
      const s = Atomics.load(v.status, t);
      return { kind: KINDS[kind(s)], lane: s & LANE_MASK };
    },
    /** The packed result of individual `i` (its item was evaluated). @param {number} i */
    result: (i) => layout.unpack(v.results, i * layout.width),
    /** The failure text of individual `i`'s last failed try. @param {number} i */
    text: (i) => decoder.decode(v.texts.slice(i * TEXT_BYTES, i * TEXT_BYTES + Atomics.load(v.lengths, i))),
    /** Tries individual `i` has left. @param {number} i */
    triesLeft: (i) => Math.max(0, tries - Atomics.load(v.used, i)),
    /** Gives back the try of an individual whose worker was stopped for another's sake. @param {number} i */
    refund(i) { Atomics.sub(v.used, i, 1); },
    /** Marks an item of a dead lane as dealt with, so that a replacement reusing the lane's slot is not mistaken for it. @param {number} t */
    settle(t) { Atomics.store(v.status, t, SETTLED << LANE_BITS); },
    /**
     * The item lane `k` is running and since when (ms on monotonicMs()), or
     * null. Consistent: the start read is that item's.
     * @param {number} k
     */
    running(k) {
      const c = Atomics.load(v.current, k);
      if (!c) return null;
      const since = Atomics.load(v.startedAt, k);
      // Still this lane's and unfinished after reading the start: then the
      // start was this item's (a lane writes the next start only after it
      // finished this item).
      if (Atomics.load(v.status, c - 1) !== ((RUNNING << LANE_BITS) | k)) return null;
      return { item: c - 1, since: v.epoch[0] + since };
    },
    /** The item on lane `k`'s status word, if it is still that lane's running one. @param {number} k */
    runningItemOf(k) {
      for (let t = 0; t < Atomics.load(v.header, TAIL); t++) {
        if (Atomics.load(v.status, t) === ((RUNNING << LANE_BITS) | k)) return t;
      }
      return -1;
    },
    /** Whether an item trapped on lane `k`. @param {number} k */
    trappedOn(k) {
      for (let t = 0; t < Atomics.load(v.header, TAIL); t++) {
        if (Atomics.load(v.status, t) === ((TRAPPED << LANE_BITS) | k)) return true;
      }
      return false;
    },
    progress: () => Atomics.load(v.header, PROGRESS),
    /**
     * Resolves when a lane reports progress after `seen` (or at once if it already has).
     * @param {number} seen
     * @returns {Promise<string>}
     */
    nextProgress(seen) {
      // (TypeScript's ES2022 library does not declare waitAsync; Node has it since 16.)
      const w = /** @type {any} */ (Atomics).waitAsync(v.header, PROGRESS, seen);
      return w.async ? w.value : Promise.resolve(w.value);
    },
    /** Ends the block: lanes drop it; any wait on its progress returns. */
    close() {
      Atomics.store(v.header, CLOSED, 1);
      Atomics.notify(v.header, PROGRESS);
    },
  };
}

/**
 * A lane's side of a block (a worker thread's, or the main thread's while it
 * helps).
 * @param {SharedArrayBuffer} buffer
 * @param {BlockShape} shape
 * @param {number} lane  this lane's slot
 */
export function openWorkBlock(buffer, shape, lane) {
  const v = views(buffer, shape);
  const { genes } = shape;
  const epoch = v.epoch[0];
  /** @param {number} k */
  const mine = (k) => (k << LANE_BITS) | lane;
  /** @param {number} t @param {number} k */
  const finish = (t, k) => {
    Atomics.store(v.status, t, mine(k));
    Atomics.store(v.current, lane, 0);
  };
  /** @param {number} t @param {string} text @param {number} k */
  const fail = (t, text, k) => {
    const i = v.individual[t];
    const { written } = new TextEncoder().encodeInto(text, v.texts.subarray(i * TEXT_BYTES, (i + 1) * TEXT_BYTES));
    Atomics.store(v.lengths, i, written);
    finish(t, k);
  };
  return {
    closed: () => Atomics.load(v.header, CLOSED) === 1,
    /**
     * Claims the next free item and marks it started on this lane; returns
     * the item, or -1 when none is free.
     */
    claim() {
      const tail = Atomics.load(v.header, TAIL);
      for (let t = Atomics.load(v.header, HEAD); t < tail; t++) {
        if (Atomics.compareExchange(v.status, t, FREE, mine(RUNNING)) !== FREE) continue;
        // the start first, then which item: see running() on the main side
        Atomics.store(v.startedAt, lane, Math.round(monotonicMs() - epoch));
        Atomics.store(v.current, lane, t + 1);
        // Move the hint on (a lower value only costs a longer scan).
        for (let h = Atomics.load(v.header, HEAD); h < t + 1;) {
          const seen = Atomics.compareExchange(v.header, HEAD, h, t + 1);
          if (seen === h) break;
          h = seen;
        }
        return t;
      }
      return -1;
    },
    /**
     * Counts one more try of individual `i`, if it has one left. Only one
     * lane holds an individual at a time, so no compare-and-swap is needed.
     * @param {number} i
     */
    takeTry(i) {
      const u = Atomics.load(v.used, i);
      if (u >= Atomics.load(v.header, TRIES)) return false;
      Atomics.store(v.used, i, u + 1);
      return true;
    },
    /** Restarts item `t`'s clock (a re-try in place). */
    restart() { Atomics.store(v.startedAt, lane, Math.round(monotonicMs() - epoch)); },
    /** @param {number} t */
    individualOf: (t) => v.individual[t],
    /** The chromosome of item `t`'s individual, as the plain array simulate() takes. @param {number} t */
    chromosome(t) {
      const i = v.individual[t];
      return Array.from(v.chromosomes.subarray(i * genes, (i + 1) * genes));
    },
    /** where individual i's result is packed */
    results: v.results,
    /** @param {number} i */
    resultOffset: (i) => i * shape.width,
    /** @param {number} t */
    evaluated: (t) => finish(t, EVALUATED),
    /** @param {number} t @param {string} text */
    threw: (t, text) => fail(t, text, THREW),
    /** @param {number} t @param {string} text */
    trapped: (t, text) => fail(t, text, TRAPPED),
    /** Tells the main thread this lane found nothing left to claim. */
    ranDry() {
      Atomics.add(v.header, PROGRESS, 1);
      Atomics.notify(v.header, PROGRESS);
    },
  };
}
