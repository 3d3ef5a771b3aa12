// The run event streams under clients that never read: at most so many per
// run and in all (a 503 beyond, in one line), a history sent a page at a
// time and only once the client took the page before, a client that does not
// take it dropped, and a reading client given every generation once, in
// order, however long the history.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync, cpSync } from 'node:fs';
import { connect } from 'node:net';
import { EventEmitter } from 'node:events';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { createEventStreams } from '../../lib/node/studio/event-streams.js';
import { call, readEvents } from './http.js';
import { runSkelevo as skelevo } from '../support/cli.js';

const GENERATIONS = 60_000;

/** A request for a run's events on a socket that never reads what comes back. */
function neverReads(port, id) {
  const socket = connect(port, '127.0.0.1');
  socket.on('error', () => {});
  socket.pause();
  socket.write(`GET /api/runs/${id}/events HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\n\r\n`);
  return socket;
}

describe('event streams of long histories, under clients that never read', () => {
  let runsDir;
  let studio;
  const streams = () => studio.runs.streams;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-streams-'));
    const r = await skelevo(['evolve', '--preset', 'mudfish', '--generations', '2', '--population', '4', '--workers', '1', '--quiet', '--out', join(runsDir, 'a')]);
    expect(r.status, r.stderr).toBe(0);
    // a long history: 60,000 generations' lines (about 24 MB), more than any socket buffers
    const line = JSON.parse(readFileSync(join(runsDir, 'a', 'generations.jsonl'), 'utf8').split('\n')[0]);
    writeFileSync(join(runsDir, 'a', 'generations.jsonl'), Array.from({ length: GENERATIONS }, (_, g) => `${JSON.stringify({ ...line, generation: g })}\n`).join(''));
    const config = JSON.parse(readFileSync(join(runsDir, 'a', 'config.json'), 'utf8'));
    writeFileSync(join(runsDir, 'a', 'config.json'), JSON.stringify({ ...config, config: { ...config.config, generations: GENERATIONS } }));
    cpSync(join(runsDir, 'a'), join(runsDir, 'b'), { recursive: true });
    studio = await startStudio({ port: 0, runsDir, workers: 1, streams: { perRun: 2, total: 3, drainMs: 1500 } });
  }, 60_000);
  afterAll(() => studio?.close());

  it('serves so many streams of one run and in all, and answers one more with a 503 in one line', async () => {
    const held = [neverReads(studio.port, 'a'), neverReads(studio.port, 'a')];
    await expect.poll(streams).toBe(2);
    const perRun = await call(studio.port, '/api/runs/a/events');
    expect([perRun.status, perRun.json().error]).toEqual([503, '2 pages are reading run "a", as many as the studio serves one run at once: close one']);
    held.push(neverReads(studio.port, 'b'));
    await expect.poll(streams).toBe(3);
    const total = await call(studio.port, '/api/runs/b/events');
    expect([total.status, total.json().error]).toEqual([503, 'the studio is serving 3 event streams, as many as it serves at once: close a page']);
    expect((await call(studio.port, '/')).status).toBe(200);
    for (const s of held) s.destroy();
    await expect.poll(streams).toBe(0);
  });

  it('drops a client that does not take a page of history in time, rather than buffer the rest for it', async () => {
    const socket = neverReads(studio.port, 'a');
    await expect.poll(streams).toBe(1);
    const closed = new Promise((resolve) => socket.on('close', resolve));
    await expect.poll(streams, { timeout: 10_000 }).toBe(0);
    socket.resume(); // what it was sent before it was dropped: far less than the history
    let got = 0;
    socket.on('data', (c) => { got += c.length; });
    await closed;
    expect(got).toBeLessThan(readFileSync(join(runsDir, 'a', 'generations.jsonl')).length / 2);
  }, 30_000);

  it('gives a reading client every generation once, in order, then the end', async () => {
    const events = await readEvents(studio.port, 'b');
    const generations = events.filter((e) => e.type === 'generation').map((e) => e.data.generation);
    expect(generations).toEqual(Array.from({ length: GENERATIONS }, (_, g) => g));
    expect(events.at(-1)).toMatchObject({ type: 'done', data: { state: 'finished', generations: GENERATIONS } });
  }, 60_000);
});

describe('a live stream that falls behind', () => {
  /** A response whose client has not taken `unsent` bytes (Node's ServerResponse keeps that count). */
  const response = (unsent) => Object.assign(new EventEmitter(), {
    writableLength: unsent, writableNeedDrain: false, destroyed: false, written: [],
    writeHead() {}, write(t) { this.written.push(t); return true; }, end() { this.ended = true; }, destroy() { this.destroyed = true; this.emit('close'); },
  });

  it('is dropped, not buffered, once it has more unsent than the bound; one that keeps up gets every event', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-streams-live-'));
    const streams = createEventStreams({ behindBytes: 1000 });
    const run = { id: 'r', dir, announced: () => -1, live: () => true, end: () => null };
    const slow = response(0);
    const quick = response(0);
    streams.open(run, { headers: {} }, slow);
    streams.open(run, { headers: {} }, quick);
    await new Promise((r) => setImmediate(r));
    const event = (g) => ({ id: `${g}.0.0`, type: 'generation', data: { generation: g }, cursor: { generation: g, lines: 0, elites: 0 } });
    streams.announce('r', event(0));
    slow.writableLength = 1001;
    streams.announce('r', event(1));
    expect(slow.destroyed).toBe(true);
    expect(slow.written).toHaveLength(1);
    expect(quick.written.map((t) => /generation":(\d+)/.exec(t)[1])).toEqual(['0', '1']);
    expect(streams.count).toBe(1);
  });
});
