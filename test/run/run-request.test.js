// The Evolve form's population under CMA-ES (issue 35, item 9): the form
// said 20 and the run evaluated CMA-ES's own default λ (16 for the mudfish)
// while config.json recorded 20. The field is λ there: the run evaluates
// what was asked, and config.json records what ran.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { checkRunRequest } from '../../lib/run/run-request.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { call, readEvents } from '../studio/http.js';

describe('the population field under CMA-ES', () => {
  let studio;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-run-request-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
  });
  afterAll(() => studio?.close());

  it('evaluates the population the form asks for, and config.json records it', async () => {
    const doc = loadPreset('mudfish').document;
    const options = { optimizer: 'cmaes', populationSize: 7, generations: 2, seed: 2 };
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options } })).json();
    await studio.runs.get(id).done;
    const reports = (await readEvents(studio.port, id)).filter((e) => e.type === 'generation').map((e) => e.data);
    expect(reports.map((r) => r.evaluations)).toEqual([7, 7]);
    const recorded = JSON.parse(readFileSync(join(runsDir, id, 'config.json'), 'utf8')).config;
    expect(recorded.cmaes.populationSize).toBe(7);
    expect(recorded.populationSize).toBe(7);
  }, 60_000);

  it('leaves a λ given as such, and the GA, as they are', () => {
    const skeleton = loadPreset('mudfish').document;
    expect(checkRunRequest({ skeleton, options: { optimizer: 'cmaes', populationSize: 20, cmaes: { populationSize: 9 } } }).config.cmaes.populationSize).toBe(9);
    expect(checkRunRequest({ skeleton, options: { optimizer: 'ga', populationSize: 20 } }).config.cmaes).toBeUndefined();
    expect(() => checkRunRequest({ skeleton, options: { optimizer: 'cmaes', populationSize: 20, cmaes: 3 } })).toThrow(/expected an object/);
  });
});

describe('watch mode asked with the run', () => {
  let studio;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-run-request-watch-')), workers: 1 });
  });
  afterAll(() => studio?.close());

  // asked once the run had started, a page would find it generations ahead: a warm pool breeds in milliseconds
  it('starts a run that waits for the view from its first generation, and breeds none while the view shows none', async () => {
    const body = { skeleton: loadPreset('mudfish').document, options: { populationSize: 4, generations: 3, seed: 1 }, watch: true };
    const { id } = (await call(studio.port, '/api/runs', { method: 'POST', body })).json();
    const run = studio.runs.get(id);
    expect(run.gate.watching).toBe(true);
    await expect.poll(() => run.gate.waits, { timeout: 20_000 }).toBeGreaterThan(0);
    expect(run.summary().generations).toBe(1);
    studio.runs.stop(id);
  });

  it('refuses a watch that is not true or false, naming it, and defaults to not watching', () => {
    const skeleton = loadPreset('mudfish').document;
    expect(() => checkRunRequest({ skeleton, options: {}, watch: 'yes' })).toThrow(expect.objectContaining({ path: 'watch', message: 'expected true or false, found "yes"' }));
    expect(checkRunRequest({ skeleton, options: {} }).watch).toBe(false);
  });
});
