import { describe, it, expect, beforeAll } from 'vitest';
import { evolve, evolveGenerations, evolveGenerations as coreGenerations } from '../../lib/run/evolve.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import * as exploding from '../fixtures/exploding-adapter.js';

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
    const [first] = run.reports;
    expect(run.reports).toHaveLength(12);
    expect(run.elite.fitness.total).toBeGreaterThan(first.best);
    // the elite never gets worse
    for (let i = 1; i < run.reports.length; i++) {
      expect(run.reports[i].elite).toBeGreaterThanOrEqual(run.reports[i - 1].elite);
    }
  });

  it('gives bit-identical results for the same seed and config, and different ones for another seed', async () => {
    const config = { seed: 11, generations: 6 };
    const a = await evolve({ model: mudfish, engine, config });
    const b = await evolve({ model: mudfish, engine, config });
    expect(withoutTimes(b.reports)).toEqual(withoutTimes(a.reports));
    expect(b.elite).toEqual(a.elite);
    const c = await evolve({ model: mudfish, engine, config: { ...config, seed: 12 } });
    expect(c.elite.chromosome).not.toEqual(a.elite.chromosome);
  });

  it('reports each generation: best, mean and worst of the evaluated, the elite, evaluations', async () => {
    const run = await evolve({ model: mudfish, engine, config: { seed: 1, generations: 3, populationSize: 8, elites: 2 } });
    const [g0, g1] = run.reports;
    expect(g0.evaluations).toBe(8);
    expect(g1.evaluations).toBe(6);
    for (const g of run.reports) {
      expect(g.worst).toBeLessThanOrEqual(g.mean);
      expect(g.mean).toBeLessThanOrEqual(g.best);
      expect(g.best).toBeLessThanOrEqual(g.elite);
      expect(typeof g.goalReached).toBe('boolean');
      expect(g.seconds).toBeGreaterThanOrEqual(0);
    }
    expect(Object.keys(run.elite.fitness).sort()).toEqual(['backtrack', 'distance', 'headContact', 'time', 'total']);
  });

  it('reports each generation\'s spread: percentiles of its scores and of the metres its individuals walked', async () => {
    const run = await evolve({ model: mudfish, engine, config: { seed: 1, generations: 2, populationSize: 8, elites: 2 } });
    for (const g of run.reports) {
      const { score, distance } = g.spread;
      expect(score).toHaveLength(5);
      expect(score[0]).toBeGreaterThanOrEqual(g.worst);
      expect(score[4]).toBeLessThanOrEqual(g.best);
      for (let k = 1; k < 5; k++) expect(score[k]).toBeGreaterThanOrEqual(score[k - 1]);
      expect(distance).toHaveLength(5);
      for (let k = 1; k < 5; k++) expect(distance[k]).toBeGreaterThanOrEqual(distance[k - 1]);
    }
    // metres, not points: a mudfish in a few seconds gets less than its 10 m goal
    expect(Math.abs(run.reports[0].spread.distance[4])).toBeLessThan(10);
    expect(run.reports[0].spread.distance[4]).toBeGreaterThan(run.reports[0].spread.distance[0]);
  });

  it('stops at the goal when asked to, and reports the first generation at the goal', async () => {
    const run = await evolve({ model: mudfish, engine, config: { seed: 1, generations: 300, stopAtGoal: true } });
    expect(run.firstGoalGeneration).not.toBeNull();
    expect(run.reports).toHaveLength(run.firstGoalGeneration + 1);
    expect(run.elite.goalReached).toBe(true);
  });

  it('can be stopped with an AbortSignal or by leaving the loop', async () => {
    const controller = new AbortController();
    const run = await evolve({
      model: mudfish, engine, config: { generations: 50 }, signal: controller.signal,
      onGeneration: ({ report }) => { if (report.generation === 2) controller.abort(); },
    });
    expect(run.reports).toHaveLength(3);
    expect(run.stopped).toBe(true);
    let seen = 0;
    for await (const step of evolveGenerations({ model: mudfish, engine, config: { generations: 50 } })) {
      seen = step.report.generation + 1;
      if (seen === 2) break;
    }
    expect(seen).toBe(2);
  });

  it('records failed evaluations without stopping the run', async () => {
    process.env.EXPLODE_AFTER = '1';
    const bad = await exploding.createEngine();
    const run = await evolve({ model: mudfish, engine: bad, config: { seed: 1, generations: 2, populationSize: 4 } });
    delete process.env.EXPLODE_AFTER;
    expect(run.reports).toHaveLength(2);
    expect(run.reports[0].failed).toEqual([0, 1, 2, 3].map((index) => ({ index, error: 'physics-explosion' })));
  });

  it('ranks a failed evaluation below every successful one of its generation, and never makes it the elite', async () => {
    // Individuals whose first gene is above 1.5 (about half) blow up after 100 steps.
    Object.assign(process.env, { EXPLODE_AFTER: '100', EXPLODE_IF_UPPER_ABOVE: '1.5' });
    const bad = await exploding.createEngine();
    delete process.env.EXPLODE_AFTER;
    delete process.env.EXPLODE_IF_UPPER_ABOVE;
    let mixed = 0;
    for await (const { report, state, elite } of coreGenerations({ model: mudfish, engine: bad, config: { seed: 4, generations: 4, populationSize: 12 } })) {
      const failed = new Set((report.failed ?? []).map((f) => f.index));
      // the evaluated individuals follow the carried elites in the GA's population
      const evaluated = state.population.slice(state.population.length - report.evaluations);
      const ok = evaluated.filter((_, i) => !failed.has(i));
      if (failed.size && ok.length) mixed += 1;
      const worstSuccess = Math.min(...ok.map((ind) => ind.score));
      for (const i of failed) expect(evaluated[i].score).toBeLessThanOrEqual(worstSuccess);
      expect(elite.chromosome[0]).toBeLessThanOrEqual(1.5);
    }
    expect(mixed).toBeGreaterThan(0); // the generations really mixed successes and failures
  });

  it('caps a failure at the worst success even when the failure claims a higher fitness', async () => {
    // The evaluator seam on its own: whatever fitness a failed result carries,
    // selection must not prefer it to a success.
    const terms = (total) => ({ total, distance: total, backtrack: 0, headContact: 0, time: 0 });
    const evaluator = {
      async evaluate(chromosomes) {
        return chromosomes.map((c, i) => (i % 2 ? { fitness: terms(1e9), steps: 1, goalReached: false, headTouched: false, failed: 'worker-error: x' }
          : { fitness: terms(-100 - i), steps: 1, goalReached: false, headTouched: false }));
      },
      async close() {},
    };
    for await (const { report, state, elite } of coreGenerations({ model: mudfish, evaluator, config: { seed: 1, generations: 1, populationSize: 6 } })) {
      const scores = state.population.map((ind) => ind.score);
      expect(scores).toEqual([-100, -104, -102, -104, -104, -104]);
      expect(report.best).toBe(-100);
      expect(elite.fitness.total).toBe(-100);
    }
  });

  it('rejects bad configuration with the field named', async () => {
    await expect(evolve({ model: mudfish, engine, config: { mutationRate: 2 } })).rejects.toThrow(/expected a number in \[0, 1\]/);
    await expect(evolve({ model: mudfish, engine, config: { elites: 20 } })).rejects.toMatchObject({ path: 'elites' });
    await expect(evolve({ model: mudfish, engine, config: { populaton: 20 } })).rejects.toMatchObject({ path: 'populaton' });
    // and unknown options, outside the config too
    await expect(evolve({ model: mudfish, engine, generations: 5 })).rejects.toThrow(/^unknown option \(known: model, engine, config/);
    await expect(evolve({ engine })).rejects.toMatchObject({ path: 'model', message: 'required option is missing' });
  });

  it('is the browser-safe part of Node\'s evolve(): the same options give the same elite, and what needs Node says where it is', async () => {
    const { evolve: nodeEvolve } = await import('../../lib/node/runs/evolve.js');
    const options = { model: mudfish, engine, config: { seed: 4, generations: 3, populationSize: 6, maxSteps: 120 } };
    const core = await evolve(options);
    const node = await nodeEvolve({ ...options, workers: 1 });
    expect(node.elite).toEqual(core.elite);
    await expect(evolve({ ...options, workers: 2 })).rejects.toMatchObject({ path: 'workers', message: expect.stringMatching(/^needs Node: import evolve from "skelevo"/) });
  });
});
