// Worker threads with an engine loaded, kept for as long as the pool lives:
// piscina starts them, replaces one that dies and stops them; on each runs a
// lane (lane.js) that takes work items from the open work blocks. The pool
// knows engines, not runs: any number of evaluators (createPoolEvaluator
// with `pool`) can share it, one after another or at once, so that a
// program running many evolutions (the studio, a queue worker, a sweep)
// loads the engine once per thread rather than once per run.
import { Piscina } from 'piscina';
import { MessageChannel } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { checkWorkers } from './worker-count.js';
import { threadSpecifier } from './thread-engine.js';
import { SIGNAL, STOP } from './lane.js';
import { EngineError } from '../../support/errors.js';

// a CommonJS door, so that piscina never require()s the ES module (evaluation-worker.cjs says why)
const WORKER = new URL('./evaluation-worker.cjs', import.meta.url).href;

export const WORKER_POOL_DEFAULTS = Object.freeze({
  /** ms all workers together may take to load the engine at start */
  startupTimeout: 120_000,
  /** ms a lane waits for work before it returns its thread to piscina (idle, not keeping the process alive) */
  idleMs: 1000,
});

/** Lane deaths in a row with nobody to blame before the pool gives up. */
const STRIKES = 3;

/** @param {unknown} e  whatever a worker failed with: an Error, or anything thrown */
const firstLine = (e) => String(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e).split('\n')[0];

/**
 * @typedef {object} BlockOwner  an evaluator's open block, as the pool sees it
 * @property {{ buffer: SharedArrayBuffer, shape: import('./work-block.js').BlockShape }} block
 * @property {number} specId
 * @property {() => void} [wake]  called when the pool breaks, so that a waiting evaluate() sees it
 * @property {(lane: number, error: unknown, stoppedFor: unknown) => boolean} onLaneDeath
 *   called when lane `lane`'s worker died (`stoppedFor`: what stop() was given, if the pool stopped
 *   it); returns whether one of this block's items was running there
 */

/**
 * @param {object} options
 * @param {import('../../simulation/physics-adapter.js').Engine & { specifier?: string }} options.engine  loaded by name or path
 * @param {number} [options.workers]  default os.availableParallelism(); at most maxWorkers()
 * @param {number} [options.startupTimeout]
 * @param {number} [options.idleMs]
 * @param {import('node:worker_threads').ResourceLimits} [options.resourceLimits]
 */
