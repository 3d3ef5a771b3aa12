// How long a run will take: the estimate is the run's own first generation,
// partly evaluated for real and timed, scaled to the run's budget. The clock
// is given, so that what is computed from the times is checked exactly; how
// close an estimate comes to a real run on this machine is the studio's
// benchmark's to say, not a test's.
import { describe, it, expect, beforeAll } from 'vitest';
import { estimateRun, ESTIMATE } from '../../lib/run/estimate.js';
import { createInlineEvaluator } from '../../lib/run/evaluator.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

/** A clock that reads these times (ms), one a call. */
const clock = (...times) => {
  let i = 0;
  return () => times[Math.min(i++, times.length - 1)];
};

describe('estimating a run', () => {
  let engine;
  let model;
  beforeAll(async () => {
    engine = await loadEngine('box2d-wasm');
    model = loadPreset('mudfish');
  });
  const estimate = (options, o = {}) => {
    const config = resolveConfig({ maxSteps: 60, ...options });
    const evaluated = [];
    const inline = createInlineEvaluator(engine, model, simulationOptions(config));
    const evaluator = { evaluate: (cs) => { evaluated.push(cs.length); return inline.evaluate(cs); } };
    return estimateRun({ model, config, evaluator, workers: 1, ...o }).then((e) => ({ e, evaluated }));
  };

  it('warms one round, times the next, and scales the rate to generations × the first generation', async () => {
    // warm-up 0 → 1000 ms, timed 1000 → 3000 ms: 12 evaluations in 2 s
    const { e, evaluated } = await estimate({ populationSize: 10, generations: 20 }, { now: clock(0, 1000, 3000) });
    expect(evaluated).toEqual([1, ESTIMATE.timed]);
    expect(e).toMatchObject({ evaluations: 200, perGeneration: 10, timed: 12, rate: 6, startup: 0, workers: 1, maxSteps: 60 });
    expect(e.seconds).toBe(200 / 6);
  });

  it('counts a cold evaluator\'s start-up, less the warm round\'s own evaluation', async () => {
    const { e } = await estimate({ populationSize: 10, generations: 20 }, { now: clock(0, 1000, 3000), cold: true });
    expect(e.startup).toBe(1 - 1 / 6);
    expect(e.seconds).toBe(1 - 1 / 6 + 200 / 6);
  });

  it('ends at a budget after the generation that reaches it, and never past the generations', async () => {
    expect((await estimate({ populationSize: 10, generations: 20, evaluations: 25 }, { now: clock(0, 0, 1000) })).e.evaluations).toBe(30);
    expect((await estimate({ populationSize: 10, generations: 2, evaluations: 1000 }, { now: clock(0, 0, 1000) })).e.evaluations).toBe(20);
  });

  it('gives the time if every evaluation ran its whole length, from the steps the timed ones took', async () => {
    const { e } = await estimate({ populationSize: 10, generations: 20 }, { now: clock(0, 0, 2000) });
    expect(e.meanSteps).toBeGreaterThan(0);
    expect(e.meanSteps).toBeLessThanOrEqual(60);
    // steps a second as timed: 12 × meanSteps in 2 s
    expect(e.wholeLength).toBeCloseTo((200 * 60) / ((12 * e.meanSteps) / 2), 9);
  });
});
