// Every generation's champion, for the timelapse (lib/node/studio/champions.js):
// a real run's list holds one champion per generation, each the generation's
// best as generations.jsonl reports it and re-simulating to its fitness in
// Node; it pages; it thins to an even share past its bound; after a
// restart the run's champions.jsonl answers with the same champions, and a
// run from before that file with its improved elites from disk.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { createChampions, championsOnDisk } from '../../lib/node/studio/champions.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { call, readEvents } from './http.js';

describe('every generation’s champion', () => {
  let studio;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-champions-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
  });
  afterAll(() => studio?.close());

  it('keeps one champion per generation of a run, its best, re-simulating to its fitness', async () => {
    const doc = loadPreset('mudfish').document;
    const options = { generations: 8, seed: 5, populationSize: 10 };
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options } })).json();
    await studio.runs.get(id).done;
    const reports = (await readEvents(studio.port, id)).filter((e) => e.type === 'generation').map((e) => e.data);
    const r = (await call(studio.port, `/api/runs/${id}/champions?from=0`)).json();
    expect(r.source).toBe('champions');
    expect(r.champions.map((c) => c.generation)).toEqual([0, 1, 2, 3, 4, 5, 6, 7]);
    // each the best its generation evaluated (a GA's carried-over elite is not evaluated again: best ≤ the report's)
    for (const c of r.champions) expect(c.fitness).toBeLessThanOrEqual(reports[c.generation].best);
    expect(r.champions[0].fitness).toBe(reports[0].best);
    const engine = await createEngine();
    const model = validateSkeleton(doc);
    const sim = simulationOptions(resolveConfig(options));
    for (const c of r.champions) expect(simulate(engine, model, c.chromosome, sim).fitness.total).toBe(c.fitness);
    // from a generation on
    expect((await call(studio.port, `/api/runs/${id}/champions?from=5`)).json().champions.map((c) => c.generation)).toEqual([5, 6, 7]);
    expect((await call(studio.port, `/api/runs/${id}/champions?from=x`)).status).toBe(400);
    // after a restart: the same champions, from the run's champions.jsonl, each with its generation's spread
    await studio.close();
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    const again = (await call(studio.port, `/api/runs/${id}/champions?from=0`)).json();
    expect(again.source).toBe('champions');
    expect(again.champions.map(({ generation, fitness, chromosome }) => ({ generation, fitness, chromosome })))
      .toEqual(r.champions.map(({ generation, fitness, chromosome }) => ({ generation, fitness, chromosome })));
    for (const c of again.champions) {
      expect(c.spread.fitness.p100).toBe(c.fitness);
      expect(c.spread.fitness.p0).toBeLessThanOrEqual(c.spread.fitness.p50);
      expect(c.spread.evaluated).toBe(reports[c.generation].evaluations);
    }
    // a run from before champions.jsonl: its improved elites from elites.jsonl, each with its genome
    rmSync(join(runsDir, id, 'champions.jsonl'));
    const disk = championsOnDisk(join(runsDir, id), 0);
    expect(disk.source).toBe('elites');
    expect(disk.champions.length).toBeGreaterThan(0);
    for (const c of disk.champions) expect(simulate(engine, model, c.chromosome, sim).fitness.total).toBe(c.fitness);
    // elites only improve
    for (let i = 1; i < disk.champions.length; i++) expect(disk.champions[i].fitness).toBeGreaterThan(disk.champions[i - 1].fitness);
  }, 60_000);

  it('pages, and past its bound keeps an even share of the whole run', () => {
    const c = createChampions({ max: 8, page: 3 });
    const gen = (generation) => ({ generation, chromosomes: [[generation], [-generation]], results: [{ fitness: { total: generation } }, { fitness: { total: -1 }, failed: 'x' }] });
    for (let g = 0; g < 8; g++) c.add(gen(g));
    expect(c.from(0)).toEqual({ source: 'memory', stride: 1, more: true, champions: [0, 1, 2].map((g) => ({ generation: g, fitness: g, chromosome: [g] })) });
    c.add(gen(8)); // one too many: every other one goes
    expect(c.stride).toBe(2);
    expect(c.size).toBe(5);
    for (let g = 9; g < 40; g++) c.add(gen(g));
    const all = [];
    for (let from = 0, page; (page = c.from(from)).champions.length; from = page.champions.at(-1).generation + 1) all.push(...page.champions.map((x) => x.generation));
    expect(all.length).toBeLessThanOrEqual(8);
    expect(all).toEqual(all.map((_, i) => i * c.stride));
    expect(all.at(-1)).toBeGreaterThan(30 - c.stride);
  });
});
