// `skelevo studio`: a local HTTP server for the browser studio. It serves
// the page (studio/), the shared drawing code (lib/render/) and Chart.js, and
// a small JSON + Server-Sent-Events API over the same library the CLI uses.
// Bound to loopback; requests whose Host or Origin is not this server are
// refused, so a web page elsewhere cannot drive it (DNS rebinding, CSRF).
// Replays and GIFs are simulated on worker threads (simulations.js), within
// the studio's limits (lib/run/studio-limits.js), so no request holds up the others.
import { createServer } from 'node:http';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { join, extname, normalize, sep, dirname, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { SkelevoError } from '../../support/errors.js';
import { loadEngine } from '../engines/engine-loader.js';
import { listPresets, loadPreset } from '../runs/presets.js';
import { checkWorkers, maxWorkers } from '../evaluation/worker-count.js';
import { slug } from '../runs/slug.js';
import { timeoutProblem } from '../../support/limit-checks.js';
import { refuseUnknown } from '../../support/options.js';
import { createRunManager } from './runs.js';
import { createSimulationPool } from './simulations.js';
import { studioSkeleton, parseStudioElite, STUDIO_LIMITS } from '../../run/studio-limits.js';
import { checkRunRequest, readRunRequest } from '../../run/run-request.js';
import { HttpError } from './http-error.js';
import { brief } from '../../support/brief.js';
import { textDepthBeyond } from '../../support/json-depth.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';
import { loadCanvas } from '../render/canvas.js';

const require = createRequire(import.meta.url);
const ROOT = fileURLToPath(new URL('../../../', import.meta.url));
/** @typedef {import('../../run/archive-document.js').ArchiveCell} ArchiveCell  a cell of archive.json, as its reader checked it */

/** @type {Record<string, string | undefined>} */
const STATIC = {
  '/': join(ROOT, 'studio', 'index.html'),
};
/** @type {Record<string, string | undefined>} */
const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm', '.json': 'application/json; charset=utf-8',
};
// The page simulates with the engine the server evaluates on (the live
// population view): box2d-wasm's ES glue, its non-SIMD WASM (the build Node
// loads, so that both score the same bits) and its version, under fixed URLs.
// These three files and the adapter's browser modules, nothing else of
// node_modules or adapters/.
const BOX2D = dirname(require.resolve('box2d-wasm/package.json'));
/** @type {Record<string, string>} */
const VENDOR = {
  '/vendor/box2d-wasm/Box2D.js': join(BOX2D, 'dist', 'es', 'Box2D.js'),
  '/vendor/box2d-wasm/Box2D.wasm': join(BOX2D, 'dist', 'es', 'Box2D.wasm'),
  '/vendor/box2d-wasm/package.json': join(BOX2D, 'package.json'),
  '/adapters/box2d-wasm-browser.js': join(ROOT, 'adapters', 'box2d-wasm-browser.js'),
  '/adapters/shared/box2d-engine.js': join(ROOT, 'adapters', 'shared', 'box2d-engine.js'),
  '/adapters/shared/checks.js': join(ROOT, 'adapters', 'shared', 'checks.js'),
  // gifenc's ES build: the static page's GIF worker imports it (studio/local/gif-worker.js), so the page's modules load in either home
  '/vendor/gifenc.esm.js': join(dirname(require.resolve('gifenc/package.json')), 'dist', 'gifenc.esm.js'),
};
const MAX_BODY = STUDIO_LIMITS.documentBytes;
const BODY_LIMIT = `request body too large (${MAX_BODY / 1024 / 1024} MiB at most)`;

/** ms a client may take to send a whole request, and its headers: then Node answers 408 and hangs up. */
export const STUDIO_TIMEOUTS = Object.freeze({ requestTimeout: STUDIO_LIMITS.requestMs, headersTimeout: 10_000 });

/** lib/'s entries that import Node modules: never served. */
const NODE_ENTRIES = ['index.js', 'internals.js'];

