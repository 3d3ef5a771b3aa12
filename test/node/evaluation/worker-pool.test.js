// Worker threads kept warm across runs, the calling thread's help while they
// start, and `workers: 'auto'`: each against the inline evaluator, on real
// threads, with the faulty adapter where a fault must be caused.
import { describe, it, expect, beforeAll, afterEach } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir, availableParallelism } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createWorkerPool } from '../../../lib/node/evaluation/worker-pool.js';
import { createPoolEvaluator } from '../../../lib/node/evaluation/pool-evaluator.js';
import { createAutoEvaluator } from '../../../lib/node/evaluation/auto-evaluator.js';
import { autoWorkers, workersFor, checkWorkersOption } from '../../../lib/node/evaluation/worker-count.js';
import { createInlineEvaluator } from '../../../lib/run/evaluator.js';
import { evolve } from '../../../lib/node/runs/evolve.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { randomChromosome } from '../../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../../lib/support/random.js';
import { resolveConfig, simulationOptions } from '../../../lib/run/config.js';
import { TRAPS } from '../../fixtures/faulty-adapter.js';

const FAULTY = fileURLToPath(new URL('../../fixtures/faulty-adapter.js', import.meta.url));
const sim = simulationOptions(resolveConfig({}));
const noTimes = (gs) => gs.map(({ seconds, ...g }) => g);
afterEach(() => {
  for (const k of Object.keys(process.env)) if (k.startsWith('FAULTY_')) delete process.env[k];
});

