// @ts-check
// The studio server's API, answered in the static page: the same paths,
// bodies and replies as lib/node/studio/server.js, so that the page's
// modules (api.js's callers) run unchanged in either home. Nothing here
// makes a request to an /api/ path; the presets come with the site's files.
import { createLocalRuns } from './local-runs.js';
import { openRunStore } from './run-store.js';
import { createEngine } from '../../adapters/box2d-wasm-browser.js';
import { box2dBase } from '../box2d-base.js';
import { SkelevoError, STUDIO_LIMITS, parseStudioElite } from '../../lib/core-internals.js';
import { runFolderFiles } from './run-folder.js';
import { zipFiles } from './zip.js';
import { readZip } from './unzip.js';
import { FOLDER_BOUNDS } from './run-folder-read.js';

/** @typedef {import('../../lib/run/archive-document.js').ArchiveCell} ArchiveCell */

/**
 * @param {{ ApiError: new (message: string, details?: { status?: number, path?: string }) => Error, dbName?: string }} o
 */
export async function createLocalApi({ ApiError, dbName }) {
  /** @type {(message: string, details?: { status?: number, path?: string }) => Error} */
  const fail = (message, details) => new ApiError(message, details);
  let engine = null;
  const pageEngine = () => (engine ??= createEngine({ base: box2dBase() }).catch((e) => { engine = null; throw e; }));
  const store = await openRunStore(dbName);
  const runs = createLocalRuns({ store, engine: pageEngine, fail });
  let presets = null;

  /**
   * One route's answer, or the library's error as the server sends it (its message, and the field it names).
   * @param {string} method
   * @param {string} path
   * @param {any} body  the page's request body, a JSON value or { zip: Blob }: each route checks its own
   */
  async function answer(method, path, body) {
    const [pathname] = path.split('?');
    if (method === 'GET' && pathname === '/api/presets') {
      presets ??= fetch(new URL('../../presets.json', import.meta.url)).then((r) => (r.ok ? r.json() : Promise.reject(fail(`the site's presets.json: HTTP ${r.status}`))));
      return presets;
    }
    // the page draws GIFs itself, in a worker with an OffscreenCanvas; a browser without one cannot
    if (method === 'GET' && pathname === '/api/capabilities') {
      return { gif: typeof OffscreenCanvas === 'function' ? { available: true } : { available: false, reason: 'this browser has no OffscreenCanvas, which the page draws its GIFs on: download the elite and run `skelevo render` on it', note: 'GIF: not in this browser' }, home: 'browser' };
    }
    if (method === 'GET' && pathname === '/api/runs') return { runsDir: 'this browser', runs: await runs.list() };
    if (method === 'POST' && pathname === '/api/runs') return runs.start(body);
    if (method === 'POST' && pathname === '/api/estimate') return runs.estimate(body);
    if (method === 'POST' && pathname === '/api/runs/import') {
      if (!(body?.zip instanceof Blob)) throw fail('expected { zip: a run folder\'s zip file }', { status: 400 });
      return runs.importFolder(await readZip(body.zip, FOLDER_BOUNDS, (m) => fail(`${body.zip.name ?? 'the file'}: ${m}`, { status: 400 })));
    }
    if (method === 'POST' && pathname === '/api/replay') return runs.replay(body?.elite);
    if (method === 'POST' && pathname === '/api/gif') {
      parseStudioElite(body?.elite);
      // loaded when first asked for: most visits make no GIF
      const { pageGif } = await import('./page-gif.js');
      return pageGif(body.elite);
    }
    const m = /^\/api\/runs\/([^/]+)(?:\/(\w+))?(?:\/(\d+))?$/.exec(pathname);
    if (m) {
      let id;
      try { id = decodeURIComponent(m[1]); } catch { throw fail(`not a run id: ${m[1]}`, { status: 404 }); }
      const [, , action, n] = m;
      if (method === 'GET' && action === undefined) return runs.summary(id);
      if (method === 'GET' && action === 'skeleton' && n === undefined) return runs.skeleton(id);
      if (method === 'DELETE' && action === undefined) return runs.remove(id);
      if (method === 'POST' && ['pause', 'resume', 'stop'].includes(action) && n === undefined) return runs[/** @type {'pause' | 'resume' | 'stop'} */ (action)](id);
      if (method === 'POST' && action === 'watch' && n === undefined) return runs.watch(id, body?.on);
      if (method === 'POST' && action === 'shown' && n !== undefined) return runs.shown(id, Number(n));
      if (method === 'GET' && action === 'elite' && n !== undefined) return runs.elite(id, Number(n));
      if (method === 'GET' && action === 'elites' && n !== undefined) return runs.replay(await runs.elite(id, Number(n)), { echo: true });
      if (method === 'GET' && action === 'folder' && n === undefined) return runFolderZip(id);
      if (method === 'GET' && action === 'champions' && n === undefined) {
        const from = new URLSearchParams(path.split('?')[1] ?? '').get('from') ?? '0';
        if (!/^\d{1,15}$/.test(from)) throw fail(`from: expected a generation (an integer >= 0), found "${from.slice(0, 40)}"`, { status: 400 });
        return runs.champions(id, Number(from));
      }
      if (method === 'GET' && action === 'archive' && n === undefined) {
        // the cells without their elite documents, as the server sends them: a page wants the map, then one cell at a time
        const { cells, ...doc } = await runs.archive(id);
        return { ...doc, cells: cells.map((/** @type {ArchiveCell} */ c) => ({ index: c.index, bin: c.bin, descriptor: c.descriptor, fitness: c.elite.fitness.total, goalReached: c.elite.goalReached })) };
      }
      if (method === 'GET' && action === 'cells' && n !== undefined) {
        const cell = (await runs.archive(id)).cells.find((/** @type {ArchiveCell} */ c) => c.index === Number(n));
        if (!cell) throw fail(`run "${id}" has no elite in archive cell ${n}`, { status: 404 });
        return runs.replay(cell.elite, { echo: true });
      }
    }
    throw fail(`not found: ${method} ${pathname}`, { status: 404 });
  }

  /** @param {string} id */
  async function runFolderZip(id) {
    const parts = await runs.folderParts(id);
    return zipFiles((await runFolderFiles(parts)).map(({ name, text }) => ({ name: `${id}/${name}`, text })));
  }

  return {
    /**
     * As api.js's fetch: GET without a body, POST with one (or `method`).
     * @param {string} path
     * @param {any} [body]  as answer's
     * @param {string} [method]
     */
    async request(path, body, method) {
      const verb = method ?? (body === undefined ? 'GET' : 'POST');
      // what the server would refuse before reading it (documentBytes): a body is bounded in either home
      if (body !== undefined && !(body?.zip instanceof Blob) && JSON.stringify(body).length > STUDIO_LIMITS.documentBytes) throw fail(`request body too large (${STUDIO_LIMITS.documentBytes / 1024 / 1024} MiB at most)`, { status: 413 });
      try {
        // a copy, as a request's body is: nothing the page keeps is shared with a run
        return await answer(verb, path, body === undefined ? undefined : structuredClone(body));
      } catch (e) {
        if (e instanceof ApiError) throw e;
        if (e instanceof SkelevoError) throw fail(String(e), { status: 400, ...(e.path ? { path: e.path } : {}) });
        throw fail(`internal error: ${/** @type {{ message?: unknown } | null | undefined} */ (e)?.message ?? e}`, { status: 500 });
      }
    },
    /**
     * A run's event stream: `/api/runs/:id/events`, or its population feed (`/population`).
     * @param {string} path
     * @param {import('./local-runs.js').Listener} onEvent
     * @param {() => void} onError
     * @returns {() => void}  closes it
     */
    subscribe(path, onEvent, onError) {
      const feed = /^\/api\/runs\/([^/]+)\/population$/.exec(path);
      if (feed) {
        let id;
        try { id = decodeURIComponent(feed[1]); } catch { queueMicrotask(onError); return () => {}; }
        const off = runs.population(id, onEvent);
        if (!off) { queueMicrotask(onError); return () => {}; }
        return off;
      }
      const m = /^\/api\/runs\/([^/]+)\/events$/.exec(path);
      if (!m) { queueMicrotask(onError); return () => {}; }
      let closed = false;
      let unsubscribe = () => {};
      runs.subscribe(decodeURIComponent(m[1]), (t, d) => { if (!closed) onEvent(t, d); }, () => { if (!closed) onError(); })
        .then((u) => { if (closed) u(); else unsubscribe = u; }, () => { if (!closed) onError(); });
      return () => { closed = true; unsubscribe(); };
    },
    runs,
  };
}