export function createWorkerPool({ engine, workers: asked, startupTimeout = WORKER_POOL_DEFAULTS.startupTimeout, idleMs = WORKER_POOL_DEFAULTS.idleMs, resourceLimits }) {
  const adapter = threadSpecifier(engine);
  const workers = checkWorkers(asked ?? availableParallelism());
  const started = new Int32Array(new SharedArrayBuffer(4));
  const words = new Int32Array(new SharedArrayBuffer(8));
  const piscina = new Piscina({
    filename: WORKER,
    minThreads: workers,
    maxThreads: workers,
    idleTimeout: Infinity,
    resourceLimits,
    workerData: { adapter, expectEngine: { name: engine.name, version: engine.version, build: engine.build }, started },
  });

  // piscina reports a worker that fails outside any task (one that cannot
  // load the engine, at start or as a replacement) as an 'error' on the pool,
  // for the pool's whole life. No individual is at fault, so none is failed
  // for it: every run on the pool stops with this error instead.
  /** @type {Set<BlockOwner & { wake?: () => void }>} the blocks being evaluated */
  const owners = new Set();
  /** @type {EngineError | null} */
  let broken = null;
  /** @type {(e: EngineError) => void} */
  let reportBroken;
  /** @type {Promise<never>} it only ever rejects */
  const whenBroken = new Promise((_, reject) => { reportBroken = reject; });
  whenBroken.catch(() => {});
  /** @param {EngineError} e */
  const breakWith = (e) => {
    if (broken) return;
    broken = e;
    reportBroken(e);
    for (const owner of owners) owner.wake?.();
  };
  piscina.on('error', (e) => {
    breakWith(new EngineError(Atomics.load(started, 0) < workers
      ? `worker threads could not start the engine: ${firstLine(e)}`
      : `a worker thread failed outside any evaluation (a replacement starting the engine), so the pool cannot go on: ${firstLine(e)}`,
    { path: 'workers', cause: e }));
  });
  const startClock = setTimeout(() => {
    if (Atomics.load(started, 0) < workers) breakWith(new EngineError(`worker threads did not all start within ${startupTimeout} ms`, { path: 'workers' }));
  }, startupTimeout);
  startClock.unref();

  const specs = new Map(); // id → spec
  let nextSpec = 1;
  let strikes = 0;
  let closed = false;
  /**
   * for diagnostics and tests: `lanes`, lane tasks started (a parked or dead
   * lane is started again); `returned`, lane tasks that gave their thread back
   * (parked when idle, or stopped)
   */
  const stats = { lanes: 0, returned: 0 };

  /**
   * @typedef {object} Lane
   * @property {boolean} running  its piscina task is queued or running
   * @property {import('node:worker_threads').MessagePort} port
   * @property {Set<number>} specs  specs sent to it
   * @property {AbortController} ac
   * @property {unknown} stoppedFor
   * @property {Promise<unknown> | null} task  null only until piscina.run() gives it, at once
   */
  /** @type {(Lane | null)[]} */
  const lanes = Array.from({ length: workers }, () => null);

  /** @param {Lane} lane @param {BlockOwner} owner */
  const send = (lane, owner) => {
    if (!lane.specs.has(owner.specId)) {
      lane.port.postMessage({ spec: { id: owner.specId, ...specs.get(owner.specId) } });
      lane.specs.add(owner.specId);
    }
    lane.port.postMessage({ block: owner.block.buffer, shape: owner.block.shape, specId: owner.specId });
  };

  /** @param {number} k */
  function startLane(k) {
    const { port1, port2 } = new MessageChannel();
    /** @type {Lane} */
    const lane = { running: true, port: port1, specs: new Set(), ac: new AbortController(), stoppedFor: undefined, task: null };
    lanes[k] = lane;
    stats.lanes += 1;
    for (const owner of owners) send(lane, owner);
    lane.task = piscina.run({ lane: k, port: port2, ctrl: words.buffer, idleMs }, { transferList: [port2], signal: lane.ac.signal }).then(
      () => {
        // parked (idle) or stopped: its thread is free again
        lane.running = false;
        stats.returned += 1;
        port1.close();
        if (lanes[k] === lane && owners.size && !closed && !broken) startLane(k);
      },
      (e) => {
        lane.running = false;
        port1.close();
        if (closed) return;
        let blamed = false;
        for (const owner of [...owners]) if (owner.onLaneDeath(k, e, lane.stoppedFor)) blamed = true;
        strikes = blamed || lane.stoppedFor !== undefined ? 0 : strikes + 1;
        if (strikes >= STRIKES) {
          breakWith(new EngineError(`worker threads fail before evaluating anything: ${firstLine(e)}`, { path: 'workers', cause: e }));
        }
        // piscina is already starting a replacement thread; the lane waits for it
        if (lanes[k] === lane && !broken) startLane(k);
      },
    );
  }

  const signal = () => {
    Atomics.add(words, SIGNAL, 1);
    Atomics.notify(words, SIGNAL);
  };

  return {
    workers,
    stats,
    /** the pool's engine, as the main thread loaded it */
    engine,
    /** worker threads that have loaded the engine so far (replacements included) */
    warm: () => Atomics.load(started, 0),
    /** the error that stopped the pool, or null */
    get broken() { return broken; },
    /** rejects with that error */
    whenBroken,
    /**
     * A run's skeleton and settings, sent to each lane once; returns its id.
     * @param {{ skeleton: unknown, simulation: object }} spec
     */
    addSpec(spec) {
      const id = nextSpec++;
      specs.set(id, spec);
      return id;
    },
    /** @param {number} id */
    removeSpec(id) {
      specs.delete(id);
      for (const lane of lanes) {
        if (!lane?.specs.delete(id)) continue;
        if (lane.running) lane.port.postMessage({ forget: id });
      }
    },
    /**
     * Hands a block to every lane, starting the lanes that are not running.
     * @param {BlockOwner} owner
     */
    open(owner) {
      if (closed) throw new Error('worker pool is closed');
      owners.add(owner);
      lanes.forEach((lane, k) => {
        if (lane?.running) send(lane, owner);
        else if (!broken) startLane(k);
      });
      signal();
    },
    /** Tells the lanes an open block has new items. */
    posted() {
      lanes.forEach((lane, k) => { if (!lane?.running && owners.size && !broken && !closed) startLane(k); });
      signal();
    },
    /** @param {BlockOwner} owner  its block is done (closed) */
    release(owner) { owners.delete(owner); },
    /**
     * Stops lane `k`'s worker at once (piscina replaces it); its death is
     * reported to the blocks' owners with `why` as stoppedFor.
     * @param {number} k
     * @param {unknown} why
     */
    stop(k, why) {
      const lane = lanes[k];
      if (!lane?.running || lane.stoppedFor !== undefined) return;
      lane.stoppedFor = why;
      lane.ac.abort(why instanceof Error ? why : new Error(String(why)));
    },
    async close() {
      if (closed) return;
      closed = true;
      clearTimeout(startClock);
      // an evaluation still waiting on the pool ends with this, not never
      breakWith(new EngineError('the worker pool was closed while evaluating', { path: 'workers' }));
      Atomics.store(words, STOP, 1);
      signal();
      // Lanes that are waiting return at once; one that is mid-evaluation is
      // not waited for: destroy() stops its thread.
      const returned = Promise.allSettled(lanes.map((l) => l?.task));
      await Promise.race([returned, new Promise((r) => setTimeout(r, 200).unref())]);
      await piscina.destroy();
    },
  };
}
