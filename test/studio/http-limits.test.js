// The studio under clients that misbehave, by accident or on purpose: what
// HTTP allows a server to refuse is refused, before the work it would cost
// (a declared 1 GB body is not waited for, a slow client is hung up on), and
// no more runs go at once than the studio allows, on one shared pool of
// threads. Raw sockets, since a well-behaved client cannot send these.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { connect } from 'node:net';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { call } from './http.js';

/**
 * Sends `chunks` on a fresh connection (each string after the one before, a
 * function is awaited in between), and resolves with everything the server
 * sent once it closes the connection.
 */
function raw(port, chunks) {
  return new Promise((resolve, reject) => {
    const socket = connect(port, '127.0.0.1');
    let text = '';
    socket.setEncoding('utf8');
    socket.on('data', (d) => { text += d; });
    socket.on('error', (e) => (e.code === 'ECONNRESET' || e.code === 'EPIPE' ? resolve(text) : reject(e)));
    socket.on('close', () => resolve(text));
    socket.on('connect', async () => {
      for (const c of chunks) {
        if (socket.destroyed) return;
        if (typeof c === 'function') await c(); else socket.write(c);
      }
    });
  });
}
const status = (text) => Number(/^HTTP\/1\.1 (\d{3})/.exec(text)?.[1]);
const never = () => new Promise(() => {});

describe('HTTP hygiene', () => {
  let studio;
  let host;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-http-')), workers: 1, requestTimeout: 600, headersTimeout: 400 });
    host = `127.0.0.1:${studio.port}`;
  });
  afterAll(() => studio?.close());

  it('refuses a request with two Host headers, as nginx does', async () => {
    const text = await raw(studio.port, [`GET / HTTP/1.1\r\nHost: ${host}\r\nHost: evil.example\r\nConnection: close\r\n\r\n`]);
    expect(status(text)).toBe(400);
    expect(text).toMatch(/"error":"refused: a request has exactly one Host header, this one has 2"/);
  });

  it('refuses a declared 1 GB body before a byte of it arrives, and hangs up', async () => {
    // the body is never sent: an answer at all shows that it was not waited for
    const text = await raw(studio.port, [`POST /api/validate HTTP/1.1\r\nHost: ${host}\r\nContent-Type: application/json\r\nContent-Length: 1000000000\r\n\r\n`, never]);
    expect(status(text)).toBe(413);
    expect(text).toMatch(/"error":"request body too large \(2 MiB at most\)"/);
  });

  it('hangs up on a client that sends its body too slowly, or never finishes its headers', async () => {
    const slowBody = await raw(studio.port, [`POST /api/validate HTTP/1.1\r\nHost: ${host}\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{`, never]);
    expect(status(slowBody)).toBe(408);
    const slowHeaders = await raw(studio.port, [`GET / HTTP/1.1\r\nHost: ${host}\r\n`, never]);
    expect(status(slowHeaders)).toBe(408);
    // and still answers everyone else
    expect((await call(studio.port, '/api/presets')).status).toBe(200);
  });

  it('refuses its own options out of range, and a port it cannot listen on, in one line', async () => {
    await expect(startStudio({ port: 0, maxRuns: 0 })).rejects.toThrow(/^expected an integer in \[1, \d+\]/);
    await expect(startStudio({ port: 0, requestTimeout: 2 ** 31 })).rejects.toThrow('expected an integer in [1, 86400000] ms, found 2147483648');
    await expect(startStudio({ port: 99999 })).rejects.toThrow('expected a port in [0, 65535] (0: any free one), found 99999');
    const taken = await startStudio({ port: studio.port }).catch((e) => e);
    expect(String(taken)).toBe(`port: cannot listen on port ${studio.port} of 127.0.0.1: another program listens on it; choose another, or 0 for any free one`);
  });

  it('answers a malformed request in one line of JSON, as every other refusal: a method, a target, a body nested too deep', async () => {
    const error = (text) => JSON.parse(text.slice(text.indexOf('\r\n\r\n') + 4)).error;
    const brew = await raw(studio.port, [`BREW / HTTP/1.1\r\nHost: ${host}\r\n\r\n`]);
    expect([status(brew), error(brew)]).toEqual([400, 'malformed request: not a method this server knows']);
    const chunk = await raw(studio.port, [`POST /api/validate HTTP/1.1\r\nHost: ${host}\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n`]);
    expect([status(chunk), error(chunk)]).toEqual([400, 'malformed request: a chunk of its body has no valid size']);
    // an absolute URL names a host: not this studio's, whatever the Host header says
    const absolute = await raw(studio.port, [`GET http://evil.example/ HTTP/1.1\r\nHost: ${host}\r\nConnection: close\r\n\r\n`]);
    expect([status(absolute), error(absolute)]).toEqual([400, 'refused: a request names a path on this studio, such as /api/runs']);
    const deep = `{"elite": ${'['.repeat(100_000)}${']'.repeat(100_000)}}`;
    const nested = await call(studio.port, '/api/replay', { method: 'POST', body: deep });
    expect([nested.status, nested.json().error]).toEqual([400, "request body: nests arrays and objects more than 64 deep (skelevo's limit): skelevo writes none so deep"]);
    const bom = await call(studio.port, '/api/validate', { method: 'POST', body: `\ufeff${JSON.stringify({ skeleton: loadPreset('mudfish').document })}` });
    expect(bom.json()).toMatchObject({ ok: true });
  });
});

describe('runs at once', () => {
  let studio;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-maxruns-')), workers: 1, maxRuns: 2 });
  });
  afterAll(() => studio?.close());
  const start = (options) => call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { populationSize: 4, ...options } } });

  it('starts at most maxRuns at once, on one shared pool, answers 503 beyond, and has room again once one stops', async () => {
    const a = (await start({ generations: 100_000 })).json();
    const b = (await start({ generations: 100_000, seed: 2 })).json();
    expect([a.state, b.state]).toEqual(['running', 'running']);
    expect(studio.runs.threads).toBe(1); // one pool of one thread, for both
    const refused = await start({ generations: 3 });
    expect(refused.status).toBe(503);
    expect(refused.headers['retry-after']).toBe('10');
    expect(refused.json().error).toBe('the studio is running 2 runs, as many as it runs at once (2): stop one, or wait for one to finish');
    // a stopped run cannot be resumed past the limit either
    await call(studio.port, `/api/runs/${a.id}/stop`, { method: 'POST' });
    await studio.runs.get(a.id).done;
    const c = (await start({ generations: 100_000, seed: 3 })).json();
    expect(c.state).toBe('running');
    const resumed = await call(studio.port, `/api/runs/${a.id}/resume`, { method: 'POST' });
    expect(resumed.status).toBe(503);
    for (const id of [b.id, c.id]) {
      await call(studio.port, `/api/runs/${id}/stop`, { method: 'POST' });
      await studio.runs.get(id).done;
    }
    // with no run going, the pool's threads (and their engines) are let go
    expect(studio.runs.threads).toBe(0);
  }, 60_000);
});
