// `skelevo worker`: takes evaluation jobs from the queue and evaluates them on
// this machine (on its own worker-thread pool), with the engine each run
// names. It refuses a run made by another skelevo or engine version.
import { Worker, UnrecoverableError } from 'bullmq';
import { availableParallelism } from 'node:os';
import { connect, QUEUE_NAME, specKey, redactUrl } from './connection.js';
import { INCOMPATIBLE } from './queue-evaluator.js';
import { packResult, RESULT_WIDTH } from '../result-packing.js';
import { loadEngine } from '../engine-loader.js';
import { validateSkeleton } from '../../skeleton.js';
import { createInlineEvaluator } from '../../evaluator.js';
import { createPoolEvaluator } from '../pool-evaluator.js';
import { VERSION } from '../../version.js';

/**
 * @param {object} options
 * @param {string} options.url
 * @param {number} [options.concurrency]  jobs taken at once (1)
 * @param {number} [options.threads]      worker threads per run on this machine (availableParallelism)
 * @param {number} [options.lockDuration] ms; a job whose worker stops renewing its lock this long is stalled and re-run
 * @param {(line: string) => void} [options.log]
 */
export async function startQueueWorker({ url, concurrency = 1, threads = availableParallelism(), lockDuration = 30_000, log = () => {} }) {
  const redis = connect(url);
  const runs = new Map(); // runId → Promise<{ evaluator, model }>
  const order = [];
  const KEEP = 4;

  async function setUp(runId) {
    const text = await redis.get(specKey(runId));
    if (!text) throw new UnrecoverableError(`run ${runId} has finished or its settings expired`);
    const spec = JSON.parse(text);
    if (spec.skelevo !== VERSION) throw new UnrecoverableError(`${INCOMPATIBLE} the run was made by skelevo ${spec.skelevo}, this worker is ${VERSION}`);
    const engine = await loadEngine(spec.engine.spec);
    for (const k of ['name', 'version', 'build']) {
      if ((engine[k] ?? null) !== spec.engine[k]) {
        throw new UnrecoverableError(`${INCOMPATIBLE} the run uses engine ${k} "${spec.engine[k]}", this worker loaded "${engine[k]}"`);
      }
    }
    const model = validateSkeleton(spec.skeleton);
    const evaluator = threads > 1
      ? createPoolEvaluator({ engine, model, simulation: spec.simulation, workers: threads })
      : createInlineEvaluator(engine, model, spec.simulation);
    log(`run ${runId}: ${model.name} on ${engine.name} ${engine.version}`);
    return { evaluator, model };
  }

  function runFor(runId) {
    if (!runs.has(runId)) {
      const p = setUp(runId);
      p.catch(() => runs.delete(runId));
      runs.set(runId, p);
      order.push(runId);
      // keep the pools of the last few runs only
      while (order.length > KEEP) {
        const old = order.shift();
        runs.get(old)?.then((r) => r.evaluator.close()).catch(() => {});
        runs.delete(old);
      }
    }
    return runs.get(runId);
  }

  const workerConnection = connect(url);
  const worker = new Worker(QUEUE_NAME, async (job) => {
    const { evaluator } = await runFor(job.data.runId);
    const results = await evaluator.evaluate(job.data.chromosomes);
    const out = new Array(results.length * RESULT_WIDTH);
    results.forEach((r, i) => packResult(r, out, i * RESULT_WIDTH));
    return out;
  }, { connection: workerConnection, concurrency, lockDuration, stalledInterval: Math.max(500, Math.floor(lockDuration / 2)) });
  worker.on('error', (e) => log(`queue error: ${e.message}`));
  worker.on('failed', (job, e) => log(`job ${job?.name} failed: ${e.message}`));
  await worker.waitUntilReady();
  log(`worker ready on ${redactUrl(url)}, ${concurrency} job(s) at a time, ${threads} thread(s)`);

  return {
    worker,
    /** Finishes the jobs under way (or hands them back), then stops. */
    async close() {
      await worker.close();
      for (const p of runs.values()) await p.then((r) => r.evaluator.close()).catch(() => {});
      workerConnection.disconnect();
      redis.disconnect();
    },
  };
}
