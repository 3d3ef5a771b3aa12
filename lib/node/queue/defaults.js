import { availableParallelism } from 'node:os';

// The queue's tuning, on its own so that `import 'skelevo'` can export it
// without loading BullMQ and ioredis.

/**
 * @typedef {object} QueueTuning  a run's queue settings: QUEUE_DEFAULTS with the run's own
 * @property {number | 'auto'} jobSize
 * @property {number} attempts
 * @property {number} backoff
 * @property {number} generationTimeout
 * @property {number} settingsTtl
 * @property {number} noWorkerNotice
 */
export const QUEUE_DEFAULTS = Object.freeze({
  /**
   * individuals per job: a number, or 'auto' (see job-size.js): two jobs per
   * worker thread connected, so that every thread has work and a faster
   * machine takes more of it
   */
  jobSize: /** @type {number | 'auto'} */ ('auto'),
  /** tries of a job before its individuals are marked failed */
  attempts: 3,
  /** ms before the first retry (doubling after) */
  backoff: 200,
  /** ms a generation may wait for its jobs before the run fails */
  generationTimeout: 30 * 60_000,
  /**
   * ms the run's settings live in Redis unless the coordinator renews them
   * (it does every third of this while it runs): a dead coordinator's
   * settings go away soon, a live one's never do
   */
  settingsTtl: 10 * 60_000,
  /**
   * ms a generation's jobs may wait with no worker connected before the run
   * says so (onNotice); then again after twice as long each time
   */
  noWorkerNotice: 60_000,
});

/**
 * A queue worker's (`skelevo worker`'s) defaults, the CLI's as the
 * library's: one thread per core, twice as many jobs taken at once as
 * threads (so that no thread idles at the end of a job), and a job's lock
 * held 30 s without renewal before the job is re-run elsewhere.
 */
export const QUEUE_WORKER_DEFAULTS = Object.freeze({
  threads: () => availableParallelism(),
  /** @param {number} threads */
  concurrency: (threads) => 2 * threads,
  lockDuration: 30_000,
});
