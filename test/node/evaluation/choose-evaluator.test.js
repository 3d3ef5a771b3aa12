// Which evaluator a run gets from its options, asked directly (evolve-workers
// and the queue tests run the evaluators it picks through whole runs).
import { describe, it, expect } from 'vitest';
import { chooseEvaluator, plannedThreads } from '../../../lib/node/evaluation/choose-evaluator.js';
import { createInlineEvaluator } from '../../../lib/run/evaluator.js';
import { resolveConfig, simulationOptions } from '../../../lib/run/config.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { createEngine } from '../../../adapters/box2d-wasm.js';
import { ConfigError } from '../../../lib/support/errors.js';

const model = loadPreset('mudfish');
const simulation = simulationOptions(resolveConfig({ maxSteps: 60 }, { model }));
const base = { model, simulation, populationSize: 4, generations: 3 };

describe('chooseEvaluator', () => {
  it('plans one thread (inline) for an engine object on auto, and never more threads than the population', () => {
    expect(plannedThreads({}, undefined, 20)).toBe(1);
    expect(plannedThreads({}, 'auto', 20)).toBe(1);
    expect(plannedThreads({ specifier: 'box2d-wasm' }, 3, 2)).toBe(2);
    expect(plannedThreads({ specifier: 'box2d-wasm' }, 1, 20)).toBe(1);
  });

  it('evaluates inline on workers: 1, as the inline evaluator does', async () => {
    const engine = await loadEngine('box2d-wasm');
    const chosen = await chooseEvaluator({ ...base, engine, workers: 1 });
    const chromosome = new Array(64).fill(0.5);
    const [got] = await chosen.evaluate([chromosome]);
    const [want] = await createInlineEvaluator(engine, model, simulation).evaluate([chromosome]);
    expect(got.failed).toBeUndefined();
    expect(got.steps).toBeGreaterThan(0);
    expect(got).toEqual(want);
    await chosen.close();
  });

  it('refuses worker threads for an engine object, naming engine and saying to evaluate inline instead', async () => {
    const engine = await createEngine();
    const refused = chooseEvaluator({ ...base, engine, workers: 2 });
    await expect(refused).rejects.toThrow(/or workers: 1 to evaluate inline/);
    await expect(refused).rejects.toThrow(ConfigError);
    await expect(refused).rejects.toMatchObject({ path: 'engine' });
  });

  it('takes a queue over workers, and needs the queue\'s factory to make one', async () => {
    const engine = await loadEngine('box2d-wasm');
    await expect(chooseEvaluator({ ...base, engine, workers: 1, queue: 'redis://127.0.0.1:1' })).rejects.toThrow(/createQueueEvaluator/);
  });
});
