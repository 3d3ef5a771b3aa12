// @ts-check
// The page's physics engine, replaced after a trap. A WebAssembly trap stops
// the engine's code in the middle of a call: its memory may hold half-made
// state, and the next simulation on it may never return (the run pool's
// lanes and the studio's simulation threads are replaced for the same
// reason). A page cannot end a thread, but it can make a new instance of the
// WASM: a trapped engine is dropped, and the next generation gets a fresh one.

/** Whether an error is a WebAssembly trap (any other throw leaves the engine as it was). */
export const isTrap = (/** @type {unknown} */ e) => typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;

/**
 * @param {(instance: number) => Promise<any>} create  a new engine: instance 0 is the first, each a WASM of its own
 */
export function createPageEngines(create) {
  /** @type {Promise<any> | null} */
  let current = null;
  let instances = 0;
  return {
    /** engines made so far */
    get instances() { return instances; },
    /** The engine to simulate on: the one made last, unless it trapped. */
    acquire() {
      if (!current) {
        const made = create(instances++);
        current = made.catch((e) => { if (current === made) current = null; throw e; });
      }
      return current;
    },
    /** The engine behind `held` trapped: it is never handed out again. */
    /** @param {unknown} held */
    retire(held) {
      if (current === held) current = null;
    },
  };
}
