// Every public function that takes an options object refuses a key it does
// not know, naming it and the known ones: a misspelt option is never ignored.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { evolve, runEvolution, prepareRun, simulate, loadPreset, loadEngine, plotGenerations, renderGif, startStudio, startQueueWorker, createPoolEvaluator, createGeneticAlgorithm, resolveConfig } from '../../lib/index.js';

describe('options objects', () => {
  let engine;
  let model;
  beforeAll(async () => {
    engine = await loadEngine('box2d-wasm');
    model = loadPreset('mudfish');
  });

  it.each([
    ['evolve', () => evolve({ model, engine, workers: 1, generation: 3 }), 'generation'],
    ['runEvolution', async () => runEvolution({ run: await prepareRun({ model, engine, outDir: join(mkdtempSync(join(tmpdir(), 'skelevo-opt-')), 'r') }), checkpointevery: 2 }), 'checkpointevery'],
    ['simulate', async () => simulate(engine, model, new Array(21).fill(0), { recordevery: 2 }), 'recordevery'],
    ['plotGenerations', () => plotGenerations([], 'x.png', { colour: 'red' }), 'colour'],
    ['renderGif', () => renderGif({ trajectory: null, name: 'x', fitness: null }, 'x.gif', { widht: 10 }), 'widht'],
    ['startStudio', () => startStudio({ prot: 8080 }), 'prot'],
    ['startQueueWorker', () => startQueueWorker({ url: 'redis://127.0.0.1:1', thread: 2 }), 'thread'],
    ['createPoolEvaluator', async () => createPoolEvaluator({ engine, model, simulation: {}, worker: 2 }), 'worker'],
    ['createGeneticAlgorithm', async () => createGeneticAlgorithm({ jointCount: 3, elite: 2 }), 'elite'],
    ['resolveConfig', async () => resolveConfig({ populaton: 20 }), 'populaton'],
  ])('%s refuses an unknown option with its name', async (_, call, key) => {
    await expect(call()).rejects.toMatchObject({ name: 'ConfigError', path: key, message: expect.stringMatching(/^unknown option \(known: /) });
  });
});
