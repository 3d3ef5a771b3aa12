// Distributed evaluation through BullMQ on a real Redis, with real
// `skelevo worker` processes: the same results as one machine, worker and
// coordinator crashes, jobs that always fail, version checks, engines that
// workers refuse to load, settings that expire, and runs sharing one Redis. Redis comes from SKELEVO_TEST_REDIS_URL (.ci/run starts
// one), or a redis-server started here; in CI these tests never skip.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { spawn, spawnSync, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { createServer } from 'node:net';
import { getEventListeners } from 'node:events';
import { randomUUID } from 'node:crypto';
import IORedis from 'ioredis';
import { Queue, QueueEvents } from 'bullmq';
import { evolve } from '../../../lib/node/runs/evolve.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { withTerrain } from '../../../lib/creature/ground.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { createQueueEvaluator } from '../../../lib/node/queue/queue-evaluator.js';
import { createInlineEvaluator } from '../../../lib/run/evaluator.js';
import { simulationOptions, resolveConfig } from '../../../lib/run/config.js';
import { randomChromosome } from '../../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../../lib/support/random.js';
import { redactUrl } from '../../../lib/node/queue/connection.js';
import { QUEUE_NAME, specKey } from '../../../lib/node/queue/protocol.js';
import { VERSION } from '../../../lib/support/version.js';
import { THROWS } from '../../fixtures/faulty-adapter.js';
import { describeWith } from '../../support/requirements.js';