describe('worker pool, start-up and auto', () => {
  let engine;
  let spider;
  let snake;
  let spiders;
  let snakes;
  let expectedSpiders;
  let expectedSnakes;
  beforeAll(async () => {
    engine = await loadEngine('box2d-wasm');
    spider = loadPreset('spider');
    snake = loadPreset('snake');
    const r = createRandom(21);
    spiders = Array.from({ length: 16 }, () => randomChromosome(spider.joints.length, r));
    snakes = Array.from({ length: 16 }, () => randomChromosome(snake.joints.length, r));
    expectedSpiders = await createInlineEvaluator(engine, spider, sim).evaluate(spiders);
    expectedSnakes = await createInlineEvaluator(engine, snake, sim).evaluate(snakes);
  });

  it('serves several runs at once, and one after another, on the same warm threads', async () => {
    const pool = createWorkerPool({ engine, workers: 2 });
    try {
      const a = createPoolEvaluator({ model: spider, simulation: sim, pool });
      const b = createPoolEvaluator({ engine, model: snake, simulation: sim, pool });
      const [ra, rb] = await Promise.all([a.evaluate(spiders), b.evaluate(snakes)]);
      expect(ra).toEqual(expectedSpiders);
      expect(rb).toEqual(expectedSnakes);
      await a.close(); // an evaluator on a shared pool leaves the threads running
      await b.close();
      const c = createPoolEvaluator({ model: snake, simulation: sim, pool });
      expect(await c.evaluate(snakes.slice(4))).toEqual(expectedSnakes.slice(4));
      // no thread was started again (on a busy machine the second may still be loading)
      expect(pool.warm()).toBeLessThanOrEqual(2);
      await c.close();
    } finally {
      await pool.close();
    }
  });

  it('lets idle lanes return their threads, and starts them again for the next generation', async () => {
    const pool = createWorkerPool({ engine, workers: 2, idleMs: 30 });
    try {
      const ev = createPoolEvaluator({ model: spider, simulation: sim, pool });
      expect(await ev.evaluate(spiders)).toEqual(expectedSpiders);
      const started = pool.stats.lanes; // 2, or more if one ran dry for 30 ms while the other finished
      expect(started).toBeGreaterThanOrEqual(2);
      await expect.poll(() => pool.stats.returned, { timeout: 10_000 }).toBeGreaterThanOrEqual(started); // the lanes park
      expect(await ev.evaluate(spiders.slice(0, 5))).toEqual(expectedSpiders.slice(0, 5));
      expect(pool.stats.lanes).toBeGreaterThanOrEqual(started + 2); // both started again
    } finally {
      await pool.close();
    }
  });

  it('ends an evaluation under way with an error when its pool is closed, instead of waiting for ever', async () => {
    const pool = createWorkerPool({ engine, workers: 1 });
    const ev = createPoolEvaluator({ model: snake, simulation: { ...sim, maxSteps: 100_000 }, pool });
    const still = Array.from({ length: snake.joints.length }, () => [1, -1, 2, 0, 10, 5, 0]).flat();
    const ended = expect(ev.evaluate([still, still])).rejects.toThrow('the worker pool was closed while evaluating');
    await expect.poll(() => pool.warm(), { timeout: 10_000 }).toBe(1); // its thread has the engine: the evaluation is under way
    await pool.close();
    await ended;
  });

  it('refuses options that belong to a shared pool\'s threads, and another engine than theirs', async () => {
    const pool = createWorkerPool({ engine, workers: 1 });
    try {
      expect(() => createPoolEvaluator({ model: spider, simulation: sim, pool, workers: 2 }))
        .toThrow(expect.objectContaining({ name: 'ConfigError', path: 'workers' }));
      const planck = await loadEngine('planck');
      expect(() => createPoolEvaluator({ engine: planck, model: spider, simulation: sim, pool }))
        .toThrow(expect.objectContaining({ name: 'ConfigError', path: 'engine', message: expect.stringMatching(/^the pool's threads run box2d-wasm/) }));
    } finally {
      await pool.close();
    }
  });

  it('evaluates on the calling thread too while the workers start, with the same results', async () => {
    const pool = createPoolEvaluator({ engine, model: spider, simulation: sim, workers: 2, inlineUntilWarm: true });
    try {
      expect(await pool.evaluate(spiders)).toEqual(expectedSpiders);
      // a thread loads box2d-wasm in no less than a tenth of a second, so the
      // calling thread has taken some of the first generation
      expect(pool.stats.inline).toBeGreaterThan(0);
      expect(await pool.evaluate(spiders)).toEqual(expectedSpiders);
    } finally {
      await pool.close();
    }
  });

  it('when the engine traps on the calling thread, stops helping and re-runs that individual on workers, charging nobody else', async () => {
    const log = join(mkdtempSync(join(tmpdir(), 'skelevo-help-trap-')), 'evaluations.log');
    process.env.FAULTY_LOG = log;
    const faulty = await loadEngine(FAULTY);
    const batch = spiders.map((c, i) => (i === 0 ? [TRAPS, ...c.slice(1)] : c));
    const pool = createPoolEvaluator({ engine: faulty, model: spider, simulation: sim, workers: 2, inlineUntilWarm: true });
    try {
      const results = await pool.evaluate(batch);
      expect(pool.stats.inline).toBe(1); // the first individual, and no other after the trap
      expect(results[0].failed).toBe('engine-error: RuntimeError: unreachable');
      results.forEach((r, i) => { if (i > 0) expect(r, `individual ${i}`).toEqual(expectedSpiders[i]); });
    } finally {
      await pool.close();
    }
    const counts = new Map();
    for (const line of readFileSync(log, 'utf8').split('\n').filter((l) => l && l !== 'start')) counts.set(line, (counts.get(line) ?? 0) + 1);
    const key = (c) => `${c[1]} ${c[0]}`;
    expect(counts.get(key(batch[0]))).toBe(3); // once on the calling thread, twice on workers
    batch.slice(1).forEach((c, i) => expect(counts.get(key(c)), `individual ${i + 1}`).toBe(1));
  });

  it('auto: starts workers once the run is long enough, and the run is the inline run', async () => {
    const config = { seed: 7, generations: 6, populationSize: 12 };
    const inline = await evolve({ model: spider, workers: 1, config });
    const simulation = simulationOptions(resolveConfig(config));
    const auto = createAutoEvaluator({ engine, model: spider, simulation, workers: 2, generations: config.generations, startAfterMs: 0 });
    try {
      const run = await evolve({ model: spider, engine, evaluator: auto, config });
      expect(auto.started).toBe(true);
      expect(noTimes(run.reports)).toEqual(noTimes(inline.reports));
      expect(run.elite).toEqual(inline.elite);
    } finally {
      await auto.close();
    }
    const short = createAutoEvaluator({ engine, model: spider, simulation, workers: 2, generations: config.generations, startAfterMs: 60_000 });
    const run = await evolve({ model: spider, engine, evaluator: short, config });
    expect(short.started).toBe(false); // a run this short never pays for its workers
    expect(noTimes(run.reports)).toEqual(noTimes(inline.reports));
    await short.close();
  });

  it('auto: goes back to inline for good when its warm workers are slower than the calling thread alone', async () => {
    // Workers slower by construction: each evaluation on a worker thread
    // first sleeps 20 ms (FAULTY_SLOW_WORKERS), so the comparison must give them up.
    process.env.FAULTY_SLOW_WORKERS = '20';
    const faulty = await loadEngine(FAULTY);
    // long enough that the workers are warm, and judged, however slowly they load
    const config = { seed: 3, generations: 120, populationSize: 6 };
    const simulation = simulationOptions(resolveConfig(config));
    const inline = await evolve({ model: spider, engine: faulty, workers: 1, config });
    const auto = createAutoEvaluator({ engine: faulty, model: spider, simulation, workers: 2, generations: config.generations, startAfterMs: 0 });
    try {
      const run = await evolve({ model: spider, engine: faulty, evaluator: auto, config });
      expect(auto.started).toBe(true);
      expect(auto.mode).toBe('inline again');
      expect(noTimes(run.reports)).toEqual(noTimes(inline.reports));
    } finally {
      await auto.close();
    }
  });

  it('auto: a trap while inline sends the generation to workers instead of stopping the run', async () => {
    const faulty = await loadEngine(FAULTY);
    const batch = spiders.map((c, i) => (i === 3 ? [TRAPS, ...c.slice(1)] : c));
    const auto = createAutoEvaluator({ engine: faulty, model: spider, simulation: sim, workers: 2, generations: 10, startAfterMs: 60_000 });
    try {
      const results = await auto.evaluate(batch);
      expect(auto.started).toBe(true);
      expect(results[3].failed).toBe('engine-error: RuntimeError: unreachable');
      results.forEach((r, i) => { if (i !== 3) expect(r, `individual ${i}`).toEqual(expectedSpiders[i]); });
    } finally {
      await auto.close();
    }
  });

  it('auto picks one worker per core, never more than the population; a count is a count', () => {
    expect(autoWorkers(20, 2)).toBe(2);
    expect(autoWorkers(20, 64)).toBe(20);
    expect(autoWorkers(13, 64)).toBe(13);
    expect(autoWorkers(20, 1)).toBe(1);
    expect(workersFor('auto', 1000)).toBe(availableParallelism());
    expect(workersFor(undefined, 1)).toBe(1);
    expect(workersFor(3, 2)).toBe(2);
    expect(() => checkWorkersOption('fast')).toThrow(expect.objectContaining({ name: 'ConfigError', path: 'workers', message: 'expected an integer >= 1 or "auto", found "fast"' }));
  });
});
