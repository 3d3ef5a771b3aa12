import { describe, it, expect, beforeAll } from 'vitest';
import { evolve, evolveGenerations } from '../lib/evolve.js';
import { loadPreset } from '../lib/node/presets.js';
import { createEngine } from '../adapters/box2d-wasm.js';
import * as exploding from './fixtures/exploding-adapter.js';

const withoutTimes = (reports) => reports.map(({ seconds, ...r }) => r);

describe('evolve', () => {
  let engine;
  let mudfish;
  beforeAll(async () => {
    engine = await createEngine();
    mudfish = loadPreset('mudfish');
  });

  it('improves the elite of a preset over generation 0 within a short run', async () => {
    const run = await evolve({ model: mudfish, engine, config: { seed: 3, generations: 12 } });
    const [first] = run.generations;
    expect(run.generations).toHaveLength(12);
    expect(run.elite.fitness.total).toBeGreaterThan(first.best);
    // the elite never gets worse
    for (let i = 1; i < run.generations.length; i++) {
      expect(run.generations[i].elite).toBeGreaterThanOrEqual(run.generations[i - 1].elite);
    }
  });

  it('gives bit-identical results for the same seed and config, and different ones for another seed', async () => {
    const config = { seed: 11, generations: 6 };
    const a = await evolve({ model: mudfish, engine, config });
    const b = await evolve({ model: mudfish, engine, config });
    expect(withoutTimes(b.generations)).toEqual(withoutTimes(a.generations));
    expect(b.elite).toEqual(a.elite);
    const c = await evolve({ model: mudfish, engine, config: { ...config, seed: 12 } });
    expect(c.elite.chromosome).not.toEqual(a.elite.chromosome);
  });

  it('reports each generation: best, mean and worst of the evaluated, the elite, evaluations', async () => {
    const run = await evolve({ model: mudfish, engine, config: { seed: 1, generations: 3, populationSize: 8, elites: 2 } });
    const [g0, g1] = run.generations;
    expect(g0.evaluations).toBe(8);
    expect(g1.evaluations).toBe(6);
    for (const g of run.generations) {
      expect(g.worst).toBeLessThanOrEqual(g.mean);
      expect(g.mean).toBeLessThanOrEqual(g.best);
      expect(g.best).toBeLessThanOrEqual(g.elite);
      expect(typeof g.goalReached).toBe('boolean');
      expect(g.seconds).toBeGreaterThanOrEqual(0);
    }
    expect(Object.keys(run.elite.fitness).sort()).toEqual(['backtrack', 'distance', 'headContact', 'time', 'total']);
  });

  it('stops at the goal when asked to, and reports the first generation at the goal', async () => {
    const run = await evolve({ model: mudfish, engine, config: { seed: 1, generations: 300, stopAtGoal: true } });
    expect(run.firstGoalGeneration).not.toBeNull();
    expect(run.generations).toHaveLength(run.firstGoalGeneration + 1);
    expect(run.elite.goalReached).toBe(true);
  });

  it('can be stopped with an AbortSignal or by leaving the loop', async () => {
    const controller = new AbortController();
    const run = await evolve({
      model: mudfish, engine, config: { generations: 50 }, signal: controller.signal,
      onGeneration: ({ report }) => { if (report.generation === 2) controller.abort(); },
    });
    expect(run.generations).toHaveLength(3);
    expect(run.stopped).toBe(true);
    let seen = 0;
    for await (const step of evolveGenerations({ model: mudfish, engine, config: { generations: 50 } })) {
      seen = step.report.generation + 1;
      if (seen === 2) break;
    }
    expect(seen).toBe(2);
  });

  it('records failed evaluations and ranks them below every success, without stopping the run', async () => {
    process.env.EXPLODE_AFTER = '1';
    const bad = await exploding.createEngine();
    const run = await evolve({ model: mudfish, engine: bad, config: { seed: 1, generations: 2, populationSize: 4 } });
    delete process.env.EXPLODE_AFTER;
    expect(run.generations).toHaveLength(2);
    expect(run.generations[0].failed).toEqual([0, 1, 2, 3].map((index) => ({ index, error: 'physics-explosion' })));
  });

  it('rejects bad configuration with the field named', async () => {
    await expect(evolve({ model: mudfish, engine, config: { mutationRate: 2 } })).rejects.toThrow(/expected a number in \[0, 1\]/);
    await expect(evolve({ model: mudfish, engine, config: { elites: 20 } })).rejects.toMatchObject({ path: 'elites' });
    await expect(evolve({ model: mudfish, engine, config: { populaton: 20 } })).rejects.toMatchObject({ path: 'populaton' });
  });
});
