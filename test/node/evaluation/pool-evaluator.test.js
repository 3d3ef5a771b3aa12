// The worker-pool evaluator against the inline one, and its failure paths,
// each caused for real by a deliberately faulty adapter in worker threads.
import { describe, it, expect, beforeAll, afterEach } from 'vitest';
import { mkdtempSync, existsSync, readFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createPoolEvaluator } from '../../../lib/node/evaluation/pool-evaluator.js';
import { maxWorkers } from '../../../lib/node/evaluation/worker-count.js';
import { createInlineEvaluator } from '../../../lib/run/evaluator.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { randomChromosome } from '../../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../../lib/support/random.js';
import { resolveConfig, simulationOptions } from '../../../lib/run/config.js';
import { THROWS, TRAPS, OUT_OF_MEMORY, RUNAWAY, SLOW } from '../../fixtures/faulty-adapter.js';

const FAULTY = fileURLToPath(new URL('../../fixtures/faulty-adapter.js', import.meta.url));
const START_ONCE = fileURLToPath(new URL('../../fixtures/start-once-adapter.js', import.meta.url));
const sim = simulationOptions(resolveConfig({}));
const CRASHED = 'engine-error: faulty adapter: the engine crashed';
const TRAPPED = 'engine-error: RuntimeError: unreachable';

// Environment for the faulty adapter, set before a pool starts (workers copy
// the environment when they are created) and removed after each test.
const env = (vars) => Object.assign(process.env, vars);
afterEach(() => {
  for (const k of Object.keys(process.env)) if (k.startsWith('FAULTY_') || k.startsWith('START_')) delete process.env[k];
});

/** Evaluations per individual, from the faulty adapter's FAULTY_LOG. */
function evaluationCounts(log) {
  const counts = new Map();
  for (const line of readFileSync(log, 'utf8').split('\n').filter(Boolean)) counts.set(line, (counts.get(line) ?? 0) + 1);
  return counts;
}
/** The FAULTY_LOG key of a chromosome: joint 0's limits (genes 1 and 0). */
const key = (c) => `${c[1]} ${c[0]}`;

