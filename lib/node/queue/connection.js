// Redis connections for the queue, from a URL: redis://[:password@]host:port[/db]
// or rediss:// for TLS. The password never appears in anything we print.
import { Redis } from 'ioredis';
import { redactUrl } from './redact.js';
import { checkRedisUrl } from './url.js';

export { redactUrl };
export { QUEUE_NAME, specKey } from './protocol.js';

/**
 * @param {string} url
 * @returns {Redis}
 */
export function connect(url) {
  checkRedisUrl(url);
  // BullMQ's blocking commands need maxRetriesPerRequest: null; ioredis
  // reconnects by itself when Redis restarts.
  const redis = new Redis(url, { maxRetriesPerRequest: null, enableReadyCheck: true, lazyConnect: false });
  // Connection errors are retried by ioredis; keep them from crashing the
  // process as unhandled 'error' events, and never print the URL with its password.
  redis.on('error', () => {});
  return redis;
}

/**
 * Checks that Redis answers, failing fast (the queue's own connections
 * retry for ever, which is right for a long run, wrong for a typo).
 * @param {string} url
 */
export async function checkReachable(url) {
  connect(url).disconnect(); // validates the URL's form
  const probe = new Redis(url, { lazyConnect: true, maxRetriesPerRequest: 1, retryStrategy: () => null, connectTimeout: 5000 });
  let cause = null;
  probe.on('error', (e) => { cause ??= e; });
  try {
    await probe.connect();
    await probe.ping();
  } catch (e) {
    throw cause ?? e; // "ECONNREFUSED 127.0.0.1:1" says more than "Connection is closed"
  } finally {
    probe.disconnect();
  }
}
