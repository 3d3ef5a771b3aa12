// `skelevo worker`: takes evaluation jobs from the queue and evaluates them on
// this machine, always on its own worker-thread pool (never on its event
// loop, which must stay free to renew the jobs' locks in Redis). A run names
// its engine by adapter name; the worker loads it only if it is built in or
// one the operator listed (`engines`), so nothing written into Redis can make
// it run code. Everything else a run's settings and jobs hold is checked
// against a queue worker's limits (run-settings.js). It refuses a run made by
// another skelevo or engine version.
import { Worker, UnrecoverableError } from 'bullmq';
import { connect, checkReachable } from './connection.js';
import { redactUrl } from './redact.js';
import { QUEUE_NAME, specKey, INCOMPATIBLE, SETTINGS_GONE } from './protocol.js';
import { workerEngines, describeEngines } from './worker-engines.js';
import { createRunCache } from './run-cache.js';
import { layoutFor } from '../evaluation/result-packing.js';
import { loadEngine } from '../engines/engine-loader.js';
import { refuseUnknown } from '../../support/options.js';
import { sameEngine, describeEngine } from '../../simulation/engine-identity.js';
import { SkelevoError } from '../../support/errors.js';
import { createPoolEvaluator, POOL_DEFAULTS } from '../evaluation/pool-evaluator.js';
import { checkRunSettings, checkJobChromosomes, QUEUE_LIMITS } from './run-settings.js';
import { timeoutProblem } from '../../support/limit-checks.js';
import { createWorkerPool } from '../evaluation/worker-pool.js';
import { workerName } from './job-size.js';
import { VERSION } from '../../support/version.js';
import { brief } from '../../support/brief.js';
import { pow } from '../../math/index.js';
import { QUEUE_WORKER_DEFAULTS } from './defaults.js';

/** Runs kept set up (engine and threads) after their last job, for runs that take turns. */
const KEEP_RUNS = 4;

/** @param {unknown} text */
const oneLine = (text) => String(text).replace(/\s+/g, ' ').slice(0, 200);

/** ms before the second attempt to reach Redis, and the most between two (the wait doubles). */
export const REDIS_RETRY = Object.freeze({ first: 1000, max: 60_000 });

/**
 * Waits until Redis answers: a worker may start before its Redis does. It
 * says once that Redis cannot be reached, then one line per attempt, at
 * doubling intervals; left to ioredis, every connection logged each of its
 * retries, two lines every 1.2 s for ever.
 * @param {string} url
 * @param {(line: string) => void} log
 * @param {{ first: number, max: number }} retry  ms
 */
async function waitForRedis(url, log, { first, max }) {
  for (let attempt = 1; ; attempt++) {
    try {
      await checkReachable(url);
      if (attempt > 1) log(`reached Redis at ${redactUrl(url)} on attempt ${attempt}`);
      return;
    } catch (e) {
      if (e instanceof SkelevoError) throw e; // a malformed URL does not get better with time
      const wait = Math.min(max, first * pow(2, attempt - 1));
      const why = String(/** @type {{ message?: unknown }} */ (e).message).split('\n')[0];
      log(attempt === 1
        ? `cannot reach Redis at ${redactUrl(url)} (${why}): trying again in ${wait / 1000} s, then at growing intervals (Ctrl-C stops)`
        : `attempt ${attempt}: still cannot reach Redis (${why}); next attempt in ${wait / 1000} s`);
      await new Promise((resolve) => setTimeout(resolve, wait));
    }
  }
}

