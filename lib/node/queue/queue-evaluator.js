// The distributed evaluator: the same `evaluate(chromosomes) → results` seam
// as inline and worker-pool, on a BullMQ queue in Redis. Each generation's
// individuals become batched jobs; any number of `skelevo worker` processes
// on any machines take them. The run's skeleton and settings are stored once
// per run in Redis (and kept alive while the run is); jobs carry only
// chromosomes and the run's id. Results are
// placed by index, so they are identical to an inline run's.
//
// Faults use BullMQ's own mechanisms: a worker that dies mid-job leaves a
// stalled job that BullMQ hands to another worker; a job that throws is
// retried (attempts, exponential backoff); one that fails every attempt marks
// its individuals failed, as the local pool does.
import { Queue, QueueEvents } from 'bullmq';
import { randomUUID } from 'node:crypto';
import { connect, checkReachable } from './connection.js';
import { redactUrl } from './redact.js';
import { QUEUE_NAME, specKey, INCOMPATIBLE, SETTINGS_GONE } from './protocol.js';
import { QUEUE_DEFAULTS } from './defaults.js';
import { jobSizeFor, connectedThreads } from './job-size.js';
import { layoutFor } from '../evaluation/result-packing.js';
import { failedTerms } from '../../fitness/index.js';
import { EngineError, ConfigError } from '../../support/errors.js';
import { VERSION } from '../../support/version.js';
import { brief } from '../../support/brief.js';

export { QUEUE_DEFAULTS };

/** 90 s, 3 min: how long a wait was, as a notice says it. */
/** @param {number} ms */
const seconds = (ms) => (ms < 120_000 ? `${+(ms / 1000).toFixed(1)} s` : `${+(ms / 60_000).toFixed(1)} min`);

// Smallest sensible values; a TTL under 100 ms would be renewed every few ms.
const MIN = { jobSize: 1, attempts: 1, backoff: 0, generationTimeout: 1, settingsTtl: 100, noWorkerNotice: 1 };

/**
 * @param {Record<string, unknown> | undefined} tuning  as the caller gave it
 * @returns {import('./defaults.js').QueueTuning}
 */
function checkTuning(tuning) {
  /** @type {import('./defaults.js').QueueTuning} */
  const o = { ...QUEUE_DEFAULTS };
  // by name: each value is checked before it is kept
  const set = /** @type {Record<string, unknown>} */ (o);
  for (const [k, v] of Object.entries(tuning ?? {})) {
    if (v === undefined) continue;
    if (!Object.hasOwn(MIN, k)) throw new ConfigError(`unknown queue setting (known: ${Object.keys(MIN).join(', ')})`, { path: `queueTuning.${k}` });
    if (k === 'jobSize' && v === 'auto') { o[k] = v; continue; }
    const min = MIN[/** @type {keyof typeof MIN} */ (k)]; // (an own key of MIN, checked above)
    if (!Number.isSafeInteger(v) || /** @type {number} */ (v) < min) {
      throw new ConfigError(`expected an integer >= ${min}${k === 'jobSize' ? ' or "auto"' : ''}, found ${brief(v)}`, { path: `queueTuning.${k}` });
    }
    set[k] = v;
  }
  return o;
}

/**
 * @param {object} options
 * @param {string} options.url  redis://… or rediss://…
 * @param {import('../../simulation/physics-adapter.js').Engine & { adapter?: string }} options.engine
 *   workers load the engine themselves, by its adapter's name (a built-in, or one
 *   they were started with `--engine`)
 * @param {import('../../creature/skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation
 * @param {Partial<typeof QUEUE_DEFAULTS>} [options.tuning]
 * @param {(message: string) => void} [options.onNotice]  told when a generation's jobs wait with no worker
 *   to take them (after tuning.noWorkerNotice, then at doubling intervals)
 * @param {string} [options.skelevoVersion]  for tests of the compatibility check
 */
