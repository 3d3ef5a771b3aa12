// box2d-wasm in a page, bit for bit: the studio server serves the adapter's
// browser loader, box2d-wasm's ES glue and the same non-SIMD WASM Node loads;
// Chromium replays real elites (evolved here, in Node, on open-loop, CPG and
// neural controllers, flat ground and hills) through the core's replay and
// trajectory hash (lib/core-internals.js), and every fitness term, step count
// and trajectory must be Node's exactly, with every world the page made
// destroyed again.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startStudio } from '../../lib/node/studio/server.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { evolve } from '../../lib/run/evolve.js';
import { createEliteDocument } from '../../lib/run/elite.js';
import { replayElite } from '../../lib/run/replay.js';
import { trajectoryHash } from '../../lib/simulation/trajectory.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const preset = (name) => JSON.parse(readFileSync(join(ROOT, 'fixtures', `${name}.json`), 'utf8'));

// Each elite is the best of a short real run: enough generations that its gait is not a random draw's.
const RUNS = [
  { name: 'mudfish, open loop, flat', skeleton: preset('mudfish'), config: { seed: 7, generations: 4, populationSize: 12 } },
  { name: 'human, CPG, flat', skeleton: preset('human'), config: { seed: 3, generations: 3, populationSize: 10, controller: 'cpg' } },
  {
    name: 'spider, neural, hills', config: { seed: 5, generations: 3, populationSize: 10, controller: 'neural' },
    skeleton: { ...preset('spider'), world: { ...preset('spider').world, terrain: { kind: 'hills', seed: 11 } } },
  },
];

// Imported as the studio page imports them: unbundled, by URL.
const PAGE = `<!doctype html><title>blank</title><link rel="icon" href="data:,"><script type="module">
Promise.all([import('/lib/core-internals.js'), import('/adapters/box2d-wasm-browser.js')])
  .then(([core, adapter]) => { window.loaded = { core, adapter }; }, (e) => { window.loadError = String(e); });
</script>`;

/** A float64's bits, so that nothing on the way (JSON, the page bridge) can round, drop -0 or merge NaNs. */
const bits = (x) => Buffer.from(new Float64Array([x]).buffer).toString('hex');

/** Runs in the page: replays each elite on the browser engine, counting the worlds it creates and destroys. */
async function replayInPage(docs) {
  const { core, adapter } = /** @type {any} */ (window).loaded;
  const engine = await adapter.createEngine();
  let created = 0;
  let destroyed = 0;
  const counted = {
    ...engine,
    createWorld(def) {
      const w = engine.createWorld(def);
      created += 1;
      const destroy = w.destroy;
      return { ...w, destroy() { destroyed += 1; destroy(); } };
    },
  };
  const hex = (x) => [...new Uint8Array(new Float64Array([x]).buffer)].map((b) => b.toString(16).padStart(2, '0')).join('');
  const heapBefore = engine.memory().heapTop;
  const out = docs.map((doc) => {
    const r = core.replayElite(doc, counted, { recordEvery: 1, gait: true });
    return {
      terms: Object.fromEntries(Object.entries(r.result.fitness).map(([k, v]) => [k, hex(v)])),
      steps: r.result.steps, goalReached: r.result.goalReached, matches: r.matches, differences: r.differences,
      hash: core.trajectoryHash(r.result.trajectory), gait: JSON.stringify(r.result.gait),
    };
  });
  return { out, created, destroyed, heapGrew: engine.memory().heapTop - heapBefore, engine: { name: engine.name, version: engine.version, build: engine.build } };
}

