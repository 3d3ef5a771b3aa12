// skelevo/core in a real browser (Debian's Chromium driven by playwright-core):
// lib/ is served as plain files, with no bundler and no import map, and the
// page imports lib/core.js as an ES module. The same functions then run in
// the page and in Node and must agree: on the skeleton models, on the exact
// validation messages users read, and to the bit on a few GA generations.
import { describe, it, expect, beforeAll, afterAll, afterEach } from 'vitest';
import { createServer } from 'node:http';
import { readFileSync, readdirSync, existsSync, statSync } from 'node:fs';
import { join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as core from '../lib/core.js';
import { describeWith } from './support/requirements.js';
import { launchChromium } from './support/browser.js';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const LIB = join(ROOT, 'lib');
const PRESETS = readdirSync(join(ROOT, 'fixtures')).sort()
  .map((f) => JSON.parse(readFileSync(join(ROOT, 'fixtures', f), 'utf8')));
const INVALID = join(ROOT, 'test', 'fixtures', 'invalid');
const EXPECTED = JSON.parse(readFileSync(join(INVALID, 'expected-errors.json'), 'utf8'));

// Imports the core as any page would; the error, if any, is kept for the test to show.
const PAGE = `<!doctype html><title>skelevo/core</title><link rel="icon" href="data:,">
<script type="module">
import('/lib/core.js').then((c) => { window.core = c; }, (e) => { window.coreError = String(e); });
</script>`;

/**
 * Serves lib/ as a static site would, lib/node/ excepted (the core must not
 * need it), and an empty page to import it from.
 */
function serveLib() {
  const server = createServer((req, res) => {
    const { pathname } = new URL(req.url, 'http://localhost');
    if (pathname === '/') {
      res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
      return res.end(PAGE);
    }
    const file = normalize(join(ROOT, pathname));
    if (file.startsWith(LIB + sep) && !file.startsWith(join(LIB, 'node') + sep) && existsSync(file) && statSync(file).isFile()) {
      res.writeHead(200, { 'content-type': file.endsWith('.js') ? 'text/javascript; charset=utf-8' : 'application/octet-stream' });
      return res.end(readFileSync(file));
    }
    res.writeHead(404);
    res.end();
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// Each runs as written both in Node and in the page, on skelevo/core's exports.

function exportsOf(c) {
  return { names: Object.keys(c).sort(), version: c.VERSION };
}

function validateAll(c, docs) {
  return docs.map(({ name, kind, doc }) => {
    try {
      const m = kind === 'elite' ? c.parseEliteDocument(doc, { file: name }).model : c.validateSkeleton(doc, { file: name });
      return { name, valid: true, model: JSON.parse(JSON.stringify(m)) };
    } catch (e) {
      return { name, valid: false, error: e.name, skelevoError: e instanceof c.SkelevoError, line: String(e) };
    }
  });
}

/**
 * `v` with every number to 12 significant digits: Math.atan2 in Node 20's V8
 * and in current Chromium's can differ in the last bit, which bone angles show.
 */
const rounded = (v) => JSON.parse(JSON.stringify(v, (_, x) => (typeof x === 'number' ? Number(x.toPrecision(12)) : x)));

function evolveSome(c, { skeleton, seed, generations }) {
  const model = c.validateSkeleton(skeleton);
  const random = c.createRandom(seed);
  const ga = c.createGeneticAlgorithm({ jointCount: model.joints.length, populationSize: 8, mutationRate: 0.35, elites: 2, crossoverRate: 1, random });
  const told = [];
  for (let g = 0; g < generations; g++) {
    const chromosomes = ga.ask();
    // A stand-in for the physics: how far a creature "walks" follows its genes.
    const terms = chromosomes.map((genes) => {
      const sum = genes.reduce((a, b) => a + b, 0);
      return c.computeFitness({ maxDistance: sum / 10, finalDistance: sum / 12, headTouched: genes[0] > 3, steps: 100 + g }, model.goal.distance);
    });
    const t = ga.tell(terms.map((x) => x.total), terms);
    told.push({ generation: t.generation, elite: t.elite });
  }
  return { told, state: ga.getState() };
}

describeWith(['chromium'], 'skelevo/core in a browser', () => {
  let server;
  let browser;
  let page;
  let problems = [];

  beforeAll(async () => {
    server = await serveLib();
    browser = await launchChromium();
    page = await browser.newPage();
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
    page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    await page.waitForFunction(() => window.core || window.coreError);
  }, 60_000);
  afterAll(async () => { await browser?.close(); await new Promise((r) => (server ? server.close(r) : r())); });
  afterEach(async () => {
    // errors from tasks the test left queued in the page arrive before this returns
    await page.evaluate(() => new Promise((resolve) => { setTimeout(resolve, 0); }));
    const seen = problems;
    problems = [];
    expect(seen).toEqual([]);
  });

  /** Runs `fn(core, arg)` in the page, on lib/core.js imported there. */
  const inPage = (fn, arg) => page.evaluate(([source, a]) => new Function(`return (${source})`)()(window.core, a), [fn.toString(), arg]);

  it('imports lib/core.js as an ES module, with every export it has in Node', async () => {
    expect(await page.evaluate(() => window.coreError ?? null)).toBe(null);
    expect(await inPage(exportsOf)).toEqual(exportsOf(core));
  });

  it('validates each preset skeleton to the same model as in Node', async () => {
    const docs = PRESETS.map((doc) => ({ name: `${doc.name}.json`, kind: 'skeleton', doc }));
    const inBrowser = await inPage(validateAll, docs);
    expect(inBrowser.map((r) => r.valid)).toEqual(docs.map(() => true));
    expect(rounded(inBrowser)).toEqual(rounded(validateAll(core, docs)));
  });

  it('rejects a bone with an unknown parent with the exact one-line error', async () => {
    const doc = structuredClone(PRESETS.find((p) => p.bones.length > 2));
    doc.bones[1].parent = 'shin';
    const [r] = await inPage(validateAll, [{ name: 'skeleton', kind: 'skeleton', doc }]);
    expect(r).toEqual({ name: 'skeleton', valid: false, error: 'SkeletonError', skelevoError: true, line: 'skeleton: bones[1].parent: unknown bone "shin"' });
  });

  it('rejects each malformed document of the corpus with its exact error, schema and semantic alike', async () => {
    // files that are not JSON at all are the Node file reader's business
    const docs = Object.keys(EXPECTED).flatMap((name) => {
      try {
        const doc = JSON.parse(readFileSync(join(INVALID, name), 'utf8'));
        return [{ name, kind: name.startsWith('elite-') ? 'elite' : 'skeleton', doc }];
      } catch { return []; }
    });
    expect(docs.length).toBeGreaterThan(10);
    const inBrowser = await inPage(validateAll, docs);
    expect(inBrowser.map((r) => r.line)).toEqual(docs.map((d) => `${d.name}: ${EXPECTED[d.name]}`));
    expect(inBrowser.every((r) => r.skelevoError)).toBe(true);
  });

  it('runs ask/tell generations of the GA with computeFitness, exactly as in Node', async () => {
    const arg = { skeleton: PRESETS[0], seed: 42, generations: 4 };
    const inBrowser = await inPage(evolveSome, arg);
    expect(inBrowser.told.map((t) => t.generation)).toEqual([0, 1, 2, 3]);
    expect(inBrowser.state.population).toHaveLength(8);
    expect(inBrowser).toEqual(JSON.parse(JSON.stringify(evolveSome(core, arg))));
  });
});