/**
 * Serves a file from one of the allowed folders, never outside them.
 * @param {string} pathname
 */
function staticFile(pathname) {
  if (STATIC[pathname]) return STATIC[pathname];
  if (Object.hasOwn(VENDOR, pathname)) return VENDOR[pathname];
  // The page imports skelevo's core to validate edits itself: lib/core.js,
  // lib/core-internals.js and every module they reach, which is lib/ less
  // lib/node/ and the Node entries, lib/index.js and lib/internals.js
  // (test/architecture.test.js keeps it so). The Node side is never served.
  const lib = join(ROOT, 'lib');
  /** @param {string} file */
  const isCore = (file) => file.endsWith('.js') && !file.startsWith(join(lib, 'node') + sep) && !NODE_ENTRIES.includes(relative(lib, file));
  /** @type {[string, string, (file: string) => boolean][]} */
  const roots = [['/studio/', join(ROOT, 'studio'), () => true], ['/lib/', lib, isCore]];
  for (const [prefix, dir, allowed] of roots) {
    if (pathname.startsWith(prefix)) {
      const file = normalize(join(dir, pathname.slice(prefix.length)));
      if (file.startsWith(dir + sep) && allowed(file) && isFile(file)) return file;
    }
  }
  // chart.js's exports hide its UMD build; it sits beside the CommonJS entry
  if (pathname === '/vendor/chart.umd.js') return join(dirname(require.resolve('chart.js')), 'chart.umd.js');
  return null;
}

// Only regular files: reading a folder would fail with EISDIR (a 500 that
// names the server's internals) where the answer is simply "not found".
/** @param {string} file */
const isFile = (file) => statSync(file, { throwIfNoEntry: false })?.isFile() ?? false;

/** @param {import('node:http').IncomingMessage} req */
async function readBody(req) {
  // refused before a byte of it is read: a declared 1 GB would otherwise be waited for
  if (Number(req.headers['content-length']) > MAX_BODY) throw new HttpError(413, BODY_LIMIT, { connection: 'close' });
  const chunks = [];
  let size = 0;
  for await (const c of req) {
    size += c.length;
    if (size > MAX_BODY) throw new HttpError(413, BODY_LIMIT, { connection: 'close' });
    chunks.push(c);
  }
  // a byte-order mark is no part of JSON, as in a file (files.js)
  const text = Buffer.concat(chunks).toString('utf8').replace(/^\ufeff/, '');
  const deep = `request body: nests arrays and objects more than ${LIBRARY_LIMITS.jsonDepth} deep (skelevo's limit): skelevo writes none so deep`;
  if (textDepthBeyond(text, LIBRARY_LIMITS.jsonDepth) >= 0) throw new HttpError(400, deep);
  try {
    return JSON.parse(text || 'null');
  } catch {
    throw new HttpError(400, 'request body is not valid JSON');
  }
}

/** What Node's parser refused in a request, in words (its codes name the parser's states). */
const MALFORMED = Object.freeze({
  HPE_INVALID_METHOD: 'not a method this server knows', HPE_INVALID_URL: 'not a valid request target', HPE_HEADER_OVERFLOW: 'headers too large',
  HPE_INVALID_CHUNK_SIZE: 'a chunk of its body has no valid size', HPE_INVALID_CONTENT_LENGTH: 'its Content-Length is not a number',
  HPE_UNEXPECTED_CONTENT_LENGTH: 'both Content-Length and Transfer-Encoding', HPE_INVALID_HEADER_TOKEN: 'a header that is not one', HPE_INVALID_VERSION: 'not HTTP/1.x',
});

