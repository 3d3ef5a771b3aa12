// Runs whose body evolves with the controller, end to end, on real physics:
// the same elite.json (body and gait) on one worker thread and on two, and
// after a stop and a resume; the elite records the evolved body as its
// skeleton and the drawn one beside it, replays to its fitness and walk
// verdict with nothing new to know, and refuses an edit of one body alone.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { replayElite, judgeWalk } from '../../lib/run/replay.js';
import { parseEliteDocument } from '../../lib/run/elite.js';
import { readRunElites } from '../../lib/node/documents/run-elites.js';
import { readArchiveFile } from '../../lib/node/documents/archive-file.js';
import { FileFormatError } from '../../lib/support/errors.js';
import { BODY_MEASURES } from '../../lib/creature/body.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';

let engine;
beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

const base = { fitness: 'locomotion', locomotion: { seconds: 3 } };
const RUNS = {
  'CMA-ES, the cpg controller and proportions': { ...base, optimizer: 'cmaes', controller: 'cpg', body: 'proportions', seed: 2, evaluations: 36 },
  'the GA, the open loop and symmetric proportions': { ...base, body: 'symmetric-proportions', bodyRange: 0.3, seed: 3, generations: 3, populationSize: 6 },
  'MAP-Elites over a body measure and a gait measure': { ...base, optimizer: 'map-elites', controller: 'cpg', body: 'proportions', seed: 5, evaluations: 30,
    mapElites: { initialEvaluations: 12, descriptor: { names: ['legRatio', 'upright'], ranges: [[0.5, 1.5], [0, 1]], bins: [4, 4] } } },
};

async function run(config, workers, extra = {}) {
  const outDir = extra.outDir ?? mkdtempSync(join(tmpdir(), `skelevo-morphology-${workers}-`));
  const summary = await runEvolution({ run: await prepareRun({ model: loadPreset('human'), engine, config, outDir }), workers, archiveMedia: false, ...extra });
  return { outDir, summary, elite: readFileSync(join(outDir, 'elite.json'), 'utf8') };
}

describe.each(Object.entries(RUNS))('a run with an evolving body: %s', (label, config) => {
  it('gives the same body and gait on 1 and 2 workers, recorded as a skeleton that replays to its fitness and verdict', async () => {
    const one = await run(config, 1);
    const two = await run(config, 2);
    expect(two.elite).toBe(one.elite);
    const doc = JSON.parse(one.elite);
    const human = loadPreset('human');
    expect(doc.drawnSkeleton).toEqual(human.document);
    expect(doc.skeleton).not.toEqual(human.document);
    expect(doc.skeleton.bones.map((b) => b.id)).toEqual(human.document.bones.map((b) => b.id));
    // the body's mode and range are the config's; the elite keeps its genes
    expect(doc.config.body).toBe(config.body);
    expect(Object.keys(doc.body)).toEqual(['genes']);
    const parsed = parseEliteDocument(doc);
    expect(doc.chromosome).toHaveLength(parsed.chromosome.length);
    expect(parsed.drawnModel.mass).toBe(human.mass);
    expect(parsed.model.mass).not.toBe(human.mass);
    const r = replayElite(doc, engine);
    expect(r.differences).toEqual([]);
    expect(judgeWalk(doc, engine)).toEqual(doc.walk);
    // every improved elite of the run, each with its own body: a film shows it change
    const { elites, complete } = readRunElites(one.outDir);
    expect(complete).toBe(true);
    for (const e of elites) expect(replayElite(e.document, engine).differences).toEqual([]);
    expect(new Set(elites.map((e) => JSON.stringify(e.document.skeleton))).size).toBe(elites.length);
  }, 120_000);
});

describe('a MAP-Elites archive over bodies', () => {
  it('places each cell by the evolved body (leg over torso as a share of the drawn), so different bodies fill different columns', async () => {
    const { outDir } = await run(RUNS['MAP-Elites over a body measure and a gait measure'], 1);
    const archive = readArchiveFile(join(outDir, 'archive.json'));
    const human = loadPreset('human');
    // each cell's measure is its own recorded body's
    for (const c of archive.cells) expect(c.descriptor[0]).toBeCloseTo(BODY_MEASURES.legRatio.measure(validateSkeleton(c.elite.skeleton), human), 12);
    expect(new Set(archive.cells.map((c) => c.bin[0])).size).toBeGreaterThan(1);
  }, 120_000);
});

describe('a stopped run with an evolving body, resumed', () => {
  it('ends with the body, elite and generations of the run never stopped', async () => {
    const config = RUNS['CMA-ES, the cpg controller and proportions'];
    const full = await run(config, 1);
    const controller = new AbortController();
    const cut = await run(config, 1, { signal: controller.signal, onGeneration: (g) => { if (g.report.generation === 0) controller.abort(); } });
    expect(cut.summary.stopped).toBe(true);
    const resumed = await runEvolution({ run: await prepareRun({ outDir: cut.outDir, resume: true, engine }), workers: 2 });
    expect(resumed.stopped).toBe(false);
    expect(readFileSync(join(cut.outDir, 'elite.json'), 'utf8')).toBe(full.elite);
    const strip = (dir) => readFileSync(join(dir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => { const { seconds, ...g } = JSON.parse(l); return g; });
    expect(strip(cut.outDir)).toEqual(strip(full.outDir));
  }, 120_000);
});

describe('an elite with an evolved body', () => {
  let doc;
  beforeAll(async () => { doc = JSON.parse((await run({ ...RUNS['the GA, the open loop and symmetric proportions'], generations: 1 }, 1)).elite); }, 60_000);
  const refusal = (d) => { try { parseEliteDocument(d); } catch (e) { return e; } return null; };

  it('is refused when its skeleton is not the body its genes build from the drawn one', () => {
    const edited = structuredClone(doc);
    edited.skeleton.bones[3].width *= 1.01;
    const e = refusal(edited);
    expect(e).toBeInstanceOf(FileFormatError);
    expect(e.path).toBe('skeleton');
  });

  it('is refused without its drawn body, or with body parts under a config whose body is fixed', () => {
    const { drawnSkeleton, ...bare } = structuredClone(doc);
    expect(refusal(bare)?.path).toBe('drawnSkeleton');
    const fixed = structuredClone(doc);
    delete fixed.config.body;
    delete fixed.config.bodyRange;
    expect(refusal(fixed)?.path).toBe('body');
  });
});
