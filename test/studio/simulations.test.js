// The studio simulates on worker threads: while a long replay (or a run's
// generation) simulates, the server goes on answering. Shown by order — a
// second request is answered while the first is still simulating — never by
// timing. The studio here has one simulation thread and room for one waiting
// task, so that "busy" is easy to reach.
import { describe, it, expect, beforeAll, afterAll, vi } from 'vitest';
import { request } from 'node:http';
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { call, chainSkeleton, eliteOf } from './http.js';
import { itWith, itLong } from '../support/requirements.js';
import { TRAPS } from '../fixtures/faulty-adapter.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));

// Legal, and at the studio's limits of steps and solver iterations: about a
// second of simulation where a request takes milliseconds.
const LONG = { maxSteps: 12000, velocityIterations: 100, positionIterations: 100 };

describe('studio simulations off the server thread', () => {
  let studio;
  let engine;
  let long;
  let short;
  const post = (path, body) => call(studio.port, path, { method: 'POST', body });
  const running = (n) => vi.waitFor(() => expect(studio.simulations.running).toBe(n), { timeout: 20_000, interval: 5 });
  beforeAll(async () => {
    engine = await loadEngine('box2d-wasm');
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-sim-')), workers: 1, simulation: { threads: 1, queue: 1 } });
    long = eliteOf(chainSkeleton(24), LONG, engine);
    short = eliteOf(loadPreset('mudfish').document, {}, engine);
  });
  afterAll(() => studio?.close());

  it('answers other requests while a long replay is simulating, and refuses work beyond its queue', async () => {
    let replied = false;
    const replay = post('/api/replay', { elite: long }).then((r) => { replied = true; return r; });
    await running(1);
    const presets = await call(studio.port, '/api/presets');
    expect(presets.status).toBe(200);
    expect(replied).toBe(false);
    expect(studio.simulations.running).toBe(1);

    // one more may wait for the thread; the one after is refused at once
    const waiting = post('/api/replay', { elite: short });
    await running(2);
    const refused = await post('/api/gif', { elite: short });
    expect(refused.status).toBe(503);
    expect(refused.json().error).toBe('the studio is busy: 2 replays or GIFs are running or waiting (2 at most); try again when one finishes');
    expect(replied).toBe(false);

    const r = await replay;
    expect(r.status).toBe(200);
    const body = r.json();
    expect(body.trajectory.steps.at(-1)).toBe(12000); // it did simulate all of it
    expect(body.matches).toBe(false); // the made-up recorded fitness
    expect((await waiting).status).toBe(200);
  }, 60_000);

  it('stops the simulation of a client that hangs up, and goes on with a fresh thread', async () => {
    const req = request({ host: '127.0.0.1', port: studio.port, path: '/api/replay', method: 'POST', headers: { 'content-type': 'application/json' } });
    req.on('error', () => {});
    req.end(JSON.stringify({ elite: long }));
    await running(1);
    const abortedBefore = studio.simulations.aborted;
    req.destroy();
    // with one thread, this waits behind the long replay unless that was stopped
    const next = await post('/api/replay', { elite: short });
    expect(next.status).toBe(200);
    expect(studio.simulations.aborted).toBe(abortedBefore + 1);
  }, 60_000);

  it('refuses a replay, a GIF and a run on walls stacked at one x before any thread builds them, in one line', async () => {
    const walls = { ...short.skeleton, world: { terrain: { kind: 'polyline', points: Array.from({ length: 19_999 }, (_, i) => [5, i % 2 ? 1000 : 0]) } } };
    const elite = { ...short, skeleton: walls };
    const ran = studio.simulations.running;
    for (const [path, body] of [['/api/replay', { elite }], ['/api/gif', { elite }], ['/api/runs', { skeleton: walls, options: {} }]]) {
      const r = await post(path, body);
      expect(r.status, path).toBe(400);
      expect(r.json().error, path).toMatch(/^(elite: skeleton\.|skeleton: )world\.terrain\.points: expected at most 16 segments of ground within 0\.1 m of one x \(the studio's limit\): a body there meets each of them every step, found 20000 at x = 5 in the ground; spread its points out in x, or stack fewer walls at one x$/);
    }
    expect(studio.simulations.running).toBe(ran);
    expect((await post('/api/replay', { elite: short })).status).toBe(200);
  }, 60_000);

  itLong('evaluates a run on a one-thread pool off the server thread too', async () => {
    // the studio's pool has one thread (workers: 1), which every run shares
    const { id } = (await post('/api/runs', { skeleton: chainSkeleton(24), options: { populationSize: 4, generations: 3, maxSteps: 12000 } })).json();
    // On generation 0's event the run is evaluating generation 1: a request
    // sent then is answered before generation 1's event, unless the
    // evaluation holds the server's thread.
    const order = await new Promise((resolve, reject) => {
      const seen = [];
      const req = request({ host: '127.0.0.1', port: studio.port, path: `/api/runs/${id}/events` }, (res) => {
        let text = '';
        res.on('data', (c) => {
          text += c;
          const gens = (text.match(/event: generation/g) ?? []).length;
          if (gens === 1 && !seen.includes('generation 0')) {
            seen.push('generation 0');
            call(studio.port, '/api/presets').then((p) => { seen.push(`presets ${p.status}`); }, reject);
          }
          if (gens === 2) { seen.push('generation 1'); req.destroy(); resolve(seen); }
        });
      });
      req.on('error', (e) => (e.code === 'ECONNRESET' ? undefined : reject(e)));
      req.end();
    });
    expect(order).toEqual(['generation 0', 'presets 200', 'generation 1']);
    await post(`/api/runs/${id}/stop`, {});
    await studio.runs.get(id).done;
  }, 60_000);

  // In its own process: this test process has node-canvas loaded on its main
  // thread (test/support/requirements.js does), which would hide the crash.
  itWith(['canvas'], '`skelevo studio` exits cleanly on Ctrl-C after a GIF was rendered on a simulation thread', async () => {
    const child = spawn(process.execPath, [BIN, 'studio', '--port', '0', '--runs', mkdtempSync(join(tmpdir(), 'skelevo-studio-cli-'))], { stdio: ['ignore', 'pipe', 'pipe'] });
    let stderr = '';
    child.stderr.on('data', (c) => { stderr += c; });
    const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
    const port = await new Promise((resolve, reject) => {
      let out = '';
      child.stdout.on('data', (c) => { out += c; const m = /127\.0\.0\.1:(\d+)/.exec(out); if (m) resolve(Number(m[1])); });
      exited.then(() => reject(new Error(`studio exited before listening: ${stderr}`)));
    });
    const gif = await call(port, '/api/gif', { method: 'POST', body: { elite: short } });
    expect(gif.status).toBe(200);
    expect(gif.raw.subarray(0, 6).toString('latin1')).toBe('GIF89a');
    child.kill('SIGINT');
    expect({ ...(await exited), stderr }).toEqual({ code: 0, signal: null, stderr: '' });
  }, 60_000);
});

// The faulty adapter (test/fixtures/faulty-adapter.js) is box2d-wasm that
// traps, with a real WebAssembly `unreachable`, on an individual whose first
// gene is TRAPS; FAULTY_LOG counts the engines its threads start.
describe('a studio simulation thread whose engine traps', () => {
  const FAULTY = fileURLToPath(new URL('../fixtures/faulty-adapter.js', import.meta.url));
  let studio;
  let log;
  let good;
  let trapping;
  beforeAll(async () => {
    log = join(mkdtempSync(join(tmpdir(), 'skelevo-studio-trap-')), 'engines.log');
    process.env.FAULTY_LOG = log;
    const engine = await loadEngine(FAULTY);
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-trap-runs-')), engine: FAULTY, workers: 1, simulation: { threads: 1, queue: 4 } });
    good = eliteOf(loadPreset('mudfish').document, {}, engine);
    trapping = { ...good, chromosome: [TRAPS, ...good.chromosome.slice(1)] };
  });
  afterAll(async () => {
    await studio?.close();
    delete process.env.FAULTY_LOG;
  });
  const starts = () => readFileSync(log, 'utf8').split('\n').filter((l) => l === 'start').length;

  it('is replaced before its next task: the trap answers 500 in one line, and the replays after it run on a fresh engine', async () => {
    const before = starts();
    // queued behind the trap on the one thread: none of them may run on the trapped engine
    const [trapped, ...after] = await Promise.all([
      call(studio.port, '/api/replay', { method: 'POST', body: { elite: trapping } }),
      ...[1, 2, 3].map(() => call(studio.port, '/api/replay', { method: 'POST', body: { elite: good } })),
    ]);
    expect(trapped.status).toBe(500);
    expect(trapped.json().error).toBe('the physics engine trapped while simulating this elite (its memory may be corrupt): the thread was replaced, and no other request ran on it');
    for (const r of after) {
      expect(r.status).toBe(200);
      expect(r.json().trajectory.steps.length).toBeGreaterThan(1);
    }
    expect(studio.simulations.trapped).toBe(1);
    expect(starts()).toBe(before + 1);
  }, 60_000);
});
