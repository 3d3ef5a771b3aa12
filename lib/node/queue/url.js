// A Redis URL's form, checked apart from any connection (and from ioredis):
// the doctor checks one it never connects to with a client.
import { ConfigError } from '../../support/errors.js';
import { redactUrl } from './redact.js';

/**
 * Refuses a Redis URL of another form (a typo, another scheme), never
 * echoing its password.
 * @param {string} url
 * @returns {URL}
 */
export function checkRedisUrl(url) {
  let u;
  try { u = new URL(url); } catch { u = null; }
  if (!u || !['redis:', 'rediss:'].includes(u.protocol)) {
    throw new ConfigError(`expected redis://HOST:PORT[/DB] or rediss://… (TLS), found ${redactUrl(url)}`, { path: 'queue' });
  }
  return u;
}
