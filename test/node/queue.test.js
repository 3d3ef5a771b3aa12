// Distributed evaluation through BullMQ on a real Redis, with real
// `skelevo worker` processes: the same results as one machine, worker and
// coordinator crashes, jobs that always fail, version checks, and runs
// sharing one Redis. Redis comes from SKELEVO_TEST_REDIS_URL (.ci/run starts
// one), or a redis-server started here; in CI these tests never skip.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { spawn, spawnSync, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'node:net';
import IORedis from 'ioredis';
import { evolve } from '../../lib/node/evolve.js';
import { loadPreset } from '../../lib/node/presets.js';
import { loadEngine } from '../../lib/node/engine-loader.js';
import { createQueueEvaluator } from '../../lib/node/queue/queue-evaluator.js';
import { simulationOptions, resolveConfig } from '../../lib/config.js';
import { randomChromosome } from '../../lib/chromosome.js';
import { createRandom } from '../../lib/random.js';
import { redactUrl } from '../../lib/node/queue/connection.js';
import { THROWS } from '../fixtures/faulty-adapter.js';
import { describeWith } from '../support/requirements.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const FAULTY = fileURLToPath(new URL('../fixtures/faulty-adapter.js', import.meta.url));
const noTimes = (gs) => gs.map(({ seconds, ...g }) => g);
const freePort = () => new Promise((resolve) => { const s = createServer().listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); }); });

