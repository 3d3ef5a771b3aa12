// Real HTTP requests to a studio under test.
import { request } from 'node:http';

/** One request; resolves with the whole reply. */
export function call(port, path, { method = 'GET', body, headers = {} } = {}) {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path, method, headers: { ...(body !== undefined ? { 'content-type': 'application/json' } : {}), ...headers } }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => {
        const raw = Buffer.concat(chunks);
        const text = raw.toString('utf8');
        resolve({ status: res.statusCode, type: res.headers['content-type'], headers: res.headers, raw, text, json: () => JSON.parse(text) });
      });
    });
    req.on('error', reject);
    if (body !== undefined) req.write(typeof body === 'string' || Buffer.isBuffer(body) ? body : JSON.stringify(body));
    req.end();
  });
}

/**
 * A request's status, type and first chunk of body, then hangs up: for an
 * event stream, which would not end.
 */
export function peek(port, path, { headers = {} } = {}) {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path, headers }, (res) => {
      res.once('data', (c) => { req.destroy(); resolve({ status: res.statusCode, type: res.headers['content-type'], text: String(c) }); });
    });
    req.on('error', reject);
    req.end();
  });
}

/**
 * Reads a run's event stream until an event of type `until`, then hangs up.
 * @returns {Promise<{ id: number, type: string, data: any }[]>}
 */
export function readEvents(port, id, { headers = {}, until = 'done' } = {}) {
  return new Promise((resolve, reject) => {
    let text = '';
    const parse = () => text.split('\n\n').filter(Boolean).map((block) => {
      const f = Object.fromEntries(block.split('\n').map((l) => [l.slice(0, l.indexOf(':')), l.slice(l.indexOf(':') + 2)]));
      return { id: Number(f.id), type: f.event, data: JSON.parse(f.data) };
    });
    const req = request({ host: '127.0.0.1', port, path: `/api/runs/${id}/events`, headers }, (res) => {
      if (res.statusCode !== 200) { reject(new Error(`events: HTTP ${res.statusCode}`)); res.resume(); return; }
      res.on('data', (c) => {
        text += c;
        if (text.endsWith('\n\n') && parse().some((e) => e.type === until)) { req.destroy(); resolve(parse()); }
      });
    });
    req.on('error', (e) => (e.code === 'ECONNRESET' ? resolve(parse()) : reject(e)));
    req.end();
  });
}

