// The queue's entry points as `import 'skelevo'` exports them: BullMQ and
// ioredis take most of the package's import time, so they are loaded only
// when a queue is used.

/**
 * Starts a `skelevo worker` in this process; see queue-worker.js.
 * @param {Parameters<typeof import('./queue-worker.js').startQueueWorker>[0]} options
 * @returns {ReturnType<typeof import('./queue-worker.js').startQueueWorker>}
 */
export async function startQueueWorker(options) {
  const { startQueueWorker: start } = await import('./queue-worker.js');
  return start(options);
}

/**
 * The distributed evaluator; see queue-evaluator.js.
 * @param {Parameters<typeof import('./queue-evaluator.js').createQueueEvaluator>[0]} options
 * @returns {ReturnType<typeof import('./queue-evaluator.js').createQueueEvaluator>}
 */
export async function createQueueEvaluator(options) {
  const { createQueueEvaluator: create } = await import('./queue-evaluator.js');
  return create(options);
}