/**
 * @param {object} [options]
 * @param {number} [options.port]  0 picks a free port
 * @param {string} [options.runsDir]  where studio runs are written (ordinary run directories)
 * @param {string} [options.engine]
 * @param {number} [options.workers]  threads of the pool every run evaluates on (default: one per core)
 * @param {number} [options.maxRuns]  runs going at once (default: one per core); one more gets a 503
 * @param {number} [options.requestTimeout]  ms a client may take to send a whole request (STUDIO_TIMEOUTS)
 * @param {number} [options.headersTimeout]  ms it may take to send the headers
 * @param {number} [options.keepFinishedRuns]  finished runs kept in memory (see runs.js)
 * @param {Partial<typeof import('./event-streams.js').EVENT_STREAMS>} [options.streams]  the event streams' bounds (event-streams.js)
 * @param {{ threads?: number, queue?: number }} [options.simulation]  the replay and GIF threads (see simulations.js)
 * @param {(error: unknown, request: { method: string, url: string }) => void} [options.onError]  told of a bug met while
 *   answering a request (the page gets a 500 without its details); the library never prints, so the CLI writes it out
 * @returns {Promise<{ url: string, port: number, close: () => Promise<void>, runs: ReturnType<typeof createRunManager>,
 *   simulations: { running: number, aborted: number, trapped: number } }>}
 */
