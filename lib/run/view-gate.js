// Watch mode's gate: a run that a page watches waits, after each generation,
// until the page says it has shown it, so that a small run (or a class) sees
// every generation before the next is bred. It only ever delays a run: what
// the run computes never passes through it, so the result is the same with
// it, without it, and whatever the page does.
//
// Bounded: a page that has gone (closed, asleep, paused on one generation)
// holds the run at most `timeoutMs` once. After that the gate waits no more
// until the page shows a generation at least as new as the one it gave up on
// (a page catching up on old ones is not waited for again until it has).

/** ms a watched run waits for its page to show a generation before it goes on without it. */
export const VIEW_WAIT_MS = 30_000;

/**
 * @param {{ timeoutMs?: number }} [options]
 */
export function createViewGate({ timeoutMs = VIEW_WAIT_MS } = {}) {
  let watching = false;
  /** the newest generation the page has shown */
  let shown = -1;
  /** @type {number | null} the generation a wait gave up on, or null: until the page shows it, no wait */
  let gaveUpOn = null;
  /** @type {{ generation: number, resolve: () => void } | null} */
  let waiting = null;
  let waits = 0;
  let timeouts = 0;

  const release = () => {
    const w = waiting;
    waiting = null;
    w?.resolve();
  };

  return {
    get watching() { return watching; },
    get lastShown() { return shown; },
    /** waits that held the run, and those of them that ran out of time (for the tests and the summary) */
    get waits() { return waits; },
    get timeouts() { return timeouts; },
    /**
     * The page wants the run to wait for it (true) or not (false).
     * @param {boolean} on
     */
    watch(on) {
      watching = Boolean(on);
      if (watching) gaveUpOn = null;
      else release();
    },
    /**
     * The page has shown generation `generation`.
     * @param {number} generation
     */
    shown(generation) {
      if (generation > shown) shown = generation;
      if (gaveUpOn !== null && shown >= gaveUpOn) gaveUpOn = null;
      if (waiting && shown >= waiting.generation) release();
    },
    /**
     * Resolves once generation `generation` may be followed by the next: at
     * once when no page watches, else when the page has shown it, stops
     * watching, the signal aborts, or `timeoutMs` has passed.
     * @param {number} generation
     * @param {AbortSignal} [signal]
     * @returns {Promise<void>}
     */
    wait(generation, signal) {
      if (!watching || gaveUpOn !== null || shown >= generation || signal?.aborted) return Promise.resolve();
      release();
      waits += 1;
      return new Promise((resolve) => {
        const timer = setTimeout(() => {
          timeouts += 1;
          gaveUpOn = generation;
          release();
        }, timeoutMs);
        const onAbort = () => release();
        signal?.addEventListener('abort', onAbort, { once: true });
        waiting = {
          generation,
          resolve: () => {
            clearTimeout(timer);
            signal?.removeEventListener('abort', onAbort);
            resolve();
          },
        };
      });
    },
  };
}
