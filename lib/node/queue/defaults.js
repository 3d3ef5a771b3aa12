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
