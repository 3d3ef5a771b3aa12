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
 * lib/math's functions on 20,000 arguments each, as bit patterns (hex), so that
 * -0 and NaN survive the page's JSON. Math's own differ between Node 20 and
 * this Chromium for up to 15% of these.
 */
function mathBits(M) {
  const f64 = new Float64Array(1);
  const u32 = new Uint32Array(f64.buffer);
  const hex = (v) => { f64[0] = v; return u32[1].toString(16) + ':' + u32[0].toString(16); };
  const xs = [];
  let s = 12345;
  for (let i = 0; i < 20000; i++) { s = (s * 1103515245 + 12345) % 2147483648; xs.push((s / 2147483648) * 20 - 10); }
  xs.push(0, -0, Infinity, -Infinity, NaN, 1e300, -1e22, 5e-324);
  const fns = {
    sin: (x) => M.sin(x), cos: (x) => M.cos(x), tan: (x) => M.tan(x), atan: (x) => M.atan(x), atan2: (x) => M.atan2(x, 3.1),
    exp: (x) => M.exp(x), expm1: (x) => M.expm1(x), log: (x) => M.log(Math.abs(x) + 1e-3), tanh: (x) => M.tanh(x),
    pow: (x) => M.pow(Math.abs(x), 0.37), powInt: (x) => M.pow(x, 7),
  };
  return Object.fromEntries(Object.entries(fns).map(([k, f]) => [k, xs.map((x) => hex(f(x))).join(' ')]));
}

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
    // to the bit: bone angles come from lib/math's atan2, not the engine's Math.atan2
    expect(inBrowser).toEqual(validateAll(core, docs));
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

  it("computes lib/math's functions to the bit as Node does, where the engines' own Math functions differ", async () => {
    const inBrowser = await page.evaluate(`import('/lib/math/index.js').then((M) => (${mathBits.toString()})(M))`);
    const inNode = mathBits(await import('../lib/math/index.js'));
    for (const k of Object.keys(inNode)) expect(inBrowser[k] === inNode[k], k).toBe(true);
    // what the comparison would catch: the page's own Math differs from Node's on these arguments
    const native = await page.evaluate(`(${mathBits.toString()})(Math)`);
    expect(Object.keys(inNode).filter((k) => native[k] !== mathBits(Math)[k])).toEqual(expect.arrayContaining(['log', 'exp', 'pow', 'sin', 'cos', 'atan2']));
  });

  it('runs ask/tell generations of the GA with computeFitness, exactly as in Node', async () => {
    const arg = { skeleton: PRESETS[0], seed: 42, generations: 4 };
    const inBrowser = await inPage(evolveSome, arg);
    expect(inBrowser.told.map((t) => t.generation)).toEqual([0, 1, 2, 3]);
    expect(inBrowser.state.population).toHaveLength(8);
    expect(inBrowser).toEqual(JSON.parse(JSON.stringify(evolveSome(core, arg))));
  });
});
