// The live population view's feed: each generation's genomes, for a page
// that simulates and draws them itself (studio/population-*.js). The run
// pays for it only while someone watches: without a watcher a generation
// costs a reference to arrays the optimizer made anyway; with watchers it is
// encoded once and written to each. A watcher whose connection has not
// taken the last events misses generations rather than holding the run or
// growing the server's memory: the page shows the latest it got.
import { HttpError } from './http-error.js';

/** The feed's bounds (docs/studio.md says them to users). */
export const POPULATION_FEED = Object.freeze({
  /** individuals of one generation sent (the best ones, if the population is larger) */
  individuals: 200,
  /** bytes of one generation's event: fewer individuals are sent if they would not fit */
  eventBytes: 1024 * 1024,
  /** bytes a watcher's connection may have unsent before it misses generations */
  behindBytes: 4 * 1024 * 1024,
  /** pages watching one run at once; one more gets a 503 */
  watchers: 8,
});

/**
 * The JSON of a generation's event: its individuals best first, as many as
 * the bounds allow, and the run's elite so far (drawn as the best-so-far ghost).
 * @param {{ generation: number, chromosomes: number[][], results: { fitness: { total: number }, failed?: string }[], elite: { generation: number, chromosome: number[], fitness: { total: number } } }} g
 * @param {{ individuals: number, eventBytes: number }} bounds
 */
export function encodeGeneration(g, bounds) {
  const order = g.chromosomes.map((_, i) => i).sort((a, b) => g.results[b].fitness.total - g.results[a].fitness.total || a - b);
  const elite = JSON.stringify({ generation: g.elite.generation, fitness: g.elite.fitness.total, chromosome: g.elite.chromosome });
  const head = `{"generation":${g.generation},"size":${g.chromosomes.length},"elite":${elite},"individuals":[`;
  let bytes = Buffer.byteLength(head) + 64;
  const parts = [];
  for (const i of order.slice(0, bounds.individuals)) {
    const r = g.results[i];
    const part = JSON.stringify({ index: i, fitness: r.fitness.total, ...(r.failed ? { failed: r.failed } : {}), chromosome: g.chromosomes[i] });
    bytes += Buffer.byteLength(part) + 1;
    if (bytes > bounds.eventBytes) break;
    parts.push(part);
  }
  return `${head}${parts.join(',')}],"shown":${parts.length}}`;
}

/** @typedef {Parameters<typeof encodeGeneration>[0]} FeedGeneration */

/**
 * @param {Partial<typeof POPULATION_FEED>} [bounds]
 */
export function createPopulationFeed(bounds = {}) {
  const b = { ...POPULATION_FEED, ...bounds };
  /** @type {Set<import('node:http').ServerResponse>} */
  const watchers = new Set();
  /** @type {FeedGeneration | null} the latest generation, kept as given (encoded on demand) */
  let latest = null;
  /** @type {string | null} */
  let encoded = null;
  let ended = false;
  let encodings = 0;
  // (only written once there is a generation)
  const eventOf = () => {
    if (encoded === null) {
      encodings += 1;
      encoded = `event: population\ndata: ${encodeGeneration(/** @type {FeedGeneration} */ (latest), b)}\n\n`;
    }
    return encoded;
  };
  /** @param {import('node:http').ServerResponse} res */
  const write = (res) => {
    if (res.writableLength > b.behindBytes) return; // behind: this one is missed, the next may go
    res.write(eventOf());
  };
  return {
    get watching() { return watchers.size; },
    /** generations encoded so far: none while nobody watches */
    get encodings() { return encodings; },
    /** A generation evaluated: what the view shows next. @param {FeedGeneration} generation */
    add(generation) {
      latest = generation;
      encoded = null;
      for (const res of watchers) write(res);
    },
    /** The run is over: watchers keep the last generation and are told so. @param {string} state  how it ended */
    end(state) {
      ended = true;
      for (const res of watchers) res.end(`event: done\ndata: ${JSON.stringify({ state })}\n\n`);
      watchers.clear();
    },
    /**
     * An SSE stream of the generations from now on, the latest one first.
     * @param {import('node:http').IncomingMessage} req
     * @param {import('node:http').ServerResponse} res
     */
    subscribe(req, res) {
      if (!ended && watchers.size >= b.watchers) {
        throw new HttpError(503, `${watchers.size} pages are watching this run's population, as many as the studio feeds at once: close one`, { 'retry-after': '10' });
      }
      res.writeHead(200, { 'content-type': 'text/event-stream', 'cache-control': 'no-store', connection: 'keep-alive' });
      // a comment first, so that the page knows at once that the feed is open
      res.write(': population feed\n\n');
      if (latest) write(res);
      if (ended) { res.end('event: done\ndata: {}\n\n'); return; }
      watchers.add(res);
      req.on('close', () => watchers.delete(res));
    },
  };
}
