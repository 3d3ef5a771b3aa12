// The studio server's API as the page uses it. Every failure becomes an
// ApiError with the server's one-line message (and the field it names, when
// it names one), so that no page shows a bare status code.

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
 */
export async function api(path, body, method) {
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

export const runPath = (id, rest = '') => `/api/runs/${encodeURIComponent(id)}${rest}`;
