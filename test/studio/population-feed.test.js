// The live population view's feed (lib/node/studio/population-feed.js): a
// real run's genomes, every individual of each generation best first with
// its fitness, that Node re-simulates to the same fitness; nothing encoded
// while nobody watches; the bounds on one event and on the pages fed;
// one-line refusals.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { request } from 'node:http';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { encodeGeneration, POPULATION_FEED } from '../../lib/node/studio/population-feed.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { call, readEvents } from './http.js';

/** The generation reports of a finished run, from its event stream. */
const reportsOf = async (port, id) => (await readEvents(port, id)).filter((e) => e.type === 'generation').map((e) => e.data);

/** Reads a population stream until `count` population events or its end. */
function readPopulation(port, id, count = Infinity) {
  return new Promise((resolve, reject) => {
    let text = '';
    const events = () => text.split('\n\n').filter((b) => b.startsWith('event: ')).map((block) => {
      const [type, data] = block.split('\n').map((l) => l.slice(l.indexOf(':') + 2));
      return { type, data: JSON.parse(data) };
    });
    const req = request({ host: '127.0.0.1', port, path: `/api/runs/${encodeURIComponent(id)}/population` }, (res) => {
      if (res.statusCode !== 200) { reject(new Error(`population: HTTP ${res.statusCode}`)); res.resume(); return; }
      res.on('data', (c) => {
        text += c;
        if (text.endsWith('\n\n') && events().filter((e) => e.type === 'population').length >= count) { req.destroy(); resolve(events()); }
      });
      res.on('end', () => resolve(events()));
    });
    req.on('error', (e) => (e.code === 'ECONNRESET' ? resolve(events()) : reject(e)));
    req.end();
  });
}

describe('the population feed', () => {
  let studio;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-population-')), workers: 1 });
  });
  afterAll(() => studio?.close());

  it('streams each generation’s genomes, best first, with the fitness Node re-simulates them to, and the elite so far', async () => {
    const doc = loadPreset('mudfish').document;
    const options = { generations: 6, seed: 4, populationSize: 12 };
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options } })).json();
    const events = await readPopulation(studio.port, id);
    const generations = events.filter((e) => e.type === 'population').map((e) => e.data);
    expect(events.at(-1)).toEqual({ type: 'done', data: { state: 'finished' } });
    // a page that came in late starts at the latest generation: it gets that one and every later one
    expect(generations.length).toBeGreaterThan(0);
    const numbers = generations.map((g) => g.generation);
    expect(numbers).toEqual([...numbers].sort((a, b) => a - b));
    expect(numbers.at(-1)).toBe(5);
    const last = generations.at(-1);
    // what the generation evaluated: the GA's carried-over elites are not evaluated again (the elite so far stands for them)
    const reports = await reportsOf(studio.port, id);
    expect(last).toMatchObject({ size: reports.at(-1).evaluations, shown: reports.at(-1).evaluations });
    expect(last.size).toBeGreaterThanOrEqual(10);
    expect(last.individuals.map((i) => i.index).sort((a, b) => a - b)).toEqual([...Array(last.size).keys()]);
    const totals = last.individuals.map((i) => i.fitness);
    expect(totals).toEqual([...totals].sort((a, b) => b - a));
    // the genomes are the ones evaluated: the same fitness, to the bit, simulated here
    const engine = await createEngine();
    const model = validateSkeleton(doc);
    const sim = simulationOptions(resolveConfig(options));
    for (const ind of [last.individuals[0], last.individuals.at(-1)]) expect(simulate(engine, model, ind.chromosome, sim).fitness.total).toBe(ind.fitness);
    expect(simulate(engine, model, last.elite.chromosome, sim).fitness.total).toBe(last.elite.fitness);
    expect(last.elite.fitness).toBeGreaterThanOrEqual(totals[0]);
    // a run over keeps its last generation for a page that opens it, then says it is done
    const again = await readPopulation(studio.port, id);
    expect(again.map((e) => e.type)).toEqual(['population', 'done']);
    expect(again[0].data).toEqual(last);
  });

  it('encodes nothing while no page watches', async () => {
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { generations: 5, seed: 1, populationSize: 8 } } })).json();
    await studio.runs.get(id).done;
    expect(studio.runs.get(id).population.encodings).toBe(0);
  });

  it('sends the best individuals that fit in one event, at most 200, and says how many of how many', () => {
    const g = (n, genes) => ({
      generation: 3, chromosomes: Array.from({ length: n }, (_, i) => Array.from({ length: genes }, (__, k) => i + k / 7)),
      results: Array.from({ length: n }, (_, i) => ({ fitness: { total: i } })),
      elite: { generation: 2, chromosome: [1, 2], fitness: { total: 999 } },
    });
    const many = JSON.parse(encodeGeneration(g(500, 10), POPULATION_FEED));
    expect(many).toMatchObject({ size: 500, shown: 200 });
    expect(many.individuals[0]).toMatchObject({ index: 499, fitness: 499 });
    const wide = encodeGeneration(g(100, 2000), { individuals: 200, eventBytes: 200_000 });
    expect(Buffer.byteLength(wide)).toBeLessThanOrEqual(200_000);
    expect(JSON.parse(wide).shown).toBeGreaterThan(0);
    expect(JSON.parse(wide).shown).toBeLessThan(100);
  });

  it('feeds 8 pages a run at once, and refuses a ninth with a one-line 503 until one goes', async () => {
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { generations: 100_000, seed: 1, populationSize: 4 } } })).json();
    const open = [];
    const connect = () => new Promise((resolve, reject) => {
      const req = request({ host: '127.0.0.1', port: studio.port, path: `/api/runs/${encodeURIComponent(id)}/population` }, (res) => {
        if (res.statusCode === 200) { open.push(req); res.once('data', () => resolve(200)); return; }
        let text = '';
        res.on('data', (c) => { text += c; });
        res.on('end', () => resolve({ status: res.statusCode, error: JSON.parse(text).error }));
      });
      req.on('error', reject);
      req.end();
    });
    try {
      for (let k = 0; k < POPULATION_FEED.watchers; k++) expect(await connect()).toBe(200);
      expect(studio.runs.get(id).population.watching).toBe(POPULATION_FEED.watchers);
      expect(await connect()).toEqual({ status: 503, error: '8 pages are watching this run\'s population, as many as the studio feeds at once: close one' });
      open.shift().destroy();
      await expect.poll(() => studio.runs.get(id).population.watching).toBe(POPULATION_FEED.watchers - 1);
      expect(await connect()).toBe(200);
    } finally {
      for (const req of open) req.destroy();
      studio.runs.stop(id);
      await studio.runs.get(id).done;
    }
  });

  it('answers a run it does not know with a one-line 404', async () => {
    const r = await call(studio.port, '/api/runs/nobody/population');
    expect(r.status).toBe(404);
    expect(r.json().error).toMatch(/^no run "nobody"/);
  });
});
