// The studio's server: loopback only, other origins refused, bad input
// rejected with the library's messages, documents beyond the studio's limits
// refused, and runs that outlive their page (the last few finished ones in
// memory). Simulating off the server's thread: simulations.test.js.
import { describe, it, expect, vi, beforeAll, afterAll } from 'vitest';
import { request } from 'node:http';
import { mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { itWith } from '../support/requirements.js';
import { call, peek, readEvents, chainSkeleton, eliteOf } from './http.js';

const KEEP_FINISHED = 2;

describe('studio server', () => {
  let studio;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1, keepFinishedRuns: KEEP_FINISHED });
  });
  afterAll(() => studio.close());

  it('listens on 127.0.0.1 only, on a free port, and serves the page, the shared drawing code and Chart.js', async () => {
    expect(studio.url).toBe(`http://127.0.0.1:${studio.port}/`);
    const page = await call(studio.port, '/');
    expect(page.status).toBe(200);
    expect(page.text).toMatch(/<title>skelevo studio<\/title>/);
    const draw = await call(studio.port, '/lib/render/draw.js');
    expect(draw.text).toBe(readFileSync(new URL('../../lib/render/draw.js', import.meta.url), 'utf8'));
    expect((await call(studio.port, '/vendor/chart.umd.js')).status).toBe(200);
    expect((await call(studio.port, '/studio/../package.json')).status).toBe(404);
  });

  it('refuses requests whose Host or Origin is not this studio (DNS rebinding, cross-site requests)', async () => {
    const badHost = await call(studio.port, '/api/presets', { headers: { host: 'evil.example' } });
    expect(badHost.status).toBe(403);
    expect(badHost.json().error).toMatch(/Host "evil.example" is not this studio/);
    const badOrigin = await call(studio.port, '/api/runs', { method: 'POST', body: {}, headers: { origin: 'http://evil.example' } });
    expect(badOrigin.status).toBe(403);
    const ok = await call(studio.port, '/api/presets', { headers: { origin: `http://localhost:${studio.port}`, host: `localhost:${studio.port}` } });
    expect(ok.status).toBe(200);
    expect(ok.json().map((p) => p.name)).toEqual(['chain', 'human', 'mudfish', 'snake', 'spider', 'strider']);
  });

  it('validates skeletons with the library, giving the CLI’s messages', async () => {
    const doc = loadPreset('mudfish').document;
    expect((await call(studio.port, '/api/validate', { method: 'POST', body: { skeleton: doc } })).json()).toEqual({ ok: true, joints: 3, bones: 4 });
    const bad = { ...doc, bones: [doc.bones[0], { ...doc.bones[1], parent: 'shin' }] };
    expect((await call(studio.port, '/api/validate', { method: 'POST', body: { skeleton: bad } })).json())
      .toEqual({ ok: false, error: 'skeleton: bones[1].parent: unknown bone "shin"' });
  });

  it('rejects a malformed skeleton, bad options and broken JSON with a clear message', async () => {
    const doc = loadPreset('mudfish').document;
    const r1 = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: { ...doc, head: {} }, options: {} } });
    expect(r1.status).toBe(400);
    expect(r1.json().error).toBe('skeleton: head.radius: required field is missing');
    const r2 = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { mutationRate: 7 } } });
    expect(r2.status).toBe(400);
    expect(r2.json().error).toBe('mutationRate: expected a number in [0, 1], found 7');
    // every run evaluates on the studio's one pool of threads
    const r3 = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { workers: 999 } } });
    expect(r3.status).toBe(400);
    expect(r3.json().error).toBe("options.workers: the studio's runs share its pool of worker threads (skelevo studio --workers N): a run cannot ask for threads of its own");
    const r4 = await call(studio.port, '/api/runs', { method: 'POST', body: '{"skeleton": ' });
    expect(r4.status).toBe(400);
    expect(r4.json().error).toBe('request body is not valid JSON');
    // an option named like a property every object has is an unknown option, not a 500
    const proto = await call(studio.port, '/api/runs', { method: 'POST', body: `{"skeleton": ${JSON.stringify(doc)}, "options": {"__proto__": {}}}` });
    expect(proto.status).toBe(400);
    expect(proto.json().error).toMatch(/^__proto__: unknown option \(known: seed, /);
  });

  it('keeps a run going when its page disconnects mid-run, and writes an ordinary run directory', async () => {
    const doc = loadPreset('mudfish').document;
    const { id, dir } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { generations: 25, seed: 2 } } })).json();
    // subscribe, read a little of the event stream, then hang up
    await new Promise((resolve, reject) => {
      const req = request({ host: '127.0.0.1', port: studio.port, path: `/api/runs/${id}/events` }, (res) => {
        expect(res.headers['content-type']).toBe('text/event-stream');
        res.once('data', (chunk) => { expect(String(chunk)).toMatch(/^id: 0\.\d+\.0\nevent: generation\n/); req.destroy(); resolve(); });
      });
      req.on('error', (e) => (e.code === 'ECONNRESET' ? resolve() : reject(e)));
      req.end();
    });
    await studio.runs.get(id).done;
    const summary = (await call(studio.port, `/api/runs/${id}`)).json();
    expect(summary).toMatchObject({ state: 'finished', generations: 25 });
    const lines = readFileSync(join(dir, 'generations.jsonl'), 'utf8').trim().split('\n');
    expect(lines).toHaveLength(25);
    expect(existsSync(join(dir, 'checkpoint.json'))).toBe(true);
    // the events a late page gets are the whole run, from the start
    const late = await new Promise((resolve) => {
      let text = '';
      const req = request({ host: '127.0.0.1', port: studio.port, path: `/api/runs/${id}/events` }, (res) => {
        res.on('data', (c) => { text += c; if (text.includes('event: done')) { req.destroy(); resolve(text); } });
      });
      req.on('error', () => resolve(text));
      req.end();
    });
    expect(late.match(/event: generation/g)).toHaveLength(25);
  });

  itWith(['canvas'], 'replays an imported elite and renders it to a GIF for download', async () => {
    const doc = loadPreset('mudfish').document;
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { generations: 2, seed: 4 } } })).json();
    await studio.runs.get(id).done;
    const elite = studio.runs.get(id).elite(0) ?? studio.runs.get(id).elite(1);
    const replay = (await call(studio.port, '/api/replay', { method: 'POST', body: { elite } })).json();
    expect(replay.matches).toBe(true);
    expect(replay.trajectory.bodies).toHaveLength(5);
    const gif = await new Promise((resolve) => {
      const req = request({ host: '127.0.0.1', port: studio.port, path: '/api/gif', method: 'POST', headers: { 'content-type': 'application/json' } }, (res) => {
        const chunks = [];
        res.on('data', (c) => chunks.push(c));
        res.on('end', () => resolve({ type: res.headers['content-type'], body: Buffer.concat(chunks) }));
      });
      req.end(JSON.stringify({ elite }));
    });
    expect(gif.type).toBe('image/gif');
    expect(gif.body.subarray(0, 6).toString('latin1')).toBe('GIF89a');
    const bad = await call(studio.port, '/api/replay', { method: 'POST', body: { elite: { ...elite, chromosome: [1] } } });
    expect(bad.status).toBe(400);
    expect(bad.json().error).toMatch(/^elite: chromosome: expected 21 genes/);
  });

  it('pauses and resumes a run between generations, and stops it', async () => {
    const doc = loadPreset('mudfish').document;
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { generations: 100000 } } })).json();
    // paused once it has bred: a pause before its first generation would test nothing of "between generations"
    await vi.waitFor(async () => expect((await call(studio.port, `/api/runs/${id}`)).json().generations).toBeGreaterThan(0), { timeout: 60_000, interval: 50 });
    expect((await call(studio.port, `/api/runs/${id}/pause`, { method: 'POST', body: {} })).json().state).toBe('paused');
    const a = (await call(studio.port, `/api/runs/${id}`)).json().generations;
    // a window in which a run not paused would breed more than one more generation
    await new Promise((r) => setTimeout(r, 300));
    const b = (await call(studio.port, `/api/runs/${id}`)).json().generations;
    expect(b - a).toBeLessThanOrEqual(1); // at most the generation under way finished
    expect((await call(studio.port, `/api/runs/${id}/resume`, { method: 'POST', body: {} })).json().state).toBe('running');
    await call(studio.port, `/api/runs/${id}/stop`, { method: 'POST', body: {} });
    await studio.runs.get(id).done;
    expect((await call(studio.port, `/api/runs/${id}`)).json().state).toBe('stopped');
  });

  it('answers 404, not a 500 naming the server’s internals, for a folder under a served root', async () => {
    for (const path of ['/studio/', '/studio//', '/lib/render//', '/lib/render/', '/studio/./']) {
      const r = await call(studio.port, path);
      expect(r.status, path).toBe(404);
      expect(r.json().error, path).toMatch(/^not found: GET /);
      expect(r.text, path).not.toMatch(/EISDIR|internal/);
    }
  });

  it('refuses a request body over 2 MiB with a 413', async () => {
    const big = JSON.stringify({ elite: { pad: 'x'.repeat(2 * 1024 * 1024) } });
    for (const path of ['/api/replay', '/api/runs']) {
      const r = await call(studio.port, path, { method: 'POST', body: big });
      expect(r.status, path).toBe(413);
      expect(r.json().error).toBe('request body too large (2 MiB at most)');
    }
  });

  describe('the studio’s limits on what a document may ask for', () => {
    let engine;
    let elite;
    beforeAll(async () => {
      engine = await loadEngine('box2d-wasm');
      elite = eliteOf(loadPreset('mudfish').document, {}, engine);
    });
    const post = (path, body) => call(studio.port, path, { method: 'POST', body });
    const refusal = async (path, body) => {
      const r = await post(path, body);
      expect(r.status).toBe(400);
      return r.json().error;
    };

    it('refuses an elite asking for more steps than the limit, before simulating it', async () => {
      const huge = { ...elite, config: { ...elite.config, maxSteps: 2 ** 53 } };
      const message = 'elite: config.maxSteps: expected an integer in [1, 1000000], found 9007199254740992';
      expect(await refusal('/api/replay', { elite: huge })).toBe(message);
      expect(await refusal('/api/gif', { elite: huge })).toBe(message);
      expect(studio.simulations.running).toBe(0);
    });

    it('refuses too many bones, solver iterations, simulated seconds or individuals, naming the field and the limit', async () => {
      const many = chainSkeleton(65);
      expect(await refusal('/api/replay', { elite: { ...elite, skeleton: many } }))
        .toBe('elite: skeleton.bones: expected at most 64 bones (the studio\'s limit), found 65');
      expect((await post('/api/validate', { skeleton: many })).json())
        .toEqual({ ok: false, error: 'skeleton: bones: expected at most 64 bones (the studio\'s limit), found 65' });
      expect(await refusal('/api/runs', { skeleton: many, options: {} })).toBe('skeleton: bones: expected at most 64 bones (the studio\'s limit), found 65');
      expect(await refusal('/api/replay', { elite: { ...elite, config: { ...elite.config, velocityIterations: 101 } } }))
        .toBe('elite: config.velocityIterations: expected at most 100 (the studio\'s limit), found 101');
      expect(await refusal('/api/gif', { elite: { ...elite, config: { ...elite.config, timeStep: 1 } } }))
        .toBe('elite: config.maxSteps: expected at most 200 s of simulated time, maxSteps × timeStep (the studio\'s limit), found 1200 × 1 s = 1200 s');
      const doc = loadPreset('mudfish').document;
      expect(await refusal('/api/runs', { skeleton: doc, options: { maxSteps: 12001 } })).toBe('maxSteps: expected at most 12000 steps (the studio\'s limit), found 12001');
      expect(await refusal('/api/runs', { skeleton: doc, options: { populationSize: 1001 } })).toBe('populationSize: expected at most 1000 individuals (the studio\'s limit), found 1001');
    });

    it("answers the issue's 300-byte terrain that killed the server, at once, and keeps answering", async () => {
      const doc = { ...loadPreset('mudfish').document, world: { terrain: { kind: 'hills', start: -1e308 } } };
      const r = await post('/api/validate', { skeleton: doc });
      expect(r.json()).toEqual({ ok: false, error: "skeleton: world.terrain.start: expected a number within ±1000 m (the studio's limit), found -1e308" });
      expect(await refusal('/api/runs', { skeleton: { ...doc, world: { terrain: { kind: 'hills', start: -1e7 } } }, options: {} }))
        .toBe("skeleton: world.terrain.start: expected a number within ±1000 m (the studio's limit), found -1e7");
      expect((await call(studio.port, '/api/presets')).status).toBe(200);
    });

    it('accepts a document at the limits', async () => {
      expect((await post('/api/validate', { skeleton: chainSkeleton(64) })).json()).toEqual({ ok: true, joints: 63, bones: 64 });
      const r = await post('/api/replay', { elite: { ...elite, config: { ...elite.config, maxSteps: 12000, timeStep: 1 / 60 } } });
      expect(r.status).toBe(200);
    });
  });

  describe('event streams', () => {
    let id;
    let all;
    beforeAll(async () => {
      ({ id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { generations: 4, seed: 5 } } })).json());
      all = await readEvents(studio.port, id);
    });

    it('refuses a page of another origin', async () => {
      const r = await peek(studio.port, `/api/runs/${id}/events`, { headers: { origin: 'http://evil.example' } });
      expect(r.status).toBe(403);
      expect(r.type).toMatch(/^application\/json/);
      expect(JSON.parse(r.text).error).toBe('refused: Origin "http://evil.example" is not this studio');
      // and the same stream for this studio's own page
      const own = await peek(studio.port, `/api/runs/${id}/events`, { headers: { origin: `http://127.0.0.1:${studio.port}` } });
      expect([own.status, own.type]).toEqual([200, 'text/event-stream']);
    });

    it('names each event by its cursor, and sends a reconnecting page (Last-Event-ID) only the events after it', async () => {
      // GENERATION.BYTES.BYTES: the generation, and how far into generations.jsonl and elites.jsonl it is
      const ids = all.filter((e) => e.id !== undefined).map((e) => e.id);
      for (const id of ids) expect(id).toMatch(/^\d+\.\d+\.\d+$/);
      expect(new Set(ids).size).toBe(ids.length);
      expect(all.at(-1).type).toBe('done');
      const after = await readEvents(studio.port, id, { headers: { 'last-event-id': all[2].id } });
      expect(after).toEqual(all.slice(3));
      // anything but a cursor into this run's files is a first connection: the whole run
      for (const bad of ['-3', 'x', '', '2', '0.7.0', '999.0.0.0', `0.${10 ** 12}.0`]) expect(await readEvents(studio.port, id, { headers: { 'last-event-id': bad } })).toEqual(all);
    });
  });

  it('reports the run’s goal level (fitnessWeights.goal, or none where the profile scores past it), which the page’s chart draws', async () => {
    const doc = loadPreset('mudfish').document;
    const own = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { generations: 1, fitnessWeights: { goal: 5000 } } } })).json();
    expect(own.goal).toBe(5000);
    const usual = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { generations: 1 } } })).json();
    expect(usual.goal).toBe(100000);
    await Promise.all([own, usual].map((r) => studio.runs.get(r.id).done));
    expect((await call(studio.port, `/api/runs/${own.id}`)).json().goal).toBe(5000);
    // a profile that scores past the goal line (natural pays for surviving) has no level to draw
    const natural = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { generations: 1, fitness: 'natural' } } })).json();
    expect(natural).toMatchObject({ state: 'running', goal: null });
    await studio.runs.get(natural.id).done;
  });

  it(`keeps running runs and the last ${KEEP_FINISHED} finished ones in memory; older ones are read from their directories`, async () => {
    const doc = loadPreset('mudfish').document;
    const start = async (options) => (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options } })).json();
    const going = await start({ generations: 100000 });
    const finished = [];
    for (let i = 0; i <= KEEP_FINISHED; i++) {
      const r = await start({ generations: 1, seed: 10 + i });
      await studio.runs.get(r.id).done;
      finished.push(r);
    }
    const [oldest, ...kept] = finished;
    expect(studio.runs.get(oldest.id)).toBeUndefined();
    const fromDisk = await call(studio.port, `/api/runs/${oldest.id}`);
    expect(fromDisk.status).toBe(200);
    expect(fromDisk.json()).toMatchObject({ id: oldest.id, state: 'finished', generations: 1, planned: 1, live: false, creature: 'mudfish' });
    expect(existsSync(join(oldest.dir, 'elite.json'))).toBe(true);
    // its events are its directory's: the generation, its elite, the end
    expect((await readEvents(studio.port, oldest.id)).map((e) => e.type)).toEqual(['generation', 'elite', 'done']);
    for (const r of kept) expect(studio.runs.get(r.id)).toBeDefined();
    for (const r of kept) expect((await call(studio.port, `/api/runs/${r.id}`)).json().state).toBe('finished');
    expect((await call(studio.port, `/api/runs/${going.id}`)).json().state).toBe('running');
    const missing = await call(studio.port, '/api/runs/no-such-run');
    expect([missing.status, missing.json().error]).toEqual([404, `no run "no-such-run" in ${runsDir}`]);
    await call(studio.port, `/api/runs/${going.id}/stop`, { method: 'POST', body: {} });
    await studio.runs.get(going.id).done;
  }, 60_000);
});
