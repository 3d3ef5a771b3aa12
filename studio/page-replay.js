// @ts-check
// Replays in the page: an elite document replayed on this browser's own
// physics, in a worker (replay-worker.js), before any server is asked. What
// the page cannot do (no Worker, no WebAssembly, an engine that fails to load
// or traps) rejects with a PageReplayUnavailable, and the caller asks the
// server; a document the library refuses rejects as the server would refuse it.

export class PageReplayUnavailable extends Error {}

/** A refusal of the document itself, as the library words it (and the field it names). */
export class PageReplayRefused extends Error {
  /** @param {string} message  @param {string | undefined} path */
  constructor(message, path) { super(message); this.path = path; }
}

let worker = null;
let jobs = 0;
/** @type {Map<number, { resolve: (reply: any) => void, reject: (e: Error) => void }>} */
const pending = new Map();

/** @param {Error} e */
function failAll(e) {
  for (const p of pending.values()) p.reject(e);
  pending.clear();
  worker = null;
}

function start() {
  if (typeof Worker === 'undefined' || typeof WebAssembly === 'undefined') throw new PageReplayUnavailable('this browser has no Web Workers or WebAssembly');
  const w = new Worker(new URL('./replay-worker.js', import.meta.url), { type: 'module' });
  w.onmessage = ({ data }) => {
    const p = pending.get(data.job);
    if (!p) return;
    pending.delete(data.job);
    if (data.reply) p.resolve(data.reply);
    else if (data.kind === 'invalid') p.reject(new PageReplayRefused(data.error, data.path));
    else p.reject(new PageReplayUnavailable(data.error));
  };
  // a worker that fails to load (its module, or the WASM it imports) can replay nothing
  w.onerror = (e) => { e.preventDefault?.(); failAll(new PageReplayUnavailable(e.message || 'the replay worker failed to load')); };
  return w;
}

/**
 * The replay reply of elite document `elite`, simulated in this browser.
 * @param {unknown} elite
 * @param {{ echo?: boolean }} [options]  echo: the reply carries the document too
 * @returns {Promise<any>}
 */
export function replayInPage(elite, { echo = false } = {}) {
  return new Promise((resolve, reject) => {
    try {
      worker ??= start();
    } catch (e) {
      reject(e instanceof PageReplayUnavailable ? e : new PageReplayUnavailable(e instanceof Error ? e.message : String(e)));
      return;
    }
    const job = ++jobs;
    pending.set(job, { resolve, reject });
    worker.postMessage({ job, elite, echo });
  });
}
