// Determinism of the closed-loop controllers, end to end: a run gives the
// byte-identical elite.json on one worker thread and on two, and the elite
// replays to its recorded fitness, also when every individual is scored over
// disturbed trials. A committed version-1 elite (written before controllers
// existed) still loads as the report's open loop and replays to the bit.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { replayElite } from '../../lib/run/replay.js';
import { parseEliteDocument } from '../../lib/run/elite.js';

let engine;
beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

async function eliteOf(config, workers) {
  const outDir = mkdtempSync(join(tmpdir(), `skelevo-ctrl-${workers}-`));
  await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine, config, outDir }), workers });
  return readFileSync(join(outDir, 'elite.json'), 'utf8');
}

const RUNS = {
  'cpg with the GA': { controller: 'cpg', seed: 4, generations: 3, populationSize: 6, maxSteps: 200 },
  'neural with CMA-ES': { controller: 'neural', neural: { hidden: 2 }, optimizer: 'cmaes', seed: 4, evaluations: 24, maxSteps: 200 },
  'cpg with a reset bone, scored over 2 disturbed trials': { controller: 'cpg', cpg: { resetBone: 'front-fin' }, perturbTrain: 2, seed: 2, generations: 2, populationSize: 6, maxSteps: 240 },
};

describe.each(Object.entries(RUNS))('a run of %s', (label, config) => {
  it('gives the same elite on 1 and 2 workers, which replays to its recorded fitness and records its controller', async () => {
    const one = await eliteOf(config, 1);
    const two = await eliteOf(config, 2);
    expect(two).toBe(one);
    const doc = JSON.parse(one);
    expect(doc.version).toBe(4);
    // the controller is recorded once, in the config
    expect(doc).not.toHaveProperty('controller');
    expect(doc.config.controller).toBe(config.controller);
    expect(parseEliteDocument(doc).controller).toEqual({ kind: config.controller, settings: doc.config[config.controller] });
    const r = replayElite(doc, engine);
    expect(r.differences).toEqual([]);
    expect(r.matches).toBe(true);
  }, 60_000);
});

describe('elite documents across versions', () => {
  const v1 = JSON.parse(readFileSync(new URL('../fixtures/elite-v1.json', import.meta.url), 'utf8'));

  it('loads a committed version-1 elite as the report\'s open loop and replays it to its recorded fitness', () => {
    expect(v1.version).toBe(1);
    expect(v1).not.toHaveProperty('controller');
    const r = replayElite(v1, engine);
    expect(r.elite.controller).toEqual({ kind: 'open-loop', settings: {} });
    expect(r.result.fitness).toEqual(v1.fitness);
    expect(r.matches).toBe(true);
  });

  it('refuses a controller that disagrees with its config, naming the field', () => {
    const doc = { ...v1, version: 2, controller: { kind: 'cpg', settings: {} } };
    expect(() => parseEliteDocument(doc, { file: 'e.json' })).toThrow(expect.objectContaining({ path: 'controller', file: 'e.json' }));
  });
});
