// The distributed evaluator: the same `evaluate(chromosomes) → results` seam
// as inline and worker-pool, on a BullMQ queue in Redis. Each generation's
// individuals become batched jobs; any number of `skelevo worker` processes
// on any machines take them. The run's skeleton and settings are stored once
// per run in Redis; jobs carry only chromosomes and the run's id. Results are
// placed by index, so they are identical to an inline run's.
//
// Faults use BullMQ's own mechanisms: a worker that dies mid-job leaves a
// stalled job that BullMQ hands to another worker; a job that throws is
// retried (attempts, exponential backoff); one that fails every attempt marks
// its individuals failed, as the local pool does.
import { Queue, QueueEvents } from 'bullmq';
import { randomUUID } from 'node:crypto';
import { connect, checkReachable, QUEUE_NAME, specKey, redactUrl } from './connection.js';
import { unpackResult, RESULT_WIDTH } from '../result-packing.js';
import { failedFitness } from '../../fitness.js';
import { EngineError, ConfigError } from '../../errors.js';
import { VERSION } from '../../version.js';

export const QUEUE_DEFAULTS = Object.freeze({
  /** individuals per job */
  jobSize: 5,
  /** tries of a job before its individuals are marked failed */
  attempts: 3,
  /** ms before the first retry (doubling after) */
  backoff: 200,
  /** ms a generation may wait for its jobs before the run fails */
  generationTimeout: 30 * 60_000,
});

/** Prefix of an error a worker raises for a job it must not run. */
export const INCOMPATIBLE = 'incompatible:';

/**
 * @param {object} options
 * @param {string} options.url  redis://… or rediss://…
 * @param {import('../../physics-adapter.js').Engine & { specifier?: string }} options.engine
 * @param {string} options.engineSpec  the name or path the workers load the engine by
 * @param {import('../../skeleton.js').SkeletonModel} options.model
 * @param {object} options.simulation
 * @param {Partial<typeof QUEUE_DEFAULTS>} [options.tuning]
 * @param {string} [options.skelevoVersion]  for tests of the compatibility check
 */
export async function createQueueEvaluator({ url, engine, engineSpec, model, simulation, tuning = {}, skelevoVersion = VERSION }) {
  const o = { ...QUEUE_DEFAULTS, ...tuning };
  if (!engineSpec) throw new ConfigError('give the engine by name or path: queue workers load it themselves', { path: 'engine' });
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
  // Stored once per run; expires by itself if this coordinator dies.
  await connection.set(specKey(runId), JSON.stringify({
    skelevo: skelevoVersion,
    engine: { spec: engineSpec, name: engine.name, version: engine.version, build: engine.build ?? null },
    skeleton: model.document,
    simulation,
  }), 'EX', 7 * 24 * 3600);
  const failed = (error) => ({
    fitness: failedFitness(simulation.maxSteps, simulation.fitnessWeights),
    steps: 0, goalReached: false, headTouched: false, failed: error,
  });
  let generation = 0;

  return {
    runId,
    async evaluate(chromosomes, { signal } = {}) {
      const results = new Array(chromosomes.length);
      const abort = new Promise((_, reject) => signal?.addEventListener('abort', () => reject(signal.reason ?? new Error('aborted')), { once: true }));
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
            if (indices.length > 1) return run(indices.map((i) => [i]));
            results[indices[0]] = failed(`queue-error: ${why.split('\n')[0]}`.slice(0, 300));
            return;
          } finally {
            await job.remove().catch(() => {});
          }
          indices.forEach((i, k) => { results[i] = unpackResult(out, k * RESULT_WIDTH); });
        }));
      }
      const batches = [];
      for (let i = 0; i < chromosomes.length; i += o.jobSize) batches.push(chromosomes.slice(i, i + o.jobSize).map((_, k) => i + k));
      await run(batches);
      return results;
    },
    async close() {
      // a finished run leaves nothing behind: its spec, and any job of it still queued
      await connection.del(specKey(runId)).catch(() => {});
      await events.close();
      await queue.close();
      eventsConnection.disconnect();
      connection.disconnect();
    },
  };
}
