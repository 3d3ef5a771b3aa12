// The static page's Web Worker evaluator (studio/local/worker-evaluator.js)
// in Chromium, against Node's inline evaluator on the same individuals: the
// same results, in input order, on 1 worker or 3, faults included (a
// chromosome the simulation refuses fails that individual alone, with the
// text Node gives it), and an individual that overruns its time limit is
// charged with a timeout while its worker is replaced.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { buildSite } from '../../scripts/build-site.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { serveStatic } from '../support/static-server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { createInlineEvaluator, resolveConfig, simulationOptions, chromosomeGenes, randomGenes, createRandom } from '../../lib/core-internals.js';

describeWith(['chromium'], 'the static page\'s Web Worker evaluator', () => {
  let dir;
  let site;
  let browser;
  let page;
  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'skelevo-site-eval-'));
    buildSite({ out: join(dir, 'site') });
    site = await serveStatic(join(dir, 'site'));
    browser = await launchChromium();
    page = await browser.newPage();
    await page.goto(`${site.url}presets.json`); // a page of the site's origin, without the studio's own start
  }, 60_000);
  afterAll(async () => { await browser?.close(); await site?.close(); if (dir) rmSync(dir, { recursive: true, force: true }); });

  /** Evaluates `chromosomes` in the page on `workers` workers. */
  // A string, not a function: vitest would rewrite a function's import() into its own loader's, which the page has not.
  const IN_PAGE = `async ([s, sim, cs, w, t]) => {
    const base = new URL('./', location.href).href;
    const { createWorkerEvaluator } = await import(base + 'studio/local/worker-evaluator.js');
    const { validateSkeleton } = await import(base + 'lib/core.js');
    const { createEngine } = await import(base + 'adapters/box2d-wasm-browser.js');
    const engine = await createEngine({ base: base + 'vendor/box2d-wasm/' });
    const ev = createWorkerEvaluator({ model: validateSkeleton(s), simulation: sim, engine, workers: w, ...(t ? { evaluationTimeout: t } : {}) });
    try { return await ev.evaluate(cs); } finally { await ev.close(); }
  }`;
  const inPage = (skeleton, simulation, chromosomes, workers, evaluationTimeout) => page.evaluate(`(${IN_PAGE})(${JSON.stringify([skeleton, simulation, chromosomes, workers, evaluationTimeout ?? null])})`);

  it('gives Node\'s inline results, by index, on 1 worker and on 3, a refused chromosome failing alone', async () => {
    const model = loadPreset('mudfish');
    const simulation = simulationOptions(resolveConfig({}));
    const genes = chromosomeGenes(model, { controller: simulation.controller, body: simulation.body });
    const random = createRandom(3);
    // their simulations end anywhere from 17 to 1,017 steps in, so that 3 workers finish them out of order
    const chromosomes = Array.from({ length: 24 }, () => randomGenes(genes, random));
    chromosomes[2] = chromosomes[2].slice(0, 3); // too short: the simulation refuses it
    const node = await createInlineEvaluator(await loadEngine('box2d-wasm'), model, simulation).evaluate(chromosomes);
    expect(node[2].failed).toMatch(/^engine-error: /);
    expect(Math.max(...node.map((r) => r.steps)) / Math.min(...node.filter((r) => !r.failed).map((r) => r.steps))).toBeGreaterThan(10);
    const one = await inPage(model.document, simulation, chromosomes, 1);
    const three = await inPage(model.document, simulation, chromosomes, 3);
    // JSON text: every float64 as its shortest round trip, so equal text is equal bits
    expect(JSON.stringify(one)).toBe(JSON.stringify(node));
    expect(JSON.stringify(three)).toBe(JSON.stringify(node));
  });

  it('charges an individual that overruns its time limit with a timeout, on a fresh worker each try', async () => {
    const model = loadPreset('mudfish');
    const simulation = simulationOptions(resolveConfig({}));
    const genes = chromosomeGenes(model, { controller: simulation.controller, body: simulation.body });
    const chromosomes = [randomGenes(genes, createRandom(4))];
    // 1 ms: no simulation of 20 s of physics finishes in it
    const [r] = await inPage(model.document, simulation, chromosomes, 2, 1);
    expect(r.failed).toBe('timeout: evaluation took longer than 1 ms');
  });
});