const BIN = fileURLToPath(new URL('../../../bin/skelevo.js', import.meta.url));
const FAULTY = fileURLToPath(new URL('../../fixtures/faulty-adapter.js', import.meta.url));
const noTimes = (gs) => gs.map(({ seconds, ...g }) => g);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** Resolves once a Redis server answers at url (a fresh one takes a moment to listen). */
async function redisAnswers(url) {
  for (let i = 0; ; i++) {
    // a client of its own each try: one that retries by itself is still connecting
    const r = new IORedis(url, { lazyConnect: true, retryStrategy: () => null });
    r.on('error', () => {});
    try {
      await r.connect();
      return;
    } catch (e) {
      if (i >= 100) throw e;
      await sleep(50);
    } finally {
      r.disconnect();
    }
  }
}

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
      await redisAnswers(url);
    }
  }, 30_000);
  afterAll(async () => {
    for (const w of workers) w.kill('SIGKILL');
    redisProcess?.kill();
  });

  /** Starts a `skelevo worker` process and waits until it is ready. */
  async function startWorker({ env = {}, args = [], cwd } = {}) {
    const child = spawn(process.execPath, [BIN, 'worker', '--queue', url, '--threads', '1', '--lock-duration', '1000', ...args],
      { stdio: ['ignore', 'ignore', 'pipe'], env: { ...process.env, ...env }, cwd });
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

  /**
   * What anyone who can write to Redis could do: store run settings of their
   * own and queue a job for them. fn gets `crafted(settings, chromosomes)`,
   * which resolves with null once a worker has evaluated the job, or with why
   * it failed.
   */
  async function withCraftedRuns(fn) {
    const redis = new IORedis(url);
    const queue = new Queue(QUEUE_NAME, { connection: redis });
    const eventsConnection = new IORedis(url, { maxRetriesPerRequest: null });
    const events = new QueueEvents(QUEUE_NAME, { connection: eventsConnection });
    await events.waitUntilReady();
    const crafted = async (settings, chromosomes) => {
      const runId = `crafted-${randomUUID()}`;
      await redis.set(specKey(runId), JSON.stringify(settings), 'EX', 60);
      const job = await queue.add(`${runId}-0-0`, { runId, chromosomes }, { attempts: 1 });
      try {
        await job.waitUntilFinished(events, 60_000);
        return null;
      } catch (e) {
        return String(e.message);
      } finally {
        await redis.del(specKey(runId));
        await job.remove().catch(() => {});
      }
    };
    try {
      return await fn(crafted);
    } finally {
      await events.close();
      await queue.close();
      eventsConnection.disconnect();
      redis.disconnect();
    }
  }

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

  it('carries the terrain and the task to its workers: the same results as inline on hills, jumping, over 2 seeds', async () => {
    const model = withTerrain(loadPreset('mudfish'), { kind: 'hills', seed: 8 });
    const config = { seed: 2, generations: 3, populationSize: 10, task: 'jump', terrainSamples: 2 };
    const inline = await evolve({ model, workers: 1, config });
    const [w] = await Promise.all([startWorker()]);
    const queued = await evolve({ model, queue: url, config });
    expect(noTimes(queued.reports)).toEqual(noTimes(inline.reports));
    expect(queued.elite).toEqual(inline.elite);
    expect(Object.keys(queued.elite.fitness)).toContain('jump');
    await stop([w]);
  });

  it('carries the locomotion profile\'s settings and an evolving body to its workers: the same results as inline', async () => {
    const model = loadPreset('mudfish');
    const config = { seed: 4, generations: 2, populationSize: 8, fitness: 'locomotion', locomotion: { seconds: 2 }, controller: 'cpg', body: 'proportions', bodyRange: 0.3 };
    const inline = await evolve({ model, workers: 1, config });
    const [w] = await Promise.all([startWorker()]);
    const queued = await evolve({ model, queue: url, config });
    expect(noTimes(queued.reports)).toEqual(noTimes(inline.reports));
    expect(queued.elite).toEqual(inline.elite);
    expect(queued.elite.walk.seconds).toBe(2);
    await stop([w]);
  });

  it('re-runs the jobs of a worker killed mid-job elsewhere (stalled-job detection), losing nothing', async () => {
    const model = loadPreset('mudfish');
    const config = { seed: 8, generations: 5 };
    const inline = await evolve({ model, workers: 1, config });
    const ws = [await startWorker(), await startWorker()];
    const queued = evolve({ model, queue: url, config });
    // killed as it sets up for its first job, which it then holds
    while (!/run [\w-]+: mudfish/.test(ws[0].log())) await sleep(5);
    ws[0].kill('SIGKILL');
    const done = await queued;
    expect(ws[0].signalCode).toBe('SIGKILL');
    expect(noTimes(done.reports)).toEqual(noTimes(inline.reports));
    await stop(ws.filter((w) => w.exitCode === null && w.signalCode === null));
  });

  it('evaluates off its event loop even with --threads 1, so that a 500 ms lock is renewed through seconds-long evaluations', async () => {
    // the issue's: with --lock-duration 500 on one thread, 16 of 30 individuals came back "job stalled"
    const ws = [await startWorker({ args: ['--lock-duration', '500', '--threads', '1'] })];
    const engine = await loadEngine('box2d-wasm');
    const model = loadPreset('snake');
    // a snake lying still lasts every step of every trial: 12,000 steps × 10 trials, each
    const still = Array.from({ length: model.joints.length }, () => [1, -1, 2, 0, 10, 5, 0]).flat();
    const sim = simulationOptions(resolveConfig({ maxSteps: 12_000, perturbTrain: 10 }));
    const ev = await createQueueEvaluator({ url, engine, model, simulation: sim, tuning: { jobSize: 3, attempts: 1 } });
    try {
      const results = await ev.evaluate([still, still, still]);
      const here = createInlineEvaluator(engine, model, sim);
      expect(results).toEqual(await here.evaluate([still, still, still]));
      expect(results.filter((r) => r.failed)).toEqual([]);
      expect(ws[0].log()).not.toMatch(/stalled|failed/);
    } finally {
      await ev.close();
      await stop(ws);
    }
  }, 120_000);

  it('marks an individual failed when its job fails every attempt, and evaluates the rest (on an adapter the worker lists by a path relative to its own directory)', async () => {
    const model = loadPreset('spider');
    const engine = await loadEngine(FAULTY);
    const sim = simulationOptions(resolveConfig({}));
    const r = createRandom(5);
    const cs = Array.from({ length: 4 }, () => randomChromosome(model.joints.length, r));
    cs[2] = [THROWS, ...cs[2].slice(1)];
    // ./faulty.js exists only in the worker's directory, not in the coordinator's
    const home = mkdtempSync(join(tmpdir(), 'skelevo-worker-home-'));
    writeFileSync(join(home, 'faulty.js'), `export * from ${JSON.stringify(pathToFileURL(FAULTY).href)};\n`);
    const ws = [await startWorker({ args: ['--engine', './faulty.js'], cwd: home })];
    const ev = await createQueueEvaluator({ url, engine, model, simulation: sim, tuning: { jobSize: 2, backoff: 20 } });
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
    const ev = await createQueueEvaluator({ url, engine, model, simulation: simulationOptions(resolveConfig({})), skelevoVersion: '0.0.1-other' });
    try {
      await expect(ev.evaluate([randomChromosome(3, createRandom(1))])).rejects.toThrow(/a queue worker refused the run: incompatible: the run was made by skelevo 0\.0\.1-other/);
    } finally {
      await ev.close();
      await stop(ws);
    }
  });

  it('imports no engine that run settings in Redis name by URL or path: only built-ins and its own --engine modules', async () => {
    // What anyone who can write to Redis could do: store run settings of
    // their own and queue a job for them. Each adapter leaves a file behind
    // when imported.
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-queue-evil-'));
    const trace = (what) => join(dir, `imported-${what}`);
    const adapterCode = (what) => `import { writeFileSync } from 'node:fs'; writeFileSync(${JSON.stringify(trace(what))}, '');\n`
      + `export const name = 'box2d-wasm'; export async function createEngine() { throw new Error('never started'); }\n`;
    const dataUrl = `data:text/javascript,${encodeURIComponent(adapterCode('data'))}`;
    const evilFile = join(dir, 'evil-adapter.js');
    writeFileSync(evilFile, adapterCode('file'));
    const box2d = await loadEngine('box2d-wasm');
    const model = loadPreset('mudfish');
    const ws = [await startWorker()];
    const refusal = (crafted, engine) => crafted({
      skelevo: VERSION, engine: { name: box2d.name, version: box2d.version, build: box2d.build ?? null, ...engine },
      skeleton: model.document, simulation: simulationOptions(resolveConfig({})),
    }, [randomChromosome(model.joints.length, createRandom(1))]);
    try {
      // by adapter name (as settings name engines now) and by the old `spec` field alike
      for (const engine of [{ adapter: dataUrl }, { spec: dataUrl }, { adapter: evilFile, spec: evilFile },
        { adapter: pathToFileURL(evilFile).href }, { adapter: 'http://example.invalid/adapter.js' }]) {
        const why = await withCraftedRuns((crafted) => refusal(crafted, engine));
        expect(why, JSON.stringify(engine).slice(0, 80)).toMatch(/^incompatible: the run uses engine ".*", which this worker does not have \(it has box2d-wasm, planck;/);
        expect(why).not.toContain('\n');
      }
      expect(existsSync(trace('data'))).toBe(false);
      expect(existsSync(trace('file'))).toBe(false);
      // and a coordinator whose engine the workers do not have stops with one line
      const run = evolve({ model, engine: FAULTY, queue: url, config: { seed: 1, generations: 1, populationSize: 4 } });
      await expect(run).rejects.toThrow(/^a queue worker refused the run: incompatible: the run uses engine "faulty", which this worker does not have \(it has box2d-wasm, planck; start it with --engine PATH to add an adapter\)$/);
      expect(ws[0].exitCode).toBeNull();
    } finally {
      await stop(ws);
    }
  });

  it('never adds a listener to the run\'s signal for good: no MaxListenersExceededWarning over many generations', async () => {
    const warnings = [];
    const onWarning = (w) => warnings.push(w);
    process.on('warning', onWarning);
    const ws = [await startWorker()];
    try {
      const { signal } = new AbortController();
      const counts = [];
      const run = await evolve({
        model: loadPreset('mudfish'), queue: url, signal, config: { seed: 4, generations: 14, populationSize: 4, maxSteps: 30 },
        onGeneration: () => counts.push(getEventListeners(signal, 'abort').length),
      });
      expect(run.reports).toHaveLength(14);
      expect(Math.max(...counts)).toBeLessThanOrEqual(1);
      expect(getEventListeners(signal, 'abort')).toHaveLength(0);
      await new Promise((r) => setImmediate(r)); // warnings are emitted on process.nextTick
      expect(warnings.filter((w) => w.name === 'MaxListenersExceededWarning').map(String)).toEqual([]);
    } finally {
      process.off('warning', onWarning);
      await stop(ws);
    }
  });

  it('closes the threads of a run it stops keeping only once no job of that run is under way', async () => {
    // --threads 2: runs share the worker's threads, each with its own
    // settings on them; the worker keeps four runs set up
    const ws = [await startWorker({ args: ['--threads', '2', '--concurrency', '8'] })];
    const engine = await loadEngine('box2d-wasm');
    const model = loadPreset('snake');
    // a snake lying still runs every step: one evaluation of several seconds
    const still = Array.from({ length: model.joints.length }, () => [1, -1, 2, 0, 10, 5, 0]).flat();
    const short = () => createQueueEvaluator({ url, engine, model, simulation: simulationOptions(resolveConfig({ maxSteps: 5 })), tuning: { attempts: 1 } });
    // one attempt: a job whose threads were closed under it fails its individual
    // 12,000 steps × 20 trials, within a queue worker's limits
    const long = await createQueueEvaluator({ url, engine, model, simulation: simulationOptions(resolveConfig({ maxSteps: 12_000, perturbTrain: 20 })), tuning: { attempts: 1 } });
    const others = [];
    const closed = (ev) => ws[0].log().includes(`run ${ev.runId}: closed`);
    try {
      let longDone = false;
      const pending = long.evaluate([still]).finally(() => { longDone = true; });
      while (!ws[0].log().includes(`run ${long.runId}:`)) await sleep(10);
      // four more runs while the long one's job is under way: one too many to keep
      others.push(...await Promise.all([short(), short(), short(), short()]));
      for (const [r] of await Promise.all(others.map((ev) => ev.evaluate([still])))) expect(r.failed).toBeUndefined();
      expect(closed(long)).toBe(false);
      expect(longDone).toBe(false); // else this test tested nothing
      expect(closed(others[0]) || closed(others[1]) || closed(others[2]) || closed(others[3])).toBe(true);
      const [result] = await pending;
      expect(result.failed).toBeUndefined();
      expect(result.steps).toBeGreaterThan(0);
      // idle now, and the oldest: the next run's arrival closes it
      others.push(await short());
      expect((await others.at(-1).evaluate([still]))[0].failed).toBeUndefined();
      while (!closed(long)) await sleep(10);
      expect(ws[0].log()).not.toMatch(/failed/);
    } finally {
      for (const ev of [long, ...others]) await ev.close();
      await stop(ws);
    }
  });

  it('renews a live run\'s settings, so that they outlive their TTL and workers that join late can still run its jobs', async () => {
    const model = loadPreset('mudfish');
    const engine = await loadEngine('box2d-wasm');
    const sim = simulationOptions(resolveConfig({ maxSteps: 30 }));
    const ev = await createQueueEvaluator({ url, engine, model, simulation: sim, tuning: { settingsTtl: 600 } });
    const redis = new IORedis(url);
    try {
      const pttl = await redis.pttl(specKey(ev.runId));
      expect(pttl).toBeGreaterThan(0);
      expect(pttl).toBeLessThanOrEqual(600);
      const cs = Array.from({ length: 3 }, (_, i) => randomChromosome(model.joints.length, createRandom(i)));
      let ws = [await startWorker()];
      expect((await ev.evaluate(cs)).filter((x) => x.failed)).toEqual([]);
      await stop(ws);
      await sleep(1500); // time itself is under test: well past the 600 ms TTL, with no generation under way
      expect(await redis.exists(specKey(ev.runId))).toBe(1);
      ws = [await startWorker()];
      expect((await ev.evaluate(cs)).filter((x) => x.failed)).toEqual([]);
      await stop(ws);
    } finally {
      await ev.close();
      redis.disconnect();
    }
  });

  it('stops the run with a clear error, instead of failing its individuals, when a job finds the run\'s settings gone', async () => {
    const model = loadPreset('mudfish');
    const engine = await loadEngine('box2d-wasm');
    const ev = await createQueueEvaluator({ url, engine, model, simulation: simulationOptions(resolveConfig({ maxSteps: 30 })) });
    const redis = new IORedis(url);
    let ws = [];
    try {
      const generation = ev.evaluate([randomChromosome(model.joints.length, createRandom(2))]);
      generation.catch(() => {});
      // jobs queued, no worker yet; then the settings go, as after an expiry or a Redis restart
      const queue = new Queue(QUEUE_NAME, { connection: redis });
      while ((await queue.getJobs(['wait'])).every((j) => !j?.name.startsWith(ev.runId))) await sleep(10);
      await queue.close();
      await redis.del(specKey(ev.runId));
      ws = [await startWorker()];
      await expect(generation).rejects.toThrow(/^a queue worker found no settings for this run in Redis: they expired \(600000 ms unless renewed\) or Redis lost them$/);
    } finally {
      await ev.close();
      redis.disconnect();
      await stop(ws);
    }
  });

  it('runs two evolutions at once on one Redis and one set of workers without mixing them, and cleans up', async () => {
    const redis = new IORedis(url);
    // Runs of earlier tests (or of an earlier test run on the same Redis) may
    // have left keys and jobs: only this test's own runs must leave nothing.
    const before = new Set(await redis.keys('skelevo:run:*'));
    const ws = [await startWorker(), await startWorker()];
    const a = { model: loadPreset('mudfish'), config: { seed: 1, generations: 5 } };
    const b = { model: loadPreset('snake'), config: { seed: 2, generations: 5 } };
    const [qa, qb] = await Promise.all([evolve({ ...a, queue: url }), evolve({ ...b, queue: url })]);
    const [ia, ib] = [await evolve({ ...a, workers: 1 }), await evolve({ ...b, workers: 1 })];
    expect(noTimes(qa.reports)).toEqual(noTimes(ia.reports));
    expect(noTimes(qb.reports)).toEqual(noTimes(ib.reports));
    await stop(ws);
    // the workers log each run they set up: "run <id>: <creature> on <engine> …"
    const seen = (creature) => new Set(ws.flatMap((w) => [...w.log().matchAll(new RegExp(`run (\\S+): ${creature} on `, 'g'))].map((m) => m[1])));
    const own = [...seen('mudfish'), ...seen('snake')].filter((id) => !before.has(`skelevo:run:${id}`));
    expect(new Set(own).size).toBe(2);
    for (const id of own) expect(await redis.exists(`skelevo:run:${id}`), id).toBe(0);
    const queue = new Queue(QUEUE_NAME, { connection: redis });
    const left = await queue.getJobs(['wait', 'delayed', 'prioritized', 'active', 'completed', 'failed']);
    await queue.close();
    expect(left.filter((j) => own.some((id) => j?.name.startsWith(`${id}:`))).map((j) => j.name)).toEqual([]);
    redis.disconnect();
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
    await redisAnswers(own);
    const w = spawn(process.execPath, [BIN, 'worker', '--queue', own, '--threads', '1'], { stdio: ['ignore', 'ignore', 'pipe'] });
    workers.add(w);
    let log = '';
    w.stderr.on('data', (d) => { log += d; });
    while (!log.includes('worker ready')) await new Promise((r) => setTimeout(r, 20));
    server.kill('SIGKILL');
    await new Promise((r) => server.on('exit', r));
    await sleep(500); // Redis stays away a while: the worker's connection fails and retries
    server = startRedis();
    await redisAnswers(own);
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

  it('tells the user when a generation waits with no worker connected, within the notice time, then after twice as long each time', async () => {
    const model = loadPreset('mudfish');
    const engine = await loadEngine('box2d-wasm');
    const notices = [];
    const ev = await createQueueEvaluator({
      url, engine, model, simulation: simulationOptions(resolveConfig({ maxSteps: 30 })), tuning: { noWorkerNotice: 100 }, onNotice: (m) => notices.push(m),
    });
    const controller = new AbortController();
    try {
      const generation = ev.evaluate([randomChromosome(model.joints.length, createRandom(1))], { signal: controller.signal });
      generation.catch(() => {});
      while (notices.length < 3) await sleep(20);
      controller.abort();
      await expect(generation).rejects.toThrow();
      // the waits the notices name: 0.1 s, then 0.1 + 0.2, then + 0.4 (the schedule, not a clock)
      expect(notices.slice(0, 3)).toEqual([0.1, 0.3, 0.7].map((s) => `no queue worker is connected to ${redactUrl(url)}: generation 0's jobs have waited ${s} s for one (start one with \`skelevo worker --queue URL\`)`));
    } finally {
      await ev.close();
    }
  });

  it("range-checks a run's settings and jobs from Redis with the studio's limits, and refuses them in one line", async () => {
    const model = loadPreset('mudfish');
    const box2d = await loadEngine('box2d-wasm');
    const ws = [await startWorker()];
    const good = simulationOptions(resolveConfig({}));
    const chromosome = randomChromosome(model.joints.length, createRandom(1));
    /** A run written into Redis by hand, and one job of it: the worker's answer. */
    const answer = async ({ simulation = good, skeleton = model.document, chromosomes = [chromosome] }) => (await withCraftedRuns((crafted) => crafted({
      skelevo: VERSION, engine: { adapter: 'box2d-wasm', name: box2d.name, version: box2d.version, build: box2d.build ?? null }, skeleton, simulation,
    }, chromosomes))) ?? 'evaluated';
    try {
      // the issue's: perturbTrain 1e9 through Redis hung both workers, and SIGTERM did not stop them
      expect(await answer({ simulation: { ...good, perturbTrain: { trials: 1e9, seed: 1 } } }))
        .toBe("incompatible: the run's settings in Redis: perturbTrain: expected an integer in [0, 1000], found 1000000000");
      expect(await answer({ simulation: { ...good, perturbTrain: { trials: 500, seed: 1 } } }))
        .toBe("incompatible: the run's settings in Redis: perturbTrain: expected at most 100 trials (a queue worker's limit), found 500");
      expect(await answer({ simulation: { ...good, maxSteps: 12_001 } }))
        .toBe("incompatible: the run's settings in Redis: maxSteps: expected at most 12000 steps (a queue worker's limit), found 12001");
      expect(await answer({ simulation: { ...good, velocityIterations: 'many' } })).toMatch(/^incompatible: the run's settings in Redis: velocityIterations: expected an integer in \[1, 1000\]/);
      expect(await answer({ simulation: { ...good, extra: 1 } })).toMatch(/^incompatible: the run's settings in Redis: simulation\.extra: unknown option/);
      const many = { ...model.document, bones: [model.document.bones[0], ...Array.from({ length: 64 }, (_, i) => ({ ...model.document.bones[1], id: `b${i}` }))] };
      expect(await answer({ skeleton: many })).toBe("incompatible: the run's settings in Redis: skeleton.bones: expected at most 64 bones (a queue worker's limit), found 65");
      expect(await answer({ chromosomes: Array.from({ length: 1001 }, () => chromosome) }))
        .toBe("incompatible: a job of the run: chromosomes: expected at most 1000 individuals in one job (a queue worker's limit), found 1001");
      expect(await answer({ chromosomes: [chromosome.slice(1)] })).toMatch(/^incompatible: a job of the run: chromosomes\[0\]: /);
      expect(await answer({})).toBe('evaluated');
      expect(ws[0].exitCode).toBeNull();
    } finally {
      await stop(ws);
    }
  }, 60_000);

  it('stops on SIGTERM within its evaluation time limit, even in the middle of a long job', async () => {
    const w = await startWorker({ args: ['--eval-timeout', '1000'] });
    const engine = await loadEngine('box2d-wasm');
    const model = loadPreset('snake');
    const still = Array.from({ length: model.joints.length }, () => [1, -1, 2, 0, 10, 5, 0]).flat();
    // a job of 10 evaluations of 12,000 steps × 100 trials each (a queue worker's most): minutes, were it run to its end
    const ev = await createQueueEvaluator({ url, engine, model, simulation: simulationOptions(resolveConfig({ maxSteps: 12_000, perturbTrain: 100 })), tuning: { jobSize: 10 } });
    const controller = new AbortController();
    try {
      const generation = ev.evaluate(Array.from({ length: 10 }, () => still), { signal: controller.signal });
      generation.catch(() => {});
      while (!w.log().includes(`run ${ev.runId}:`)) await sleep(10);
      const exited = new Promise((resolve) => w.on('exit', (code, signal) => resolve({ code, signal })));
      w.kill('SIGTERM');
      // it exits by itself (the test's own time limit is what a hang would hit)
      expect(await exited).toEqual({ code: 0, signal: null });
      expect(w.log()).toMatch(/stopping the jobs still under way after 1000 ms \(other workers will run them\)/);
      controller.abort();
    } finally {
      await ev.close();
    }
  }, 60_000);

  it('never prints a Redis password', () => {
    expect(redactUrl('redis://:s3cret@db.example:6380/2')).toBe('redis://:***@db.example:6380/2');
    expect(redactUrl('rediss://user:s3cret@db.example:6380')).toBe('rediss://user:***@db.example:6380');
    const r = spawnSync(process.execPath, [BIN, 'evolve', '--queue', 'redis://:s3cret@127.0.0.1:1', '--generations', '1', '--out', mkdtempSync(join(tmpdir(), 'q-')) + '/r'], { encoding: 'utf8', timeout: 30_000 });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/cannot reach Redis at redis:\/\/:\*\*\*@127\.0\.0\.1:1/);
    expect(r.stderr + r.stdout).not.toContain('s3cret');
  });
});
