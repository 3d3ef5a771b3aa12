// The locomotion profile with every optimizer and every controller, end to
// end: the same elite.json on one worker thread and on two, and after a
// stop and a resume; the elite carries its walk verdict, and replaying it
// reproduces both its fitness and its verdict to the bit.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { replayElite, judgeWalk } from '../../lib/run/replay.js';

let engine;
beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

const base = { fitness: 'locomotion', locomotion: { seconds: 3 } };
const RUNS = {
  'the GA and the report\'s open loop': { ...base, seed: 3, generations: 3, populationSize: 6 },
  'CMA-ES and the cpg controller': { ...base, optimizer: 'cmaes', controller: 'cpg', seed: 2, evaluations: 36 },
  'MAP-Elites and the neural controller': { ...base, optimizer: 'map-elites', controller: 'neural', neural: { hidden: 2 }, seed: 5, evaluations: 30,
    mapElites: { initialEvaluations: 12, descriptor: { names: ['upright', 'tilt'], ranges: [[0, 1], [0, 1]], bins: [4, 4] } } },
};

async function run(config, workers, extra = {}) {
  const outDir = extra.outDir ?? mkdtempSync(join(tmpdir(), `skelevo-locomotion-${workers}-`));
  const summary = await runEvolution({ run: await prepareRun({ model: loadPreset('spider'), engine, config, outDir }), workers, archiveMedia: false, ...extra });
  return { outDir, summary, elite: readFileSync(join(outDir, 'elite.json'), 'utf8') };
}

describe.each(Object.entries(RUNS))('a locomotion run with %s', (label, config) => {
  it('gives the same elite on 1 and 2 workers, judged as a walk, replaying to its fitness and its verdict', async () => {
    const one = await run(config, 1);
    const two = await run(config, 2);
    expect(two.elite).toBe(one.elite);
    const doc = JSON.parse(one.elite);
    expect(doc.config.maxSteps).toBe(180);
    expect(doc.walk.seconds).toBe(3);
    expect(typeof doc.walk.natural).toBe('boolean');
    const r = replayElite(doc, engine);
    expect(r.differences).toEqual([]);
    expect(judgeWalk(doc, engine)).toEqual(doc.walk);
  }, 90_000);
});

describe('a stopped locomotion run, resumed', () => {
  it('ends with the elite and generations of the run never stopped', async () => {
    const config = RUNS['CMA-ES and the cpg controller'];
    const full = await run(config, 1);
    const controller = new AbortController();
    const cut = await run(config, 1, { signal: controller.signal, onGeneration: (g) => { if (g.report.generation === 0) controller.abort(); } });
    expect(cut.summary.stopped).toBe(true);
    const resumed = await runEvolution({ run: await prepareRun({ outDir: cut.outDir, resume: true, engine }), workers: 2 });
    expect(resumed.stopped).toBe(false);
    expect(readFileSync(join(cut.outDir, 'elite.json'), 'utf8')).toBe(full.elite);
    const strip = (dir) => readFileSync(join(dir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => { const { seconds, ...g } = JSON.parse(l); return g; });
    expect(strip(cut.outDir)).toEqual(strip(full.outDir));
  }, 90_000);
});