describeWith(['chromium'], 'box2d-wasm in Chromium', () => {
  let studio;
  let browser;
  let page;
  let engine;
  const problems = [];
  /** @type {{ name: string, doc: any, node: ReturnType<typeof replayElite> }[]} */
  const elites = [];

  beforeAll(async () => {
    engine = await createEngine();
    for (const run of RUNS) {
      const model = validateSkeleton(run.skeleton);
      const r = await evolve({ model, engine, config: run.config });
      // as a file holds it: what the page gets is JSON, never Node's objects
      const doc = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: r.elite, config: r.config, engine })));
      elites.push({ name: run.name, doc, node: replayElite(doc, engine, { recordEvery: 1, gait: true }) });
    }
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-b2d-browser-')) });
    browser = await launchChromium();
    page = await browser.newPage();
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    // an empty page of the studio's origin: everything it imports comes from the real server
    await page.route(`${studio.url}blank`, (route) => route.fulfill({ contentType: 'text/html', body: PAGE }));
    await page.goto(`${studio.url}blank`);
    await page.waitForFunction(() => /** @type {any} */ (window).loaded || /** @type {any} */ (window).loadError);
    expect(await page.evaluate(() => /** @type {any} */ (window).loadError ?? null)).toBe(null);
  }, 120_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  it('serves the non-SIMD WASM that Node loads, byte for byte, as application/wasm', async () => {
    const res = await fetch(new URL('/vendor/box2d-wasm/Box2D.wasm', studio.url));
    expect(res.headers.get('content-type')).toBe('application/wasm');
    const served = Buffer.from(await res.arrayBuffer());
    expect(served.equals(readFileSync(join(ROOT, 'node_modules', 'box2d-wasm', 'dist', 'umd', 'Box2D.wasm')))).toBe(true);
    for (const path of ['/vendor/box2d-wasm/Box2D.simd.wasm', '/vendor/box2d-wasm/../package.json', '/vendor/box2d-wasm/', '/adapters/box2d-wasm.js', '/adapters/planck.js', '/node_modules/box2d-wasm/package.json']) {
      expect((await fetch(new URL(path, studio.url))).status, path).toBe(404);
    }
  });

  it('replays every elite in the page to Node’s exact fitness terms, steps and trajectory, and destroys every world it made', async () => {
    const { out, created, destroyed, heapGrew, engine: inPage } = await page.evaluate(replayInPage, elites.map((e) => e.doc));
    expect(inPage).toEqual({ name: engine.name, version: engine.version, build: engine.build });
    expect(out).toHaveLength(RUNS.length);
    elites.forEach(({ name, doc, node }, i) => {
      const mine = out[i];
      const nodeTerms = node.result.fitness;
      expect(Object.keys(mine.terms).sort(), name).toEqual(Object.keys(nodeTerms).sort());
      for (const [term, hex] of Object.entries(mine.terms)) {
        const page = new Float64Array(Uint8Array.from(Buffer.from(hex, 'hex')).buffer)[0];
        expect(Object.is(page, nodeTerms[term]), `${name}: ${term} page ${page}, Node ${nodeTerms[term]}`).toBe(true);
        expect(hex, `${name}: ${term}`).toBe(bits(nodeTerms[term]));
      }
      // and the recording the run made (JSON keeps every bit but a zero's sign, hence === here)
      expect(mine.matches, name).toBe(true);
      expect(mine.differences, name).toEqual([]);
      expect(Object.keys(doc.fitness).every((t) => doc.fitness[t] === nodeTerms[t])).toBe(true);
      expect(mine.steps, name).toBe(node.result.steps);
      expect(mine.goalReached, name).toBe(node.result.goalReached);
      expect(mine.hash, name).toBe(trajectoryHash(node.result.trajectory));
      expect(mine.gait, name).toBe(JSON.stringify(node.result.gait));
    });
    // the elites ran long enough to mean something: not a fall in the first steps
    expect(elites.every((e) => e.node.result.steps > 100)).toBe(true);
    expect(new Set(elites.map((e) => e.doc.config.controller)).size).toBe(3);
    expect(created).toBeGreaterThanOrEqual(RUNS.length);
    expect(destroyed).toBe(created);
    expect(heapGrew).toBe(0);
    expect(problems).toEqual([]);
  });
});