describeWith(['redis'], 'distributed evaluation (BullMQ on Redis)', () => {
  let url;
  let redisProcess;
  const workers = new Set();
  beforeAll(async () => {
    url = process.env.SKELEVO_TEST_REDIS_URL;
    if (!url) {
      const port = await freePort();
      redisProcess = spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], { stdio: 'ignore' });
      url = `redis://127.0.0.1:${port}`;
      const r = new IORedis(url, { lazyConnect: true, retryStrategy: () => 50 });
      r.on('error', () => {});
      for (let i = 0; i < 100; i++) { try { await r.connect(); break; } catch { await new Promise((s) => setTimeout(s, 50)); } }
      r.disconnect();
    }
  }, 30_000);
  afterAll(async () => {
    for (const w of workers) w.kill('SIGKILL');
    redisProcess?.kill();
  });

  /** Starts a `skelevo worker` process and waits until it is ready. */
  async function startWorker(env = {}, extra = []) {
    const child = spawn(process.execPath, [BIN, 'worker', '--queue', url, '--threads', '1', '--lock-duration', '1000', ...extra],
      { stdio: ['ignore', 'ignore', 'pipe'], env: { ...process.env, ...env } });
    workers.add(child);
    child.on('exit', () => workers.delete(child));
    let log = '';
    await new Promise((resolve, reject) => {
      child.stderr.on('data', (d) => { log += d; if (log.includes('worker ready')) resolve(); });
      child.on('exit', (code) => reject(new Error(`worker exited (${code}): ${log}`)));
    });
    child.log = () => log;
    return child;
  }
  const stop = async (children) => Promise.all(children.map((c) => new Promise((r) => { c.on('exit', r); c.kill('SIGTERM'); })));

  it.each([1, 3])('gives byte-identical results to an inline run with %i worker process(es)', async (n) => {
    const model = loadPreset('spider');
    const config = { seed: 3, generations: 6 };
    const inline = await evolve({ model, workers: 1, config });
    const ws = await Promise.all(Array.from({ length: n }, () => startWorker()));
    const queued = await evolve({ model, queue: url, config });
    expect(noTimes(queued.reports)).toEqual(noTimes(inline.reports));
    expect(queued.elite).toEqual(inline.elite);
    await stop(ws);
  });

  it('re-runs the jobs of a worker killed mid-job elsewhere (stalled-job detection), losing nothing', async () => {
    const model = loadPreset('mudfish');
    const config = { seed: 8, generations: 5 };
    const inline = await evolve({ model, workers: 1, config });
    const token = mkdtempSync(join(tmpdir(), 'skelevo-queue-crash-'));
    // with --threads 1 the adapter runs in the worker process itself: its crash kills the process mid-job
    const env = { FAULTY_CRASH_ONCE: token, FAULTY_CRASH_AFTER: '12' };
    const ws = [await startWorker(env), await startWorker(env)];
    const queued = await evolve({ model, engine: FAULTY, queue: url, config });
    expect(existsSync(join(token, 'crashed'))).toBe(true);
    expect(ws.some((w) => w.exitCode === 1)).toBe(true);
    expect(noTimes(queued.reports)).toEqual(noTimes(inline.reports));
    await stop(ws.filter((w) => w.exitCode === null));
  });

  it('marks an individual failed when its job fails every attempt, and evaluates the rest', async () => {
    const model = loadPreset('spider');
    const engine = await loadEngine(FAULTY);
    const sim = simulationOptions(resolveConfig({}));
    const r = createRandom(5);
    const cs = Array.from({ length: 4 }, () => randomChromosome(model.joints.length, r));
    cs[2] = [THROWS, ...cs[2].slice(1)];
    const ws = [await startWorker()];
    const ev = await createQueueEvaluator({ url, engine, engineSpec: FAULTY, model, simulation: sim, tuning: { jobSize: 2, backoff: 20 } });
    try {
      const results = await ev.evaluate(cs);
      expect(results[2].failed).toBe('queue-error: faulty adapter: the engine crashed');
      for (const i of [0, 1, 3]) expect(results[i].failed).toBeUndefined();
    } finally {
      await ev.close();
      await stop(ws);
    }
  });

  it('refuses, with a clear error, a run made by another skelevo version', async () => {
    const model = loadPreset('mudfish');
    const engine = await loadEngine('box2d-wasm');
    const ws = [await startWorker()];
    const ev = await createQueueEvaluator({ url, engine, engineSpec: 'box2d-wasm', model, simulation: simulationOptions(resolveConfig({})), skelevoVersion: '0.0.1-other' });
    try {
      await expect(ev.evaluate([randomChromosome(3, createRandom(1))])).rejects.toThrow(/a queue worker refused the run: incompatible: the run was made by skelevo 0\.0\.1-other/);
    } finally {
      await ev.close();
      await stop(ws);
    }
  });

  it('runs two evolutions at once on one Redis and one set of workers without mixing them, and cleans up', async () => {
    const ws = [await startWorker(), await startWorker()];
    const a = { model: loadPreset('mudfish'), config: { seed: 1, generations: 5 } };
    const b = { model: loadPreset('snake'), config: { seed: 2, generations: 5 } };
    const [qa, qb] = await Promise.all([evolve({ ...a, queue: url }), evolve({ ...b, queue: url })]);
    const [ia, ib] = [await evolve({ ...a, workers: 1 }), await evolve({ ...b, workers: 1 })];
    expect(noTimes(qa.reports)).toEqual(noTimes(ia.reports));
    expect(noTimes(qb.reports)).toEqual(noTimes(ib.reports));
    const redis = new IORedis(url);
    expect(await redis.keys('skelevo:run:*')).toEqual([]);
    expect(await redis.llen('bull:skelevo-evaluate:wait')).toBe(0);
    redis.disconnect();
    await stop(ws);
  });

  it('resumes a coordinator killed mid-run with --queue to the uninterrupted result', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-queue-resume-'));
    const ws = [await startWorker(), await startWorker()];
    const args = ['--preset', 'mudfish', '--generations', '30', '--seed', '6', '--quiet'];
    execFileSync(process.execPath, [BIN, 'evolve', ...args, '--workers', '1', '--out', 'inline'], { cwd, stdio: 'ignore' });
    const child = spawn(process.execPath, [BIN, 'evolve', ...args, '--queue', url, '--out', 'queued'], { cwd, stdio: 'ignore' });
    const file = join(cwd, 'queued', 'generations.jsonl');
    const lines = () => (existsSync(file) ? readFileSync(file, 'utf8').split('\n').filter(Boolean).length : 0);
    while (lines() < 8 && child.exitCode === null) await new Promise((r) => setTimeout(r, 5));
    child.kill('SIGKILL');
    await new Promise((r) => child.on('exit', r));
    expect(lines()).toBeLessThan(30);
    const r = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'queued', '--queue', url, '--quiet'], { cwd, encoding: 'utf8' });
    expect(r.status).toBe(0);
    expect(readFileSync(join(cwd, 'queued', 'elite.json'), 'utf8')).toBe(readFileSync(join(cwd, 'inline', 'elite.json'), 'utf8'));
    const strip = (f) => readFileSync(f, 'utf8').trim().split('\n').map((l) => { const { seconds, ...g } = JSON.parse(l); return JSON.stringify(g); });
    expect(strip(file)).toEqual(strip(join(cwd, 'inline', 'generations.jsonl')));
    await stop(ws);
  });

  it('keeps a worker serving through a Redis restart (it reconnects)', async () => {
    const port = await freePort();
    const own = `redis://127.0.0.1:${port}`;
    const startRedis = () => spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], { stdio: 'ignore' });
    let server = startRedis();
    await new Promise((r) => setTimeout(r, 300));
    const w = spawn(process.execPath, [BIN, 'worker', '--queue', own, '--threads', '1'], { stdio: ['ignore', 'ignore', 'pipe'] });
    workers.add(w);
    let log = '';
    w.stderr.on('data', (d) => { log += d; });
    while (!log.includes('worker ready')) await new Promise((r) => setTimeout(r, 20));
    server.kill('SIGKILL');
    await new Promise((r) => server.on('exit', r));
    await new Promise((r) => setTimeout(r, 500));
    server = startRedis();
    await new Promise((r) => setTimeout(r, 500));
    try {
      const model = loadPreset('mudfish');
      const config = { seed: 2, generations: 2 };
      const queued = await evolve({ model, queue: own, config });
      expect(noTimes(queued.reports)).toEqual(noTimes((await evolve({ model, workers: 1, config })).reports));
      expect(w.exitCode).toBeNull(); // the same worker process, still running
    } finally {
      await stop([w]);
      server.kill();
    }
  });

  it('never prints a Redis password', () => {
    expect(redactUrl('redis://:s3cret@db.example:6380/2')).toBe('redis://:***@db.example:6380/2');
    expect(redactUrl('rediss://user:s3cret@db.example:6380')).toBe('rediss://user:***@db.example:6380');
    const r = spawnSync(process.execPath, [BIN, 'evolve', '--queue', 'redis://:s3cret@127.0.0.1:1', '--generations', '1', '--out', mkdtempSync(join(tmpdir(), 'q-')) + '/r'], { encoding: 'utf8', timeout: 30_000 });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/cannot reach Redis at redis:\/\/:\*\*\*@127\.0\.0\.1:1/);
    expect(r.stderr + r.stdout).not.toContain('s3cret');
  });
});
