#!/usr/bin/env node
// Why the page simulates slower than Node: the same batch of creatures (the
// default settings, random open-loop chromosomes from one seed) simulated in
// Node and in headless Chromium (its main thread, and one Web Worker), each
// several rounds in a row, so that a WASM still tiering up (Liftoff, then
// TurboFan) shows as rounds that get faster. Chromium's V8 flags may be given
// to test a hypothesis: BENCH_JS_FLAGS='--liftoff-only' or '--no-liftoff'.
//
//   node bench/page-simulation.js [PRESET] [N] [ROUNDS]
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join } from 'node:path';
import { buildSite } from '../scripts/build-site.js';
import { serveStatic } from '../test/support/static-server.js';
import { CHROMIUM } from '../test/support/requirements.js';
import * as core from '../lib/core-internals.js';
import { createEngine } from '../adapters/box2d-wasm.js';
import { loadPreset } from '../lib/node/runs/presets.js';

const [preset = 'mudfish', n = '200', rounds = '5'] = process.argv.slice(2);

// The batch, as text: run in Node on its modules, and in the page on the site's.
async function batch({ core, engine, skeleton, n, rounds, seed }) {
  const model = core.validateSkeleton(skeleton);
  const sim = core.simulationOptions(core.resolveConfig({}));
  const random = core.createRandom(seed);
  const chromosomes = Array.from({ length: n }, () => core.randomChromosome(model.joints.length, random));
  const times = [];
  let steps = 0;
  for (let r = 0; r < rounds; r++) {
    const t = performance.now();
    for (const c of chromosomes) steps += core.simulate(engine, model, c, sim).steps;
    times.push(Math.round(performance.now() - t));
  }
  return { times, steps: steps / rounds };
}

const skeleton = loadPreset(preset).document;
const out = { preset, n: Number(n), loadBefore: loadavg().map((x) => x.toFixed(2)).join(' ') };
out.node = await batch({ core, engine: await createEngine(), skeleton, n: Number(n), rounds: Number(rounds), seed: 3 });

const dir = mkdtempSync(join(tmpdir(), 'skelevo-bench-pagesim-'));
try {
  buildSite({ out: join(dir, 'site') });
  const site = await serveStatic(join(dir, 'site'));
  const { chromium } = await import('playwright-core');
  const args = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'];
  if (process.env.BENCH_JS_FLAGS) args.push(`--js-flags=${process.env.BENCH_JS_FLAGS}`);
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args });
  const page = await browser.newPage();
  await page.goto(`${site.url}studio/local/eigen.js`); // any page of the site's origin: a blank document, no studio
  const src = batch.toString();
  out.chromium = { version: browser.version(), flags: process.env.BENCH_JS_FLAGS ?? '' };
  out.chromium.main = await page.evaluate(async ({ src, skeleton, n, rounds }) => {
    const core = await import('../../lib/core-internals.js');
    const { createEngine } = await import('../../adapters/box2d-wasm-browser.js');
    const engine = await createEngine({ base: new URL('../../vendor/box2d-wasm/', location.href) });
    const batch = (0, eval)(`(${src})`);
    return batch({ core, engine, skeleton, n, rounds, seed: 3 });
  }, { src, skeleton, n: Number(n), rounds: Number(rounds) });
  out.chromium.worker = await page.evaluate(({ src, skeleton, n, rounds }) => new Promise((resolve, reject) => {
    const code = `
      self.onmessage = async (e) => {
        const core = await import(e.data.root + 'lib/core-internals.js');
        const { createEngine } = await import(e.data.root + 'adapters/box2d-wasm-browser.js');
        const engine = await createEngine({ base: e.data.root + 'vendor/box2d-wasm/' });
        const batch = (0, eval)('(' + e.data.src + ')');
        self.postMessage(await batch({ core, engine, skeleton: e.data.skeleton, n: e.data.n, rounds: e.data.rounds, seed: 3 }));
      };`;
    const w = new Worker(URL.createObjectURL(new Blob([code], { type: 'text/javascript' })), { type: 'module' });
    w.onmessage = (e) => resolve(e.data);
    w.onerror = (e) => reject(new Error(e.message));
    w.postMessage({ root: new URL('../../', location.href).href, src, skeleton, n, rounds });
  }), { src, skeleton, n: Number(n), rounds: Number(rounds) });
  await browser.close();
  await site.close();
} finally {
  rmSync(dir, { recursive: true, force: true });
}
out.loadAfter = loadavg().map((x) => x.toFixed(2)).join(' ');
console.log(JSON.stringify(out));
