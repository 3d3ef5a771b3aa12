// What the coordinator and the workers agree on: where a run's settings are
// kept, and how a worker's refusal reads, so that the coordinator stops the
// run instead of marking individuals failed.
export const QUEUE_NAME = 'skelevo-evaluate';
/** @param {string} runId */
export const specKey = (runId) => `skelevo:run:${runId}`;

/** Prefix of an error a worker raises for a run it must not or cannot run. */
export const INCOMPATIBLE = 'incompatible:';
/** Prefix of an error a worker raises for a job whose run settings are not in Redis. */
export const SETTINGS_GONE = 'settings-gone:';