/**
 * @param {object} options
 * @param {string} options.url
 * @param {string[]} [options.engines]   adapter module paths this worker may load besides the
 *   built-in ones; relative paths are resolved against the current directory at start
 * @param {number} [options.concurrency]  jobs taken at once (twice the threads: QUEUE_WORKER_DEFAULTS)
 * @param {number} [options.threads]      worker threads per run on this machine (one per core)
 * @param {number} [options.lockDuration] ms; a job whose worker stops renewing its lock this long is stalled and re-run
 * @param {number} [options.evaluationTimeout] ms one evaluation may take before it is stopped and counts as failed
 *   (POOL_DEFAULTS'); close() waits at most this long for the jobs under way
 * @param {(line: string) => void} [options.log]
 * @param {{ first: number, max: number }} [options.retry]  ms between attempts to reach Redis at start (REDIS_RETRY)
 */
export async function startQueueWorker(options) {
  refuseUnknown(options, ['url', 'engines', 'concurrency', 'threads', 'lockDuration', 'evaluationTimeout', 'log', 'retry']);
  const {
    url, engines: allowed = [], threads = QUEUE_WORKER_DEFAULTS.threads(), concurrency = QUEUE_WORKER_DEFAULTS.concurrency(threads),
    lockDuration = QUEUE_WORKER_DEFAULTS.lockDuration, evaluationTimeout = POOL_DEFAULTS.evaluationTimeout, log = () => {}, retry = REDIS_RETRY,
  } = options;
  for (const [k, v] of /** @type {[string, number][]} */ ([['lockDuration', lockDuration], ['evaluationTimeout', evaluationTimeout]])) {
    const problem = timeoutProblem(v);
    if (problem) throw new SkelevoError(`${problem}, found ${brief(v)}`, { path: k });
  }
  // before connecting: a bad --engine is the operator's to fix, at once
  const engines = await workerEngines(allowed);
  await waitForRedis(url, log, retry);
  const redis = connect(url);
  // One set of threads per engine, shared by every run on it: a new run
  // costs no thread start-up (each thread loads its engine once), and the
  // runs this worker keeps set up do not each hold threads of their own.
  /** @type {Map<string, ReturnType<typeof createWorkerPool>>} */
  const pools = new Map();
  /** @param {Awaited<ReturnType<typeof loadEngine>>} engine  loaded by name, so it has a specifier */
  const poolFor = (engine) => {
    let pool = pools.get(/** @type {string} */ (engine.specifier));
    if (!pool || pool.broken) {
      // a broken pool (its threads cannot start the engine) is replaced, so that the next run tries afresh
      pool?.close().catch(() => {});
      pool = createWorkerPool({ engine, workers: threads });
      pools.set(/** @type {string} */ (engine.specifier), pool);
    }
    return pool;
  };

  /** @param {string} runId */
  async function setUp(runId) {
    const text = await redis.get(specKey(runId));
    if (!text) throw new UnrecoverableError(`${SETTINGS_GONE} run ${runId} has no settings in Redis`);
    if (text.length > QUEUE_LIMITS.documentBytes) throw new UnrecoverableError(`${INCOMPATIBLE} the run's settings in Redis are larger than ${QUEUE_LIMITS.documentBytes} bytes (a queue worker's limit)`);
    let spec;
    try {
      spec = JSON.parse(text);
    } catch {
      throw new UnrecoverableError(`${INCOMPATIBLE} the run's settings in Redis are not JSON`);
    }
    if (spec?.skelevo !== VERSION) throw new UnrecoverableError(`${INCOMPATIBLE} the run was made by skelevo ${oneLine(spec?.skelevo)}, this worker is ${VERSION}`);
    const adapter = spec.engine?.adapter;
    // Only the name is looked up: a path or URL in the settings is never imported.
    const specifier = typeof adapter === 'string' ? engines.get(adapter) : undefined;
    if (!specifier) {
      throw new UnrecoverableError(`${INCOMPATIBLE} the run uses engine "${oneLine(adapter)}", which this worker does not have `
        + `(it has ${[...engines.keys()].join(', ')}; start it with --engine PATH to add an adapter)`);
    }
    const engine = await loadEngine(specifier);
    if (!sameEngine(engine, spec.engine)) {
      throw new UnrecoverableError(`${INCOMPATIBLE} the run uses engine ${oneLine(describeEngine(spec.engine))}, this worker loaded ${describeEngine(engine)}`);
    }
    let run;
    try {
      run = checkRunSettings(spec);
    } catch (e) {
      if (e instanceof SkelevoError) throw new UnrecoverableError(`${INCOMPATIBLE} the run's settings in Redis: ${oneLine(e)}`);
      throw e;
    }
    const { model, simulation } = run;
    // on the pool's threads whatever --threads says, so that this event loop renews the jobs' locks
    const evaluator = createPoolEvaluator({ model, simulation, pool: poolFor(engine), evaluationTimeout });
    log(`run ${runId}: ${model.name} on ${engine.name} ${engine.version}`);
    // results go back packed, in the layout the run's settings imply
    const layout = layoutFor(simulation);
    return {
      /** @param {unknown} chromosomes  a job's, as Redis gave them */
      evaluate: (chromosomes) => {
        try {
          checkJobChromosomes(chromosomes, run);
        } catch (e) {
          if (e instanceof SkelevoError) throw new UnrecoverableError(`${INCOMPATIBLE} a job of the run: ${oneLine(e)}`);
          throw e;
        }
        return evaluator.evaluate(/** @type {number[][]} */ (chromosomes)); // checked just above
      },
      close: () => evaluator.close(),
      layout,
    };
  }

  const runs = createRunCache({ keep: KEEP_RUNS, open: setUp, onClose: (runId) => log(`run ${runId}: closed`) });

  const workerConnection = connect(url);
  /** the jobs under way, for close() to wait on */
  const active = new Set();
  const worker = new Worker(QUEUE_NAME, async (job) => {
    const done = runs.use(job.data.runId, async (run) => {
      const results = await run.evaluate(job.data.chromosomes);
      const out = new Array(results.length * run.layout.width);
      results.forEach((r, i) => run.layout.pack(r, out, i * run.layout.width));
      return out;
    });
    active.add(done);
    try {
      return await done;
    } finally {
      active.delete(done);
    }
  }, {
    connection: workerConnection, concurrency, lockDuration, stalledInterval: Math.max(500, Math.floor(lockDuration / 2)),
    // how coordinators with jobSize 'auto' know how many threads are here
    name: workerName(threads),
  });
  worker.on('error', (e) => log(`queue error: ${e.message}`));
  worker.on('failed', (job, e) => log(`job ${job?.name} failed: ${e.message}`));
  await worker.waitUntilReady();
  log(`worker ready on ${redactUrl(url)}, ${concurrency} job(s) at a time, ${threads} thread(s), engines ${describeEngines(engines)}`);

  return {
    worker,
    /** what it runs with, its defaults applied */
    settings: Object.freeze({ concurrency, threads, lockDuration, evaluationTimeout }),
    /**
     * Finishes the jobs under way, waiting at most one evaluation's time
     * limit; then stops them (their locks lapse, and other workers run them).
     */
    async close() {
      await worker.pause(true); // no new job
      let timer;
      const late = await Promise.race([
        Promise.allSettled([...active]).then(() => false),
        new Promise((resolve) => { timer = setTimeout(() => resolve(true), evaluationTimeout); }),
      ]);
      clearTimeout(timer);
      if (late) {
        log(`stopping the jobs still under way after ${evaluationTimeout} ms (other workers will run them)`);
        // BullMQ stops first, without waiting for them or renewing their locks,
        // so that no job is marked failed for being cut short: its lock lapses,
        // and another worker runs it. Then the threads stop, ending the evaluations.
        await worker.close(true).catch(() => {});
        workerConnection.disconnect();
        redis.disconnect();
        await Promise.all([...pools.values()].map((p) => p.close()));
        await runs.close().catch(() => {});
        return;
      }
      await worker.close();
      await runs.close();
      await Promise.all([...pools.values()].map((p) => p.close()));
      workerConnection.disconnect();
      redis.disconnect();
    },
  };
}
