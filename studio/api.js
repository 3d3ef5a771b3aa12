// @ts-check
// The studio server's API as the page uses it. Every failure becomes an
// ApiError with the server's one-line message (and the field it names, when
// it names one), so that no page shows a bare status code.
//
// The static page (home.js) has no server: the same paths are answered in
// the page by its local runner (local/local-api.js), so that every other
// module talks to one interface and never knows which home it is in. No
// request then leaves the page for an /api/ path.
import { HOME } from './home.js';

export class ApiError extends Error {
  /** @param {string} message  @param {{ status?: number, path?: string }} [details] */
  constructor(message, { status, path } = {}) { super(message); this.status = status; this.path = path; }
}

/**
 * Whether the server answers, as the last request found it: the page greys
 * its controls out while it does not, and says so (connection.js).
 */
export const connection = {
  up: true,
  /** @type {Set<(up: boolean) => void>} */
  listeners: new Set(),
  /** @param {boolean} up */
  set(up) {
    if (up === connection.up) return;
    connection.up = up;
    for (const f of connection.listeners) f(up);
  },
};

/**
 * GET without a body, POST with one (or `method`).
 * @param {string} path
 * @param {unknown} [body]
 * @param {string} [method]
 * @returns {Promise<unknown>}  the route's JSON, or a Blob for a file: each caller says which its route answers
 */
export async function api(path, body, method) {
  if (HOME === 'browser') return (await localApi()).request(path, body, method);
  const init = body === undefined ? { method: method ?? 'GET' } : { method: method ?? 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) };
  let res;
  try {
    res = await fetch(path, init);
  } catch {
    connection.set(false);
    throw new ApiError('the studio server does not answer (was `skelevo studio` stopped?)');
  }
  connection.set(true);
  const json = res.headers.get('content-type')?.includes('json');
  const data = json ? await res.json() : await res.blob();
  if (!res.ok) throw new ApiError(json && data.error ? data.error : `${res.status} ${res.statusText}`, { status: res.status, path: json ? data.path : undefined });
  return data;
}

export const runPath = (/** @type {string} */ id, rest = '') => `/api/runs/${encodeURIComponent(id)}${rest}`;

/** @type {Promise<any> | null} */
let local = null;
/** The static page's runner, loaded once and only there: the studio's page never loads it. */
export const localApi = () => (local ??= import('./local/local-api.js').then((m) => m.createLocalApi({ ApiError })));

/**
 * A run's event stream (GET /api/runs/:id/events and /population): an
 * EventSource on the studio's page, the local runner's own stream on the
 * static page; both are EventTargets with the same events and close().
 * @param {string} path
 * @returns {EventSource}
 */
export function openEvents(path) {
  if (HOME !== 'browser') return new EventSource(path);
  return /** @type {any} */ (new LocalEvents(path));
}

/** An EventSource's shape over the local runner's streams: it connects once the runner has loaded. */
class LocalEvents extends EventTarget {
  static CONNECTING = 0;
  static OPEN = 1;
  static CLOSED = 2;
  /** @param {string} path */
  constructor(path) {
    super();
    this.readyState = 0;
    /** @type {() => void} */
    this.unsubscribe = () => {};
    localApi().then((l) => {
      if (this.readyState === 2) return;
      this.unsubscribe = l.subscribe(path, (/** @type {string} */ type, /** @type {unknown} */ data) => {
        if (this.readyState !== 2) this.dispatchEvent(new MessageEvent(type, { data: JSON.stringify(data) }));
      }, () => { this.readyState = 2; this.dispatchEvent(new Event('error')); });
      if (this.readyState === 0) { this.readyState = 1; this.dispatchEvent(new Event('open')); }
    });
  }
  close() {
    this.readyState = 2;
    this.unsubscribe();
  }
}
