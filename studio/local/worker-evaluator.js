// @ts-check
// The static page's evaluator: the `evaluate(chromosomes) → results` seam of
// lib/run/evaluator.js on a pool of Web Workers (evaluation-worker.js), as
// lib/node/evaluation/pool-evaluator.js is on worker threads. Results are
// placed by index, so a generation's results, and so the whole run, are the
// same on 1 worker or 4, whichever finishes first.
//
// Faults are charged as the Node pool charges them: a throw is tried again in
// place, a trap or a time limit overrun ends that worker (a trapped engine
// may be corrupt; a worker cannot be interrupted) and the individual goes
// back to the queue while it has tries left; then it gets the failed fitness
// and the same text the Node pool would give it.
import { DEFAULT_RETRIES, failedResult } from '../../lib/run/evaluator.js';
import { EngineError } from '../../lib/support/errors.js';
import { box2dBase } from '../box2d-base.js';
import { compileBox2D } from '../../adapters/box2d-wasm-browser.js';

/** @typedef {import('../../lib/simulation/simulate.js').SimulationOptions} SimulationOptions */

/**
 * A worker's answer for one individual (evaluation-worker.js): its result, or why it has none.
 * @typedef {{ index: number, used: number, result?: import('../../lib/run/evaluator.js').EvaluationResult, threw?: string, trapped?: string }} WorkerReply
 */

/** ms one evaluation may take, from when its worker starts it: Node's pool default. */
export const EVALUATION_TIMEOUT = 30_000;
/** The most workers a page starts: the issue's, and more than that only competes with the page's own drawing. */
export const MAX_BROWSER_WORKERS = 4;

/** As many workers as the machine has cores, up to MAX_BROWSER_WORKERS. */
export function browserWorkers() {
  const cores = Number(globalThis.navigator?.hardwareConcurrency) || 1;
  return Math.max(1, Math.min(cores, MAX_BROWSER_WORKERS));
}

/**
 * @param {object} o
 * @param {import('../../lib/creature/skeleton.js').SkeletonModel} o.model
 * @param {object} o.simulation  simulationOptions(config)
 * @param {{ name: string, version: string, build?: string }} o.engine  the page's engine: every worker must load the same build
 * @param {number} [o.workers]
 * @param {number} [o.retries]
 * @param {number} [o.evaluationTimeout]
 * @returns {import('../../lib/run/evaluator.js').Evaluator & { workers: number }}
 */