describe('worker-pool evaluator', () => {
  let engine;
  let faulty;
  let model;
  let chromosomes;
  let expected;
  beforeAll(async () => {
    engine = await loadEngine('box2d-wasm');
    faulty = await loadEngine(FAULTY);
    model = loadPreset('spider');
    const r = createRandom(8);
    chromosomes = Array.from({ length: 24 }, () => randomChromosome(model.joints.length, r));
    expected = await createInlineEvaluator(engine, model, sim).evaluate(chromosomes);
  });

  const withGene = (c, v) => [v, ...c.slice(1)];
  async function withPool(options, fn) {
    const pool = createPoolEvaluator({ engine, model, simulation: sim, ...options });
    try { return await fn(pool); } finally { await pool.close(); }
  }

  it.each([1, 2, 3])('gives exactly the inline results, in input order, on %i workers', async (workers) => {
    await withPool({ workers }, async (pool) => {
      expect(await pool.evaluate(chromosomes.slice(0, 13))).toEqual(expected.slice(0, 13));
      // a second generation on the same, warm workers
      expect(await pool.evaluate(chromosomes.slice(3, 13))).toEqual(expected.slice(3, 13));
    });
  });

  it('marks an individual whose engine throws every time as failed, with its error, and evaluates the rest', async () => {
    const batch = [chromosomes[0], withGene(chromosomes[1], THROWS), chromosomes[2]];
    await withPool({ engine: faulty, workers: 2 }, async (pool) => {
      const [a, bad, c] = await pool.evaluate(batch);
      expect(a).toEqual(expected[0]);
      expect(c).toEqual(expected[2]);
      expect(bad.failed).toBe(CRASHED);
      expect(bad.fitness.total).toBeLessThan(-5000);
      // and the pool still works afterwards
      expect(await pool.evaluate(chromosomes.slice(0, 4))).toEqual(expected.slice(0, 4));
    });
  });

  it('gives the same results as the inline evaluator when the engine throws or the physics explodes', async () => {
    env({ FAULTY_ONE_IN: '4' });
    const inline = await createInlineEvaluator(faulty, model, sim).evaluate(chromosomes);
    const kinds = new Set(inline.map((r) => r.failed));
    expect(kinds).toEqual(new Set([undefined, CRASHED, 'physics-explosion'])); // the case is really there
    await withPool({ engine: faulty, workers: 2 }, async (pool) => {
      expect(await pool.evaluate(chromosomes)).toEqual(inline);
    });
  });

  it.each([['throws', THROWS, CRASHED, 0], ['traps', TRAPS, TRAPPED, 3]])(
    'when the engine %s for one individual, evaluates every other one exactly once and never fails it (2 workers)',
    async (_, gene, error, replaced) => {
      const log = join(mkdtempSync(join(tmpdir(), 'skelevo-count-')), 'evaluations.log');
      env({ FAULTY_LOG: log });
      const bad = 9; // mid-batch: batches of 4 here
      const batch = chromosomes.map((c, i) => (i === bad ? withGene(c, gene) : c));
      await withPool({ engine: faulty, workers: 2 }, async (pool) => {
        const results = await pool.evaluate(batch);
        results.forEach((r, i) => { if (i !== bad) expect(r, `individual ${i}`).toEqual(expected[i]); });
        expect(results[bad].failed).toBe(error);
        // A trap retires its worker each time, and the pool starts another;
        // a throw leaves the engine as it was. (The last replacement may
        // still be loading: wait for it, a while.)
        for (let t = 0; t < 200 && (evaluationCounts(log).get('start') ?? 0) < 2 + replaced; t++) await new Promise((r) => setTimeout(r, 50));
      });
      const counts = evaluationCounts(log);
      batch.forEach((c, i) => { if (i !== bad) expect(counts.get(key(c)), `evaluations of individual ${i}`).toBe(1); });
      expect(counts.get(key(batch[bad]))).toBe(3); // its first run and 2 retries
      expect(counts.get('start')).toBe(2 + replaced);
      expect(counts.size).toBe(batch.length + 1);
    });

  it.each([[0, 1], [2, 3]])('with retries: %i, runs a failing individual %i time(s) in all, on workers and inline', async (retries, runs) => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-retries-'));
    const batch = [chromosomes[0], withGene(chromosomes[1], THROWS)];
    env({ FAULTY_LOG: join(dir, 'pool.log') });
    const pooled = await withPool({ engine: faulty, workers: 2, retries }, (pool) => pool.evaluate(batch));
    env({ FAULTY_LOG: join(dir, 'inline.log') });
    const inline = await createInlineEvaluator(faulty, model, sim, { retries }).evaluate(batch);
    expect(pooled).toEqual(inline);
    expect(pooled[1].failed).toBe(CRASHED);
    for (const log of ['pool.log', 'inline.log']) {
      const counts = evaluationCounts(join(dir, log));
      expect(counts.get(key(batch[1])), log).toBe(runs);
      expect(counts.get(key(batch[0])), log).toBe(1);
    }
  });

  it('inline, stops with a clear error when the engine traps, since it cannot reload a corrupt engine', async () => {
    await expect(createInlineEvaluator(faulty, model, sim).evaluate([chromosomes[0], withGene(chromosomes[1], TRAPS)]))
      .rejects.toThrow('the engine trapped on individual 1 (RuntimeError: unreachable) and may be corrupt; the main thread cannot reload it: evaluate on worker threads (workers >= 2), which replace a trapped engine');
  });

  it('re-runs the batch of a worker killed mid-batch on a fresh worker, losing nothing', async () => {
    const token = mkdtempSync(join(tmpdir(), 'skelevo-crash-'));
    env({ FAULTY_CRASH_ONCE: token, FAULTY_CRASH_AFTER: '2' });
    await withPool({ engine: faulty, workers: 2 }, async (pool) => {
      expect(await pool.evaluate(chromosomes)).toEqual(expected);
    });
    expect(existsSync(join(token, 'crashed'))).toBe(true); // a worker really died
  });

  it('survives a worker that runs out of memory: that individual fails, the others do not', async () => {
    const batch = [withGene(chromosomes[0], OUT_OF_MEMORY), chromosomes[1]];
    await withPool({ engine: faulty, workers: 1, retries: 0, resourceLimits: { maxOldGenerationSizeMb: 32 } }, async (pool) => {
      const [bad, ok] = await pool.evaluate(batch);
      expect(bad.failed).toMatch(/^worker-error: .*out of memory/i);
      expect(ok).toEqual(expected[1]);
    });
  });

  // Eight 150 ms evaluations under a 400 ms limit: counted from when the
  // generation was posted, the last ones would time out (on 2 workers they
  // end at 600 ms, on 1 at 1,200 ms); counted from each one's start, none
  // does. The 250 ms to spare is for a fresh worker's first evaluation,
  // which also compiles box2d-wasm's functions and warms the JIT (20-46 ms
  // here at load 5, measured on a new thread against 1-4 ms warm, and more
  // under heavier load): with 200 ms in a 300 ms limit, a slow evaluation on
  // the worker that replaced the runaway's timed out in two npm test runs.
  // So the runaway comes last, and no slow evaluation runs on its replacement.
  it.each([2, 1])('counts the time limit from when an evaluation starts: eight 150 ms evaluations, a 400 ms limit, %i worker(s): none times out', async (workers) => {
    env({ FAULTY_SLOW_MS: '150' });
    const slowSim = { ...sim, maxSteps: 20 }; // the sleep is nearly all of each evaluation
    const slow = chromosomes.slice(0, 8).map((c) => withGene(c, SLOW));
    const inline = await createInlineEvaluator(faulty, model, slowSim).evaluate(slow);
    const pool = createPoolEvaluator({ engine: faulty, model, simulation: slowSim, workers, evaluationTimeout: 400, retries: 0 });
    try {
      const results = await pool.evaluate(slow);
      expect(results.map((r) => r.failed)).toEqual(slow.map(() => undefined));
      expect(results).toEqual(inline);
      // and a runaway after them is still stopped at its limit
      const [a, b, runaway] = await pool.evaluate([slow[0], slow[1], withGene(chromosomes[8], RUNAWAY)]);
      expect(runaway.failed).toBe('timeout: evaluation took longer than 400 ms');
      expect([a, b]).toEqual([inline[0], inline[1]]);
    } finally {
      await pool.close();
    }
  });

  // Without the abort, the runaway would hold the test for its 120 s limit.
  it('rejects at once when the run is aborted, instead of finishing the generation', { timeout: 15_000 }, async () => {
    const batch = [withGene(chromosomes[0], RUNAWAY), chromosomes[1]];
    await withPool({ engine: faulty, workers: 1, evaluationTimeout: 120_000 }, async (pool) => {
      await pool.evaluate([chromosomes[1]]); // warm, so that the abort comes mid-evaluation
      const ac = new AbortController();
      setTimeout(() => ac.abort(), 200);
      await expect(pool.evaluate(batch, { signal: ac.signal })).rejects.toThrow(/abort/i);
      // an already aborted signal stops it before it starts
      await expect(pool.evaluate(batch, { signal: ac.signal })).rejects.toThrow(/abort/i);
    });
  });

  it('refuses to evaluate when the workers load another engine version than the main thread', async () => {
    const mismatched = await loadEngine(fileURLToPath(new URL('../../fixtures/mismatched-adapter.js', import.meta.url)));
    await withPool({ engine: mismatched, workers: 2 }, async (pool) => {
      await expect(pool.evaluate(chromosomes.slice(0, 2))).rejects.toThrow(
        'worker threads could not start the engine: worker loaded engine box2d-wasm 0.0.0-other (Box2D.wasm), the run uses box2d-wasm 7.0.0 (Box2D.wasm)');
    });
  });

  it('stops with a clear error, and does not crash, when replacement workers cannot start the engine', async () => {
    const slots = mkdtempSync(join(tmpdir(), 'skelevo-start-once-'));
    env({ START_ONCE: slots, START_LOADS: '2' });
    const startOnce = await loadEngine(START_ONCE);
    // Which of the two clear messages comes depends on timing: a lane that
    // went idle between the generations has returned its thread, and the
    // next generation's thread is then a fresh start rather than a replacement.
    const message = /^(a worker thread failed outside any evaluation \(a replacement starting the engine\), so the pool cannot go on|worker threads could not start the engine): start-once adapter: the engine starts only once$/;
    await withPool({ engine: startOnce, workers: 2 }, async (pool) => {
      expect(await pool.evaluate(chromosomes.slice(0, 2))).toEqual(expected.slice(0, 2));
      // Both workers trap at once and retire; both replacements fail to
      // start: two errors on the pool, the second long after the start.
      await expect(pool.evaluate([withGene(chromosomes[0], TRAPS), withGene(chromosomes[1], TRAPS)])).rejects.toThrow(message);
      await expect(pool.evaluate(chromosomes.slice(0, 2))).rejects.toThrow(message);
      // the second replacement fails too, inside this test
      await expect.poll(() => readdirSync(slots).filter((f) => f.startsWith('refused-')).length, { timeout: 10_000 }).toBeGreaterThanOrEqual(2);
    });
  });

  it('needs an engine given by name or path, since each worker loads its own', () => {
    const { specifier, ...anonymous } = engine;
    expect(() => createPoolEvaluator({ engine: anonymous, model, simulation: sim, workers: 2 }))
      .toThrow(expect.objectContaining({ name: 'ConfigError', path: 'engine', message: expect.stringMatching(/^worker threads load the engine themselves, so they need its name or module path: .* instead of an engine object$/) }));
  });

  it('rejects an unknown option, naming it and the known ones, and bad values, naming the option', () => {
    const make = (o) => () => createPoolEvaluator({ engine, model, simulation: sim, workers: 1, ...o });
    expect(make({ retry: 1 })).toThrow(expect.objectContaining({
      name: 'ConfigError', path: 'retry',
      message: 'unknown option (known: engine, model, simulation, workers, evaluationTimeout, retries, startupTimeout, resourceLimits, inlineUntilWarm, pool)',
    }));
    expect(make({ retries: -1 })).toThrow(expect.objectContaining({ path: 'retries', message: 'expected an integer >= 0 (re-runs of a failed individual), found -1' }));
    expect(make({ evaluationTimeout: '300' })).toThrow(expect.objectContaining({ path: 'evaluationTimeout', message: 'expected an integer in [1, 86400000] ms, found "300"' }));
    expect(make({ workers: 0 })).toThrow(expect.objectContaining({ path: 'workers', message: 'expected an integer >= 1, found 0' }));
    expect(() => createInlineEvaluator(engine, model, sim, { retries: 1.5 }))
      .toThrow(expect.objectContaining({ name: 'ConfigError', path: 'retries', message: 'expected an integer >= 0 (re-runs of a failed individual), found 1.5' }));
  });

  it(`refuses more worker threads than this machine allows (${maxWorkers()}: the larger of 8 and its cores)`, () => {
    const make = (workers) => () => createPoolEvaluator({ engine, model, simulation: sim, workers });
    expect(make(maxWorkers() + 1)).toThrow(expect.objectContaining({
      name: 'ConfigError', path: 'workers', message: expect.stringMatching(new RegExp(`^expected at most ${maxWorkers()} worker threads on this machine .*, found ${maxWorkers() + 1}$`)),
    }));
    expect(make(999)).toThrow(/at most/);
  });
});
