// The run event streams (GET /api/runs/:id/events, Server-Sent Events): a
// run's history from the cursor the page names (an event's id is its
// cursor: run-directory.js), read from its files a page at a time, then its
// live events as they come, until it ends. Bounded every way a client could
// make the studio hold memory for it: so many streams per run and in all
// (one more is a 503), a page of history written only once the client has
// taken the one before (a client that does not take it in time is dropped),
// and a live client that falls behind dropped rather than buffered. A
// dropped page reconnects by itself (EventSource does) and goes on from its
// cursor.
import { once } from 'node:events';
import { HttpError } from './http-error.js';
import { historyPage, cursorOf } from './run-directory.js';

/** The streams' bounds (docs/studio.md says them to users). */
export const EVENT_STREAMS = Object.freeze({
  /** streams of one run at once: a page watches one, a few tabs a few */
  perRun: 8,
  /** streams in all (each may have a socket's send buffer of history in the kernel: a few MB) */
  total: 64,
  /** lines of generations.jsonl read and written at a time */
  pageLines: 256,
  /** ms a client has to take a page of history before it is dropped */
  drainMs: 30_000,
  /** bytes a live client may have unsent: past that it is dropped (it reconnects from its cursor) */
  behindBytes: 1024 * 1024,
});

/**
 * @typedef {object} EventSourceOfRun  what a stream reads: a run on disk, or one this studio runs
 * @property {string} id
 * @property {string} dir
 * @property {() => number} announced  the last generation announced live (its lines are on disk); Infinity for a run on disk
 * @property {() => boolean} live      whether live events are still to come
 * @property {() => { type: string, data: any } | null} end  the last event, once not live; null: the run goes on
 *   elsewhere (the stream ends, and the page's reconnect goes on reading)
 */

/** @typedef {{ id?: string, type: string, data: unknown }} StreamEvent  one server-sent event */
/**
 * @typedef {object} Stream  one page's event stream
 * @property {EventSourceOfRun} run
 * @property {import('node:http').ServerResponse} res
 * @property {import('./run-directory.js').Cursor} cursor  where in the run's history it has got to
 * @property {boolean} live    caught up: it is sent the run's events as they come
 * @property {boolean} closed
 */

/**
 * @param {Partial<typeof EVENT_STREAMS>} [given]
 */
export function createEventStreams(given = {}) {
  const b = { ...EVENT_STREAMS, ...given };
  /** @type {Map<string, Set<Stream>>} */
  const byRun = new Map();
  let open = 0;

  /** @param {Stream} s @param {StreamEvent} e */
  const write = (s, e) => s.res.write(`${e.id === undefined ? '' : `id: ${e.id}\n`}event: ${e.type}\ndata: ${JSON.stringify(e.data)}\n\n`);

  /** @param {Stream} s */
  function close(s) {
    if (s.closed) return;
    s.closed = true;
    open -= 1;
    const set = byRun.get(s.run.id);
    set?.delete(s);
    if (set && !set.size) byRun.delete(s.run.id);
  }

  /**
   * Waits until the client has taken what it was sent; false if it is gone, or was dropped for not taking it.
   * @param {Stream} s
   */
  async function drained(s) {
    if (!s.res.writableNeedDrain) return !s.res.destroyed;
    const done = new AbortController();
    const { signal } = done;
    const got = await Promise.race([
      once(s.res, 'drain', { signal }).then(() => 'drained', () => 'gone'),
      once(s.res, 'close', { signal }).then(() => 'gone', () => 'gone'),
      new Promise((resolve) => { const t = setTimeout(resolve, b.drainMs, 'late'); signal.addEventListener('abort', () => clearTimeout(t)); }),
    ]);
    done.abort(); // the listeners of the two that lost go with it
    if (got === 'late') s.res.destroy();
    return got === 'drained';
  }

  /**
   * Writes the history from the stream's cursor, page by page, then goes live (or ends).
   * @param {Stream} s
   */
  async function pump(s) {
    for (;;) {
      if (s.res.destroyed) return;
      const upTo = s.run.announced();
      let page;
      try {
        page = historyPage(s.run.dir, s.cursor, { lines: b.pageLines, upTo });
      } catch (e) {
        // a file damaged under a reader: the page learns why, and the stream ends
        write(s, { type: 'failed', data: { error: String(e) } });
        s.res.end();
        return;
      }
      for (const e of page.events) write(s, e);
      s.cursor = page.cursor;
      const behind = page.more || (Number.isFinite(upTo) && s.cursor.generation < upTo);
      if (behind) {
        if (!(await drained(s))) return;
        // between pages, the other requests: a socket's buffers take megabytes before a write waits
        await new Promise((resolve) => setImmediate(resolve));
        continue;
      }
      // caught up, and nothing can come in between: the run announces on this thread
      if (s.run.live()) {
        s.live = true;
        return;
      }
      const end = s.run.end();
      if (end) write(s, end);
      s.res.end();
      return;
    }
  }

  return {
    /** streams open now */
    get count() { return open; },
    /**
     * A stream of `run`'s events for this request, from its Last-Event-ID.
     * @param {EventSourceOfRun} run
     * @param {import('node:http').IncomingMessage} req
     * @param {import('node:http').ServerResponse} res
     */
    open(run, req, res) {
      const mine = byRun.get(run.id)?.size ?? 0;
      if (mine >= b.perRun) throw new HttpError(503, `${mine} pages are reading run "${run.id}", as many as the studio serves one run at once: close one`, { 'retry-after': '10' });
      if (open >= b.total) throw new HttpError(503, `the studio is serving ${open} event streams, as many as it serves at once: close a page`, { 'retry-after': '10' });
      /** @type {Stream} */
      const s = { run, res, cursor: cursorOf(run.dir, req.headers['last-event-id']), live: false, closed: false };
      open += 1;
      if (!byRun.has(run.id)) byRun.set(run.id, new Set());
      /** @type {Set<Stream>} */ (byRun.get(run.id)).add(s); // (made just above if it was not there)
      res.on('close', () => close(s));
      res.writeHead(200, { 'content-type': 'text/event-stream', 'cache-control': 'no-store', connection: 'keep-alive' });
      pump(s).catch(() => res.destroy());
    },
    /**
     * A live run's event, to its streams that have caught up: a generation or
     * an elite (with its cursor as id, sent once to each), or a state (no id).
     * @param {string} id
     * @param {{ id?: string, type: string, data: any, cursor?: import('./run-directory.js').Cursor }} e
     */
    announce(id, e) {
      for (const s of byRun.get(id) ?? []) {
        if (!s.live || s.res.destroyed) continue;
        if (e.cursor) {
          if (e.cursor.generation < s.cursor.generation || (e.cursor.generation === s.cursor.generation && e.cursor.elites <= s.cursor.elites)) continue;
          s.cursor = e.cursor;
        }
        // behind: dropped, not buffered (its page reconnects from its cursor)
        if (s.res.writableLength > b.behindBytes) { s.res.destroy(); continue; }
        write(s, e);
      }
    },
    /**
     * A live run has ended: its caught-up streams get its last event; the others get it once they catch up.
     * @param {string} id
     * @param {StreamEvent | null} e
     */
    finish(id, e) {
      for (const s of byRun.get(id) ?? []) {
        if (!s.live) continue;
        s.live = false;
        if (e) write(s, e);
        s.res.end();
      }
    },
    /** Ends every stream of a run (dropped from memory: a reconnect reads its directory). @param {string} id */
    disconnect(id) {
      for (const s of byRun.get(id) ?? []) s.res.end();
    },
  };
}