export function createWorkerEvaluator({ model, simulation, engine, workers = browserWorkers(), retries = DEFAULT_RETRIES, evaluationTimeout = EVALUATION_TIMEOUT }) {
  const tries = 1 + retries;
  const init = { skeleton: model.document, simulation, base: box2dBase() };
  // compiled once, by the page, for every worker: each then starts on code the others have already optimised (the adapter says why)
  const compiled = compileBox2D(init.base);
  let closed = false;
  /** @type {null | { onMessage: (slot: Slot, msg: WorkerReply) => void, onBroken: (e: Error) => void }} */
  let job = null;

  function startSlot() {
    const worker = new Worker(new URL('./evaluation-worker.js', import.meta.url), { type: 'module' });
    const slot = { worker, busy: /** @type {null | { index: number, timer: any }} */ (null), ready: /** @type {Promise<void>} */ (/** @type {any} */ (null)), live: true };
    let refuse = /** @type {(e: Error) => void} */ (() => {});
    slot.ready = new Promise((resolve, reject) => {
      refuse = reject;
      worker.onmessage = (e) => {
        const msg = e.data;
        if ('ready' in msg) {
          if (!msg.ready) { reject(new EngineError(`a Web Worker could not load the physics engine: ${msg.error}`, { path: 'engine' })); return; }
          const same = /** @type {const} */ (['name', 'version', 'build']).every((k) => msg.engine[k] === engine[k]);
          if (!same) { reject(new EngineError(`a Web Worker loaded ${msg.engine.name} ${msg.engine.version} (${msg.engine.build}), the page runs ${engine.name} ${engine.version} (${engine.build})`, { path: 'engine' })); return; }
          resolve();
          return;
        }
        job?.onMessage(slot, msg);
      };
      worker.onerror = (e) => {
        e.preventDefault?.();
        const error = new EngineError(`a Web Worker failed: ${e.message || 'its module did not load'}`, { path: 'engine' });
        reject(error);
        job?.onBroken(error);
      };
    });
    slot.ready.catch(() => {}); // awaited by whoever dispatches to it
    compiled.then((module) => worker.postMessage({ init: { ...init, module } }), (e) => {
      refuse(new EngineError(`the page could not load the physics engine: ${/** @type {{ message?: unknown } | null | undefined} */ (e)?.message ?? e}`, { path: 'engine' }));
    });
    return slot;
  }
  /** @typedef {ReturnType<typeof startSlot>} Slot */
  const slots = Array.from({ length: workers }, startSlot);
  /** Ends a worker whose engine may be corrupt (a trap) or that overran its time, and starts a fresh one in its place. */
  /** @param {Slot} slot */
  function replace(slot) {
    slot.live = false;
    if (slot.busy) clearTimeout(slot.busy.timer);
    slot.worker.terminate();
    const fresh = startSlot();
    slots[slots.indexOf(slot)] = fresh;
    return fresh;
  }

  return {
    workers,
    async evaluate(chromosomes, { signal } = {}) {
      if (closed) throw new Error('evaluator is closed');
      if (signal?.aborted) throw signal.reason;
      const n = chromosomes.length;
      const results = new Array(n);
      const left = new Array(n).fill(tries);
      const queue = Array.from({ length: n }, (_, i) => i);
      let resolved = 0;
      if (n === 0) return results;
      return new Promise((resolve, reject) => {
        let over = false;
        const finish = (/** @type {unknown} */ error = undefined) => {
          if (over) return;
          over = true;
          job = null;
          signal?.removeEventListener('abort', onAbort);
          if (error) reject(error); else resolve(results);
        };
        const settle = (/** @type {number} */ i, /** @type {import('../../lib/run/evaluator.js').EvaluationResult} */ result) => {
          if (results[i] !== undefined) return;
          results[i] = result;
          resolved += 1;
          if (resolved === n) finish();
        };
        // Individual i's try failed by its own fault: again on a fresh worker while it has tries left, else failed.
        const charge = (/** @type {number} */ i, /** @type {string} */ why) => {
          if (left[i] > 0) queue.push(i); else settle(i, failedResult(/** @type {SimulationOptions} */ (simulation), why));
        };
        const dispatch = (/** @type {Slot} */ slot) => {
          slot.ready.then(() => {
            if (over || !slot.live || slot.busy || !queue.length) return;
            // the queue was just seen non-empty
            const index = /** @type {number} */ (queue.shift());
            const timer = setTimeout(() => {
              left[index] -= 1;
              const fresh = replace(slot);
              charge(index, `timeout: evaluation took longer than ${evaluationTimeout} ms`);
              dispatchAll();
              void fresh;
            }, evaluationTimeout);
            slot.busy = { index, timer };
            slot.worker.postMessage({ index, chromosome: chromosomes[index], tries: left[index] });
          }, (e) => finish(e));
        };
        const dispatchAll = () => { for (const s of slots) dispatch(s); };
        const onAbort = () => {
          // a generation stopped mid-way is dropped whole: its workers are ended, not waited for
          for (const s of [...slots]) if (s.busy) replace(s);
          finish(signal?.reason);
        };
        signal?.addEventListener('abort', onAbort, { once: true });
        job = {
          onMessage(slot, msg) {
            if (!slot.live || !slot.busy || slot.busy.index !== msg.index) return;
            clearTimeout(slot.busy.timer);
            slot.busy = null;
            const i = msg.index;
            left[i] -= msg.used;
            if (msg.result) settle(i, msg.result);
            else if (msg.threw) settle(i, failedResult(/** @type {SimulationOptions} */ (simulation), msg.threw));
            else if (msg.trapped) { replace(slot); charge(i, msg.trapped); }
            if (!over) dispatchAll();
          },
          onBroken: (e) => finish(e),
        };
        dispatchAll();
      });
    },
    async close() {
      if (closed) return;
      closed = true;
      for (const s of slots) { s.live = false; if (s.busy) clearTimeout(s.busy.timer); s.worker.terminate(); }
    },
  };
}
