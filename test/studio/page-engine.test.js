// The page's engine is replaced after a trap, as the studio's threads are: a
// generation whose simulation traps says so in one line, and the next one is
// simulated on a fresh WASM instance, every creature to the server's exact
// fitness. In Chromium, on the real studio, engine and page modules; the
// trap is a real WebAssembly `unreachable`, as the faulty adapter's is
// (test/fixtures/faulty-adapter.js).
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { request } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, VIEWPORTS } from './page.js';
import { call } from './http.js';

/** The first population event of a live run. */
function firstGeneration(port, id) {
  return new Promise((resolve, reject) => {
    let text = '';
    const req = request({ host: '127.0.0.1', port, path: `/api/runs/${id}/population` }, (res) => {
      res.on('data', (c) => {
        text += c;
        const block = text.split('\n\n').find((b) => b.startsWith('event: population'));
        if (block) { req.destroy(); resolve(JSON.parse(block.slice(block.indexOf('data: ') + 6))); }
      });
    });
    req.on('error', (e) => (e.code === 'ECONNRESET' ? undefined : reject(e)));
    req.end();
  });
}

describeWith(['chromium'], "the page's engine", () => {
  let studio;
  let browser;
  let page;
  let run;
  let generation;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-page-engine-')), workers: 1 });
    const started = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { populationSize: 6, generations: 100_000 } } })).json();
    generation = await firstGeneration(studio.port, started.id);
    run = { skeleton: loadPreset('mudfish').document, config: started.config };
    studio.runs.stop(started.id);
    browser = await launchChromium();
    ({ page } = await openPage(browser, studio, VIEWPORTS.wide));
  }, 60_000);
  afterAll(async () => {
    await browser?.close();
    await studio?.close();
  });

  it('is replaced after a trap: the trapped generation says so, and the next is simulated on a fresh WASM instance, exactly', async () => {
    // the page's modules, imported in the page (a string: the test's own transform would rewrite import())
    await page.evaluate("Promise.all(['/studio/population-sim.js', '/studio/page-engine.js', '/adapters/box2d-wasm-browser.js'].map((m) => import(m))).then((ms) => { window.pageModules = Object.assign({}, ...ms); })");
    const out = await page.evaluate(async ({ run, generation }) => {
      const { createGenerationSimulation, createPageEngines, createEngine } = /** @type {any} */ (window).pageModules;
      // `(func (export "trap") unreachable)`
      const bytes = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 4, 1, 96, 0, 0, 3, 2, 1, 0, 7, 8, 1, 4, 116, 114, 97, 112, 0, 0, 10, 5, 1, 3, 0, 0, 11]);
      const trap = /** @type {any} */ (new WebAssembly.Instance(new WebAssembly.Module(bytes)).exports).trap;
      const made = [];
      const engines = createPageEngines(async (n) => {
        const e = await createEngine(n === 0 ? {} : { base: `/vendor/box2d-wasm/?instance=${n}` });
        made.push(e);
        // the first engine traps in its first step, as a poisoned one would
        return n === 0 ? { ...e, createWorld: (def) => ({ ...e.createWorld(def), step: () => trap() }) } : e;
      });
      const first = await createGenerationSimulation(run, generation, { engines });
      let error = null;
      try { first.work(Infinity); } catch (err) { error = err.message; }
      const second = await createGenerationSimulation(run, generation, { engines });
      second.work(Infinity);
      // two WASM instances: worlds left on the second move its heap, never the first's
      const [first0, second0] = made.map((m) => m.memory().heapTop);
      const worlds = Array.from({ length: 50 }, () => made[1].createWorld({ gravity: [0, -10], timeStep: 1 / 60, velocityIterations: 8, positionIterations: 3 }));
      const moved = made[1].memory().heapTop !== second0 && made[0].memory().heapTop === first0;
      for (const w of worlds) w.destroy();
      return { error, instances: engines.instances, finished: second.finished, exact: second.creatures.every((c) => c.exact), count: second.creatures.length, moved };
    }, { run, generation });
    expect(out.error).toMatch(/^the physics engine trapped on creature \d+ \(unreachable\); the next generation is simulated on a fresh engine$/);
    expect(out).toMatchObject({ instances: 2, finished: true, exact: true, moved: true });
    expect(out.count).toBe(generation.individuals.filter((i) => !i.failed).length + 1);
  }, 60_000);
});