export async function createQueueEvaluator({ url, engine, model, simulation, tuning = {}, onNotice = () => {}, skelevoVersion = VERSION }) {
  const o = checkTuning(tuning);
  try {
    await checkReachable(url);
  } catch (e) {
    if (e instanceof ConfigError) throw e;
    throw new EngineError(`cannot reach Redis at ${redactUrl(url)}: ${String(/** @type {{ message?: unknown }} */ (e).message).split('\n')[0]}`, { path: 'queue' });
  }
  const connection = connect(url);
  const runId = randomUUID();
  const queue = new Queue(QUEUE_NAME, { connection });
  // BullMQ does not close connections it is given: we do, in close().
  const eventsConnection = connect(url);
  const events = new QueueEvents(QUEUE_NAME, { connection: eventsConnection });
  await events.waitUntilReady();
  // every job in flight waits on these emitters: one listener each
  queue.setMaxListeners(0);
  events.setMaxListeners(0);
  // Stored once per run, with a short life that this coordinator keeps
  // renewing: a dead coordinator's settings soon expire, a live one's never do.
  // Each renewal writes the whole settings, so a Redis that restarted empty
  // has them again.
  const settings = JSON.stringify({
    skelevo: skelevoVersion,
    engine: { adapter: engine.adapter ?? engine.name, name: engine.name, version: engine.version, build: engine.build ?? null },
    skeleton: model.document,
    simulation,
  });
  let storing = Promise.resolve();
  const store = () => {
    storing = connection.set(specKey(runId), settings, 'PX', o.settingsTtl).then(() => {}, () => {});
    return storing;
  };
  await connection.set(specKey(runId), settings, 'PX', o.settingsTtl);
  const renewal = setInterval(store, Math.max(1, Math.floor(o.settingsTtl / 3)));
  renewal.unref(); // never what keeps a process alive
  const layout = layoutFor(simulation);
  /** @param {string} error */
  const failed = (error) => ({
    fitness: failedTerms(/** @type {import('../../simulation/simulate.js').SimulationOptions} */ (simulation)),
    steps: 0, goalReached: false, headTouched: false, failed: error,
  });
  let generation = 0;
  // the workers' threads, looked up at most every few seconds (CLIENT LIST)
  let threadsSeen = { at: -Infinity, threads: 0 };
  const threadsNow = async () => {
    if (performance.now() - threadsSeen.at > 5000) {
      const workers = await queue.getWorkers().catch(() => []);
      threadsSeen = { at: performance.now(), threads: connectedThreads(workers) };
    }
    return threadsSeen.threads;
  };

  // One listener for all of this run's jobs, not one per job: a job's end
  // arrives as a 'completed' or 'failed' event that carries its result or
  // reason, found here by job id. The ids are chosen before the jobs are
  // added, and the handlers registered first, so that no end can come before
  // its handler; so the coordinator makes no call per job to Redis (no
  // isFinished check, no removal: jobs remove themselves when they end).
  /** @type {Map<string, { done: (out: number[]) => void, fail: (why: string) => void }>} */
  const pending = new Map();
  /** @param {{ jobId: string, returnvalue: unknown }} event */
  const onCompleted = ({ jobId, returnvalue }) => {
    const p = pending.get(jobId);
    if (!p) return;
    pending.delete(jobId);
    p.done(/** @type {number[]} */ (returnvalue)); // QueueEvents has parsed it
  };
  /** @param {{ jobId: string, failedReason?: string }} event */
  const onFailed = ({ jobId, failedReason }) => {
    const p = pending.get(jobId);
    if (!p) return;
    pending.delete(jobId);
    p.fail(String(failedReason ?? 'failed'));
  };
  events.on('completed', onCompleted);
  events.on('failed', onFailed);

  /**
   * Tells the user when a generation's jobs wait with no worker connected:
   * after noWorkerNotice, then after twice as long each time (1, 3, 7, 15
   * minutes by default), for as long as the generation waits.
   * @param {number} gen
   */
  function watchForWorkers(gen) {
    /** @type {NodeJS.Timeout | undefined} */
    let timer;
    let waited = 0;
    /** @param {number} interval */
    const schedule = (interval) => {
      timer = setTimeout(async () => {
        waited += interval;
        const connected = await queue.getWorkers().then((w) => w.length, () => null);
        if (connected === 0) {
          onNotice(`no queue worker is connected to ${redactUrl(url)}: generation ${gen}'s jobs have waited ${seconds(waited)} for one `
            + `(start one with \`skelevo worker --queue URL\`)`);
        }
        schedule(interval * 2);
      }, interval);
      timer.unref();
    };
    schedule(o.noWorkerNotice);
    return { stop: () => clearTimeout(timer) };
  }

  return {
    runId,
    /**
     * @param {number[][]} chromosomes
     * @param {{ signal?: AbortSignal }} [options]
     */
    async evaluate(chromosomes, { signal } = {}) {
      if (signal?.aborted) throw signal.reason ?? new Error('aborted');
      await store();
      const results = new Array(chromosomes.length);
      const gen = generation;
      generation += 1;
      let serial = 0;
      const ids = new Set();
      // The generation's limit and its abort: one timer and one listener,
      // removed when it ends (a run's signal outlives thousands of generations).
      /** @type {(reason: unknown) => void} */
      let stop;
      const stopped = new Promise((_, reject) => { stop = reject; });
      stopped.catch(() => {});
      const timer = setTimeout(() => stop(new EngineError(`generation ${gen}'s jobs did not all finish within ${o.generationTimeout} ms (queueTuning.generationTimeout): are queue workers running?`, { path: 'queue' })), o.generationTimeout);
      const watch = watchForWorkers(gen);
      const onAbort = () => stop(/** @type {AbortSignal} */ (signal).reason ?? new Error('aborted')); // only ever signal's listener
      signal?.addEventListener('abort', onAbort, { once: true });
      // One job per batch; a batch that fails every attempt is split into
      // single-individual jobs, so one bad individual never fails the others.
      /** @param {number[][]} batches  individuals' indices, a job each */
      async function run(batches) {
        const jobs = batches.map((indices) => {
          // BullMQ refuses ':' in custom ids
          const jobId = `${runId}-${gen}-${serial++}`;
          ids.add(jobId);
          const end = /** @type {Promise<number[]>} */ (new Promise((done, fail) => pending.set(jobId, { done, fail: (why) => fail(new Error(why)) })));
          return { jobId, indices, end };
        });
        await queue.addBulk(jobs.map(({ jobId, indices }) => ({
          name: jobId,
          data: { runId, chromosomes: indices.map((i) => chromosomes[i]) },
          opts: { jobId, attempts: o.attempts, backoff: { type: 'exponential', delay: o.backoff }, removeOnComplete: true, removeOnFail: true },
        })));
        await Promise.all(jobs.map(async ({ jobId, indices, end }) => {
          let out;
          try {
            out = await Promise.race([end, stopped]);
          } catch (e) {
            // still pending: the generation stopped (an abort, its time limit), not the job
            if (pending.has(jobId)) throw e;
            const why = String(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e);
            if (why.startsWith(INCOMPATIBLE)) throw new EngineError(`a queue worker refused the run: ${why}`, { path: 'queue' });
            if (why.startsWith(SETTINGS_GONE)) {
              throw new EngineError(`a queue worker found no settings for this run in Redis: they expired (${o.settingsTtl} ms unless renewed) or Redis lost them`, { path: 'queue' });
            }
            if (indices.length > 1) return run(indices.map((i) => [i]));
            results[indices[0]] = failed(`queue-error: ${why.split('\n')[0]}`.slice(0, 300));
            return;
          }
          ids.delete(jobId);
          indices.forEach((i, k) => { results[i] = layout.unpack(out, k * layout.width); });
        }));
      }
      const size = o.jobSize === 'auto' ? jobSizeFor(chromosomes.length, await threadsNow()) : o.jobSize;
      const batches = [];
      for (let i = 0; i < chromosomes.length; i += size) batches.push(chromosomes.slice(i, i + size).map((_, k) => i + k));
      try {
        await run(batches);
      } finally {
        clearTimeout(timer);
        watch.stop();
        signal?.removeEventListener('abort', onAbort);
        // A generation that ends early (an abort, a refusal, its time limit)
        // leaves no job of it behind: those not yet taken are removed (one
        // under way cannot be, and removes itself when it ends).
        for (const jobId of ids) {
          if (!pending.delete(jobId)) continue;
          await queue.remove(jobId).catch(() => {});
        }
      }
      return results;
    },
    async close() {
      // a finished run leaves nothing behind: its spec, and any job of it still queued
      clearInterval(renewal);
      events.off('completed', onCompleted);
      events.off('failed', onFailed);
      await storing; // a renewal under way would write the settings back after the delete
      await connection.del(specKey(runId)).catch(() => {});
      await events.close();
      await queue.close();
      eventsConnection.disconnect();
      connection.disconnect();
    },
  };
}
