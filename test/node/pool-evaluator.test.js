// The worker-pool evaluator against the inline one, and its failure paths,
// each caused for real by a deliberately faulty adapter in worker threads.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createPoolEvaluator } from '../../lib/node/pool-evaluator.js';
import { createInlineEvaluator } from '../../lib/evaluator.js';
import { loadEngine } from '../../lib/node/engine-loader.js';
import { loadPreset } from '../../lib/node/presets.js';
import { randomChromosome } from '../../lib/chromosome.js';
import { createRandom } from '../../lib/random.js';
import { resolveConfig, simulationOptions } from '../../lib/config.js';
import { THROWS, OUT_OF_MEMORY, RUNAWAY } from '../fixtures/faulty-adapter.js';

const FAULTY = fileURLToPath(new URL('../fixtures/faulty-adapter.js', import.meta.url));
const sim = simulationOptions(resolveConfig({}));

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
    chromosomes = Array.from({ length: 13 }, () => randomChromosome(model.joints.length, r));
    expected = await createInlineEvaluator(engine, model, sim).evaluate(chromosomes);
  });

  const withGene = (c, v) => [v, ...c.slice(1)];
  async function withPool(options, fn) {
    const pool = createPoolEvaluator({ engine, model, simulation: sim, ...options });
    try { return await fn(pool); } finally { await pool.close(); }
  }

  it.each([1, 2, 3])('gives exactly the inline results, in input order, on %i workers', async (workers) => {
    await withPool({ workers }, async (pool) => {
      expect(await pool.evaluate(chromosomes)).toEqual(expected);
      // a second generation on the same, warm workers
      expect(await pool.evaluate(chromosomes.slice(3))).toEqual(expected.slice(3));
    });
  });

  it('marks an individual that crashes the engine every time as failed, with its error, and evaluates the rest', async () => {
    const batch = [chromosomes[0], withGene(chromosomes[1], THROWS), chromosomes[2]];
    await withPool({ engine: faulty, workers: 2, batchesPerWorker: 1 }, async (pool) => {
      const [a, bad, c] = await pool.evaluate(batch);
      expect(a).toEqual(expected[0]);
      expect(c).toEqual(expected[2]);
      expect(bad.failed).toBe('worker-error: faulty adapter: the engine crashed');
      expect(bad.fitness.total).toBeLessThan(-5000);
      // and the pool still works afterwards
      expect(await pool.evaluate(chromosomes.slice(0, 4))).toEqual(expected.slice(0, 4));
    });
  });

  it('re-runs the batch of a worker killed mid-batch on a fresh worker, losing nothing', async () => {
    const token = mkdtempSync(join(tmpdir(), 'skelevo-crash-'));
    process.env.FAULTY_CRASH_ONCE = token;
    process.env.FAULTY_CRASH_AFTER = '2';
    try {
      await withPool({ engine: faulty, workers: 2 }, async (pool) => {
        expect(await pool.evaluate(chromosomes)).toEqual(expected);
      });
      expect(existsSync(join(token, 'crashed'))).toBe(true); // a worker really died
    } finally {
      delete process.env.FAULTY_CRASH_ONCE;
      delete process.env.FAULTY_CRASH_AFTER;
    }
  });

  it('survives a worker that runs out of memory: that individual fails, the others do not', async () => {
    const batch = [withGene(chromosomes[0], OUT_OF_MEMORY), chromosomes[1]];
    await withPool({ engine: faulty, workers: 1, retries: 1, resourceLimits: { maxOldGenerationSizeMb: 32 } }, async (pool) => {
      const [bad, ok] = await pool.evaluate(batch);
      expect(bad.failed).toMatch(/^worker-error: .*out of memory/i);
      expect(ok).toEqual(expected[1]);
    });
  });

  it('stops a runaway simulation at the time limit and marks it failed', async () => {
    const batch = [chromosomes[0], withGene(chromosomes[1], RUNAWAY)];
    await withPool({ engine: faulty, workers: 2, retries: 1, evaluationTimeout: 300 }, async (pool) => {
      const t0 = Date.now();
      const [ok, bad] = await pool.evaluate(batch);
      expect(ok).toEqual(expected[0]);
      expect(bad.failed).toBe('timeout: evaluation took longer than 300 ms');
      expect(Date.now() - t0).toBeLessThan(20_000);
    });
  });

  it('rejects at once when the run is aborted, instead of finishing the generation', async () => {
    const batch = [withGene(chromosomes[0], RUNAWAY), chromosomes[1]];
    await withPool({ engine: faulty, workers: 1 }, async (pool) => {
      const ac = new AbortController();
      setTimeout(() => ac.abort(), 200);
      await expect(pool.evaluate(batch, { signal: ac.signal })).rejects.toThrow(/abort/i);
    });
  });

  it('refuses to evaluate when the workers load another engine version than the main thread', async () => {
    const mismatched = await loadEngine(fileURLToPath(new URL('../fixtures/mismatched-adapter.js', import.meta.url)));
    await withPool({ engine: mismatched, workers: 2 }, async (pool) => {
      await expect(pool.evaluate(chromosomes.slice(0, 2))).rejects.toThrow(
        'worker threads could not start the engine: worker loaded engine version "0.0.0-other", the run uses "7.0.0"');
    });
  });

  it('needs an engine given by name or path, since each worker loads its own', () => {
    const { specifier, ...anonymous } = engine;
    expect(() => createPoolEvaluator({ engine: anonymous, model, simulation: sim, workers: 2 }))
      .toThrow(/give it by name or module path/);
    expect(() => createPoolEvaluator({ engine, model, simulation: sim, workers: 0 })).toThrow(/expected an integer >= 1/);
  });
});