export async function startStudio(options = {}) {
  refuseUnknown(options, ['port', 'runsDir', 'engine', 'workers', 'maxRuns', 'keepFinishedRuns', 'streams', 'simulation', 'requestTimeout', 'headersTimeout', 'onError']);
  const {
    port = 0, runsDir = 'runs', engine: engineSpec = 'box2d-wasm', workers, maxRuns, keepFinishedRuns, streams, simulation = {},
    requestTimeout = STUDIO_TIMEOUTS.requestTimeout, headersTimeout = STUDIO_TIMEOUTS.headersTimeout, onError = () => {},
  } = options;
  if (typeof onError !== 'function') throw new SkelevoError(`expected a function, found ${brief(onError)}`, { path: 'onError' });
  if (!(Number.isInteger(port) && port >= 0 && port <= 65535)) throw new SkelevoError(`expected a port in [0, 65535] (0: any free one), found ${brief(port)}`, { path: 'port' });
  if (workers !== undefined) checkWorkers(workers, 'workers');
  if (maxRuns !== undefined && !(Number.isInteger(maxRuns) && maxRuns >= 1 && maxRuns <= maxWorkers())) {
    throw new SkelevoError(`expected an integer in [1, ${maxWorkers()}] (no more runs at once than the threads this machine allows), found ${brief(maxRuns)}`, { path: 'maxRuns' });
  }
  for (const [k, v] of /** @type {[string, number][]} */ ([['requestTimeout', requestTimeout], ['headersTimeout', headersTimeout]])) {
    const problem = timeoutProblem(v);
    if (problem) throw new SkelevoError(`${problem}, found ${brief(v)}`, { path: k });
  }
  // before the server listens: a page's first run would find a file where its directory goes
  if (typeof runsDir !== 'string' || runsDir === '') throw new SkelevoError(`expected a directory, found ${brief(runsDir)}`, { path: 'runsDir' });
  if (existsSync(runsDir) && !statSync(runsDir).isDirectory()) throw new SkelevoError('is not a directory (a file of that name is in the way): choose another', { path: 'runsDir' });
  const engine = await loadEngine(engineSpec);
  const simulations = await createSimulationPool({ engine, ...simulation });
  const runs = createRunManager({ engine, runsDir, workers, maxRuns, keepFinished: keepFinishedRuns, streams });
  /** @type {string | null} set once the server listens, before any request */
  let origin = null;
  // Asked once, by the first page: a page greys out what this server cannot do rather than fail after the click.
  let canvas = null;
  const capabilities = async () => {
    canvas ??= loadCanvas().then(() => ({ available: true }), (e) => ({ available: false, reason: e.message }));
    return { gif: await canvas };
  };

  /**
   * A task on a simulation thread for this request; stopped if the client
   * hangs up first, so that an abandoned replay does not keep a thread.
   * @param {import('node:http').ServerResponse} res
   * @param {object} task
   */
  async function simulate(res, task) {
    const hangUp = new AbortController();
    const onClose = () => { if (!res.writableFinished) hangUp.abort(); };
    res.on('close', onClose);
    try {
      const out = await simulations.run(task, hangUp.signal);
      return Buffer.from(out.buffer, out.byteOffset, out.length);
    } finally {
      res.off('close', onClose);
    }
  }

  /** @type {Record<string, (req: import('node:http').IncomingMessage) => unknown>} */
  const api = {
    'GET /api/capabilities': capabilities,
    'GET /api/presets': () => listPresets().map((name) => ({ name, skeleton: loadPreset(name).document })),
    'POST /api/validate': async (req) => {
      const body = await readBody(req);
      try {
        const m = studioSkeleton(body?.skeleton);
        return { ok: true, joints: m.joints.length, bones: m.bones.length };
      } catch (e) {
        if (e instanceof SkelevoError) return { ok: false, error: String(e) };
        throw e;
      }
    },
    'GET /api/runs': () => ({ runsDir, runs: runs.list() }),
    'POST /api/runs': async (req) => {
      const { request, watch } = readRunRequest(await readBody(req));
      return runs.start(request, { watch });
    },
    // the run that body would start, timed here but not started (lib/run/estimate.js)
    'POST /api/estimate': async (req) => {
      const { model, config } = checkRunRequest(await readBody(req));
      return runs.estimate(model, config);
    },
  };

  /**
   * @param {import('node:http').IncomingMessage} req
   * @param {import('node:http').ServerResponse} res
   */
  async function handle(req, res) {
    // a path, as a browser sends it: an absolute URL names another host than this one
    if (!req.url?.startsWith('/') || req.url.startsWith('//')) throw new HttpError(400, 'refused: a request names a path on this studio, such as /api/runs', { connection: 'close' });
    const url = new URL(req.url, /** @type {string} */ (origin));
    // One Host, as HTTP/1.1 requires (a proxy and this server could read two differently).
    const hosts = req.rawHeaders.filter((h, i) => i % 2 === 0 && h.toLowerCase() === 'host').length;
    if (hosts !== 1) throw new HttpError(400, `refused: a request has exactly one Host header, this one has ${hosts}`, { connection: 'close' });
    // Only this server's own pages may call it.
    const host = req.headers.host;
    if (host !== `127.0.0.1:${actualPort}` && host !== `localhost:${actualPort}`) throw new HttpError(403, `refused: Host "${host}" is not this studio`);
    const from = req.headers.origin;
    if (from !== undefined && from !== `http://127.0.0.1:${actualPort}` && from !== `http://localhost:${actualPort}`) {
      throw new HttpError(403, `refused: Origin "${from}" is not this studio`);
    }
    const key = `${req.method} ${url.pathname}`;
    if (api[key]) return sendJson(res, 200, await api[key](req));
    if (key === 'POST /api/replay') {
      const { elite } = (await readBody(req)) ?? {};
      parseStudioElite(elite);
      return sendBytes(res, 'application/json; charset=utf-8', await simulate(res, { kind: 'replay', elite }));
    }
    if (key === 'POST /api/gif') {
      const { elite } = (await readBody(req)) ?? {};
      const parsed = parseStudioElite(elite);
      const gif = await simulate(res, { kind: 'gif', elite });
      const name = `${slug(parsed.model.name)}-generation-${parsed.generation ?? 0}.gif`;
      return sendBytes(res, 'image/gif', gif, { 'content-disposition': `attachment; filename="${name}"` });
    }

    const m = /^\/api\/runs\/([^/]+)(?:\/(\w+))?(?:\/(\d+))?$/.exec(url.pathname);
    if (m) {
      const id = decodeId(m[1]);
      const [, , action, n] = m;
      if (req.method === 'GET' && action === undefined) return sendJson(res, 200, runs.summary(id));
      if (req.method === 'GET' && action === 'skeleton' && n === undefined) return sendJson(res, 200, runs.skeleton(id));
      if (req.method === 'DELETE' && action === undefined) return sendJson(res, 200, runs.remove(id));
      if (req.method === 'GET' && action === 'events') return runs.subscribe(id, req, res);
      if (req.method === 'GET' && action === 'population' && n === undefined) return runs.population(id, req, res);
      if (req.method === 'GET' && action === 'champions' && n === undefined) {
        const from = url.searchParams.get('from') ?? '0';
        if (!/^\d{1,15}$/.test(from)) throw new HttpError(400, `from: expected a generation (an integer >= 0), found "${from.slice(0, 40)}"`);
        return sendJson(res, 200, runs.champions(id, Number(from)));
      }
      if (req.method === 'POST' && ['pause', 'resume', 'stop'].includes(action) && n === undefined) return sendJson(res, 200, await runs[/** @type {'pause' | 'resume' | 'stop'} */ (action)](id));
      if (req.method === 'POST' && action === 'watch' && n === undefined) return sendJson(res, 200, runs.watch(id, ((await readBody(req)) ?? {}).on));
      if (req.method === 'POST' && action === 'shown' && n !== undefined) return sendJson(res, 200, runs.shown(id, Number(n)));
      if (req.method === 'GET' && action === 'archive' && n === undefined) {
        // the cells without their elite documents: a page wants the map, then one cell at a time
        const { cells, ...doc } = runs.archive(id);
        return sendJson(res, 200, { ...doc, cells: cells.map(/** @param {ArchiveCell} c */ (c) => ({ index: c.index, bin: c.bin, descriptor: c.descriptor, fitness: c.elite.fitness.total, goalReached: c.elite.goalReached })) });
      }
      if (req.method === 'GET' && action === 'cells' && n !== undefined) {
        const cell = runs.archive(id).cells.find(/** @param {ArchiveCell} c */ (c) => c.index === Number(n));
        if (!cell) throw new HttpError(404, `run "${id}" has no elite in archive cell ${n}`);
        return sendBytes(res, 'application/json; charset=utf-8', await simulate(res, { kind: 'replay', elite: cell.elite, echo: true }));
      }
      // the document alone, for the page to replay on its own physics (studio/page-replay.js); /elites/N replays it here
      if (req.method === 'GET' && action === 'elite' && n !== undefined) return sendJson(res, 200, runs.elite(id, Number(n)));
      if (req.method === 'GET' && action === 'elites' && n !== undefined) {
        const doc = runs.elite(id, Number(n));
        return sendBytes(res, 'application/json; charset=utf-8', await simulate(res, { kind: 'replay', elite: doc, echo: true }));
      }
    }
    if (req.method === 'GET' && url.pathname === '/favicon.ico') { res.writeHead(204); return res.end(); }
    if (req.method === 'GET') {
      const file = staticFile(url.pathname);
      if (file) {
        const body = readFileSync(file);
        res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
        return res.end(body);
      }
    }
    throw new HttpError(404, `not found: ${req.method} ${url.pathname}`);
  }

  // Node answers 408 and hangs up on a request not received in time; it looks every connectionsCheckingInterval.
  // Set by close(): what fails from then on (a replay whose thread is
  // terminated, say) fails because the studio is going, not because of a bug.
  let closing = false;
  const server = createServer({ requestTimeout, headersTimeout, connectionsCheckingInterval: Math.min(1000, headersTimeout) }, (req, res) => {
    handle(req, res).catch((e) => {
      if (res.headersSent) { res.end(); return; }
      if (res.destroyed) return; // the client hung up (and its simulation was stopped)
      if (closing && !(e instanceof HttpError)) {
        sendJson(res, 503, { error: 'the studio is shutting down: this request was not finished' }, { connection: 'close' });
        return;
      }
      if (e instanceof HttpError) {
        sendJson(res, e.status, { error: e.message }, e.headers);
        // what is left of a refused body is never read: the connection goes
        if (e.headers.connection === 'close') {
          const { socket } = req;
          res.on('finish', () => socket?.destroySoon());
        }
        return;
      }
      // `path` lets the page show the message at the field it names, in the form's own words.
      if (e instanceof SkelevoError) return sendJson(res, 400, { error: String(e), ...(e.path ? { path: e.path } : {}) });
      // A bug: its details are for the terminal (onError), not for the page.
      try { onError(e, { method: req.method ?? '', url: req.url ?? '' }); } catch { /* a failing listener must not take the answer with it */ }
      sendJson(res, 500, { error: 'internal error (details are in the studio\'s terminal)' });
    });
  });
  // A request Node's parser refuses gets the studio's one line too, not a bare status.
  server.on('clientError', (e, socket) => {
    if (!socket.writable || /** @type {any} */ (e).code === 'ECONNRESET') { socket.destroy(); return; }
    const code = /** @type {any} */ (e).code;
    const [status, reason] = code === 'ERR_HTTP_REQUEST_TIMEOUT' ? [408, 'Request Timeout'] : code === 'HPE_HEADER_OVERFLOW' ? [431, 'Request Header Fields Too Large'] : [400, 'Bad Request'];
    const body = JSON.stringify({ error: status === 408 ? 'the request took too long to arrive' : `malformed request: ${/** @type {Record<string, string | undefined>} */ (MALFORMED)[code] ?? 'not HTTP this server reads'}` });
    socket.end(`HTTP/1.1 ${status} ${reason}\r\ncontent-type: application/json; charset=utf-8\r\ncontent-length: ${Buffer.byteLength(body)}\r\nconnection: close\r\n\r\n${body}`);
  });
  try {
    await new Promise((resolve, reject) => { server.once('error', reject); server.listen(port, '127.0.0.1', () => resolve(undefined)); });
  } catch (e) {
    await simulations.close(); // its threads would keep the process alive
    const why = /** @type {Record<string, string | undefined>} */ ({ EADDRINUSE: 'another program listens on it', EACCES: 'this user may not listen on it (below 1024, it takes privileges)' })[/** @type {any} */ (e).code];
    if (why) throw new SkelevoError(`cannot listen on port ${port} of 127.0.0.1: ${why}; choose another, or 0 for any free one`, { path: 'port', cause: e });
    throw e;
  }
  const actualPort = /** @type {import('node:net').AddressInfo} */ (server.address()).port;
  origin = `http://127.0.0.1:${actualPort}`;
  return {
    url: `${origin}/`,
    port: actualPort,
    runs,
    simulations: simulations.stats,
    async close() {
      closing = true;
      await runs.stopAll();
      server.closeAllConnections?.();
      await /** @type {Promise<void>} */ (new Promise((resolve) => server.close(() => resolve())));
      await simulations.close();
    },
  };
}

/**
 * A run id from the URL: a directory's name, which may hold any character but a slash.
 * @param {string} raw
 */
function decodeId(raw) {
  try {
    return decodeURIComponent(raw);
  } catch {
    throw new HttpError(404, `not a run id: ${raw}`);
  }
}

/**
 * @param {import('node:http').ServerResponse} res
 * @param {number} status
 * @param {unknown} value
 * @param {Record<string, string>} [headers]
 */
function sendJson(res, status, value, headers = {}) {
  const body = JSON.stringify(value);
  res.writeHead(status, { 'content-type': 'application/json; charset=utf-8', 'content-length': Buffer.byteLength(body), 'cache-control': 'no-store', ...headers });
  res.end(body);
}

/**
 * @param {import('node:http').ServerResponse} res
 * @param {string} type
 * @param {Uint8Array} bytes
 * @param {Record<string, string>} [headers]
 */
function sendBytes(res, type, bytes, headers = {}) {
  res.writeHead(200, { 'content-type': type, 'content-length': bytes.length, 'cache-control': 'no-store', ...headers });
  res.end(bytes);
}
