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
import { layoutFor } from '../result-packing.js';
import { failedTerms } from '../../fitness/index.js';
import { EngineError, ConfigError } from '../../errors.js';
import { VERSION } from '../../version.js';

export { QUEUE_DEFAULTS };

// Smallest sensible values; a TTL under 100 ms would be renewed every few ms.
const MIN = { jobSize: 1, attempts: 1, backoff: 0, generationTimeout: 1, settingsTtl: 100 };

function checkTuning(tuning) {
  const o = { ...QUEUE_DEFAULTS };
  for (const [k, v] of Object.entries(tuning ?? {})) {
    if (v === undefined) continue;
    if (!Object.hasOwn(MIN, k)) throw new ConfigError(`unknown queue setting (known: ${Object.keys(MIN).join(', ')})`, { path: `queueTuning.${k}` });
    if (!Number.isSafeInteger(v) || v < MIN[k]) throw new ConfigError(`expected an integer >= ${MIN[k]}, found ${JSON.stringify(v)}`, { path: `queueTuning.${k}` });
    o[k] = v;
  }
  return o;
}

/**
 * @param {object} options
 * @param {string} options.url  redis://… or rediss://…
 * @param {import('../../physics-adapter.js').Engine & { adapter?: string }} options.engine
 *   workers load the engine themselves, by its adapter's name (a built-in, or one
 *   they were started with `--engine`)
 * @param {import('../../skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation
 * @param {Partial<typeof QUEUE_DEFAULTS>} [options.tuning]
 * @param {string} [options.skelevoVersion]  for tests of the compatibility check
 */
export async function createQueueEvaluator({ url, engine, model, simulation, tuning = {}, skelevoVersion = VERSION }) {
  const o = checkTuning(tuning);
  try {
    await checkReachable(url);
  } catch (e) {
    if (e instanceof ConfigError) throw e;
    throw new EngineError(`cannot reach Redis at ${redactUrl(url)}: ${String(e.message).split('\n')[0]}`, { path: 'queue' });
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
  const failed = (error) => ({
    fitness: failedTerms(simulation),
    steps: 0, goalReached: false, headTouched: false, failed: error,
  });
  let generation = 0;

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
      // One listener per generation, removed when it ends: a run's signal
      // outlives thousands of generations.
      let onAbort;
      const abort = new Promise((_, reject) => {
        onAbort = () => reject(signal.reason ?? new Error('aborted'));
        signal?.addEventListener('abort', onAbort, { once: true });
      });
      abort.catch(() => {});
      const gen = generation;
      generation += 1;
      let serial = 0;
      // One job per batch; a batch that fails every attempt is split into
      // single-individual jobs, so one bad individual never fails the others.
      async function run(batches) {
        const jobs = await queue.addBulk(batches.map((indices) => ({
          name: `${runId}:${gen}:${serial++}`,
          data: { runId, chromosomes: indices.map((i) => chromosomes[i]) },
          opts: {
            attempts: o.attempts, backoff: { type: 'exponential', delay: o.backoff },
            // kept until read (removed below): a job removed on completion
            // could finish before we start waiting for it
            removeOnComplete: { age: 3600 }, removeOnFail: { age: 3600 },
          },
        })));
        await Promise.all(jobs.map(async (job, b) => {
          const indices = batches[b];
          let out;
          try {
            out = await Promise.race([job.waitUntilFinished(events, o.generationTimeout), abort]);
          } catch (e) {
            if (signal?.aborted) throw e;
            const why = String(e?.message ?? e);
            if (why.startsWith(INCOMPATIBLE)) throw new EngineError(`a queue worker refused the run: ${why}`, { path: 'queue' });
            if (why.startsWith(SETTINGS_GONE)) {
              throw new EngineError(`a queue worker found no settings for this run in Redis: they expired (${o.settingsTtl} ms unless renewed) or Redis lost them`, { path: 'queue' });
            }
            if (indices.length > 1) return run(indices.map((i) => [i]));
            results[indices[0]] = failed(`queue-error: ${why.split('\n')[0]}`.slice(0, 300));
            return;
          } finally {
            await job.remove().catch(() => {});
          }
          indices.forEach((i, k) => { results[i] = layout.unpack(out, k * layout.width); });
        }));
      }
      const batches = [];
      for (let i = 0; i < chromosomes.length; i += o.jobSize) batches.push(chromosomes.slice(i, i + o.jobSize).map((_, k) => i + k));
      try {
        await run(batches);
      } finally {
        signal?.removeEventListener('abort', onAbort);
      }
      return results;
    },
    async close() {
      // a finished run leaves nothing behind: its spec, and any job of it still queued
      clearInterval(renewal);
      await storing; // a renewal under way would write the settings back after the delete
      await connection.del(specKey(runId)).catch(() => {});
      await events.close();
      await queue.close();
      eventsConnection.disconnect();
      connection.disconnect();
    },
  };
}
