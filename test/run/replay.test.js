import { describe, it, expect, beforeAll } from 'vitest';
import { evolve } from '../../lib/run/evolve.js';
import { createEliteDocument, parseEliteDocument } from '../../lib/run/elite.js';
import { replayElite, assertReplayMatches } from '../../lib/run/replay.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { VERSION } from '../../lib/support/version.js';

describe('elite documents and replay', () => {
  let engine;
  let doc;
  beforeAll(async () => {
    engine = await createEngine();
    const model = loadPreset('spider');
    const run = await evolve({ model, engine, config: { seed: 5, generations: 5 } });
    // through JSON, exactly as elite.json is written and read
    doc = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: run.elite, config: run.config, engine })));
  });

  it('holds everything needed to replay: skeleton, chromosome, fitness terms, config, engine, versions', () => {
    expect(doc).toMatchObject({
      version: 4, skelevo: VERSION, config: { seed: 5, controller: 'open-loop' },
      engine: { name: 'box2d-wasm', version: expect.any(String), build: 'Box2D.wasm' },
      runtime: { node: process.versions.node, v8: process.versions.v8 },
      skeleton: { name: 'spider' },
    });
    expect(doc.chromosome).toHaveLength(10 * 7);
    expect(Object.keys(doc.fitness).sort()).toEqual(['backtrack', 'distance', 'headContact', 'time', 'total']);
  });

  it('replays to exactly the recorded fitness, every term', () => {
    const r = replayElite(doc, engine);
    expect(r.matches).toBe(true);
    expect(r.result.fitness).toEqual(doc.fitness);
  });

  it('reports a mismatch when the recording does not match the physics', () => {
    const tampered = { ...doc, fitness: { ...doc.fitness, total: doc.fitness.total + 1e-9 } };
    const r = replayElite(tampered, engine);
    expect(r.matches).toBe(false);
    expect(r.differences).toEqual([{ term: 'total', recorded: doc.fitness.total + 1e-9, replayed: doc.fitness.total }]);
  });

  it('rejects malformed elite documents with the file and field named', () => {
    const bad = (patch) => {
      try { parseEliteDocument({ ...doc, ...patch }, { file: 'e.json' }); } catch (e) { return String(e); }
      return 'no error';
    };
    expect(bad({ chromosome: doc.chromosome.slice(1) })).toBe('e.json: chromosome: expected 70 genes (7 for each of 10 joints), found 69');
    expect(bad({ chromosome: [9, ...doc.chromosome.slice(1)] })).toBe('e.json: chromosome[0]: joint 0 maxRotation: expected a number in [0, 3], found 9');
    expect(bad({ version: 7 })).toBe('e.json: version: expected one of 1, 2, 3, 4, found number 7');
    // a version-2 elite repeated its config's controller and seed: it loads, its copy checked against the config
    expect(bad({ version: 2, seed: 5, controller: { kind: 'open-loop', settings: {} } })).toBe('no error');
    expect(bad({ version: 2, seed: 5, controller: { kind: 'cpg', settings: {} } })).toMatch(/^e\.json: controller: the controller \(cpg\) differs from the one its config runs/);
    expect(bad({ skeleton: { ...doc.skeleton, bones: [] } })).toBe('e.json: skeleton.bones: expected at least 2 items, found an array of 0');
    expect(bad({ fitness: { total: 1 } })).toBe('e.json: fitness.distance: required field is missing (a term of the "report" fitness profile)');
    expect(bad({ config: { ...doc.config, seed: -1 } })).toBe('e.json: config.seed: expected a number >= 0, found number -1');
  });

  it('says when a mismatch may come from another V8, whose Math functions may round differently', () => {
    const elsewhere = { ...doc, runtime: { node: '99.0.0', v8: '99.1' }, fitness: { ...doc.fitness, total: doc.fitness.total + 1 } };
    const r = replayElite(elsewhere, engine, { file: 'e.json' });
    expect(r.sameRuntime).toBe(false);
    expect(() => assertReplayMatches(r)).toThrow(new RegExp(`^fitness differs from the recording: total recorded .*\\(it was recorded on Node 99\\.0\\.0 \\(V8 99\\.1\\) and replayed on Node ${process.versions.node.replace(/\./g, '\\.')} `));
    // on this runtime, the same mismatch names no runtime
    const here = replayElite({ ...elsewhere, runtime: doc.runtime }, engine);
    expect(() => assertReplayMatches(here)).toThrow(/^fitness differs from the recording: total recorded [^(]*$/);
    // an exact replay elsewhere is still exact
    expect(replayElite({ ...doc, runtime: { node: '99.0.0', v8: '99.1' } }, engine).matches).toBe(true);
  });
});
