// Every door to worker threads refuses an engine given as an object with the
// same message: the run's evaluator, the evaluation pool and the studio's
// simulation threads each load the engine on their own threads.
import { describe, it, expect } from 'vitest';
import { threadSpecifier } from '../../../lib/node/evaluation/thread-engine.js';
import { createWorkerPool } from '../../../lib/node/evaluation/worker-pool.js';
import { createSimulationPool } from '../../../lib/node/studio/simulations.js';
import { loadEngine, BUILTIN_ADAPTERS } from '../../../lib/node/engines/engine-loader.js';
import { createEngine } from '../../../adapters/box2d-wasm.js';

const REFUSAL = 'worker threads load the engine themselves, so they need its name or module path: pass engine: "box2d-wasm" '
  + '(or a path, or the result of loadEngine(name or path)) instead of an engine object';
const refused = (message = REFUSAL) => expect.objectContaining({ name: 'ConfigError', path: 'engine', message });

describe('threadSpecifier', () => {
  it('gives the module a worker imports for an engine loaded by name', async () => {
    expect(threadSpecifier(await loadEngine('box2d-wasm'))).toBe(BUILTIN_ADAPTERS['box2d-wasm']);
  });

  it('refuses an engine object, or none, naming engine and what to pass, with what else the caller may do', async () => {
    const engine = await createEngine();
    expect(() => threadSpecifier(engine)).toThrow(refused());
    expect(() => threadSpecifier(undefined)).toThrow(refused());
    expect(() => threadSpecifier(engine, ', or workers: 1 to evaluate inline')).toThrow(refused(`${REFUSAL}, or workers: 1 to evaluate inline`));
  });

  it('is what the evaluation pool and the studio\'s simulation threads say, before any thread starts', async () => {
    const engine = await createEngine();
    expect(() => createWorkerPool({ engine, workers: 1 })).toThrow(refused());
    await expect(createSimulationPool({ engine })).rejects.toThrow(refused());
  });
});
