#!/usr/bin/env node
// The studio's population view, measured (docs/studio.md quotes it): a run
// evolving on one worker thread while headless Chromium watches it.
//   node bench/studio-population.js fps PRESET POPULATION GENERATION
//     frame gaps over 5 s at 1× once the view shows GENERATION (or later),
//     while the page simulates the next one
//   node bench/studio-population.js cpu PRESET POPULATION GENERATIONS
//     the server's CPU per generation for the same run, with the page's view
//     unticked and watching, twice each
// A bench, not a test: it prints what it measured.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../lib/node/studio/server.js';
import { launchChromium } from '../test/support/browser.js';

const [mode, preset, pop, gen] = process.argv.slice(2);
const studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-bench-population-')), workers: 1 });
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
page.on('pageerror', (e) => console.log('page error:', e.message));
page.on('crash', () => console.log('the page crashed'));
await page.goto(studio.url);
await page.waitForFunction(() => window.studio?.ready);
// the settings below sit under the Evolve form's "advanced"; open it as a user does
if (!(await page.locator('#advanced').evaluate((d) => d.open))) await page.click('#advanced > summary');
if (mode === 'fps') {
  // the whole latest generation, every creature at once: the heaviest view (the timelapse draws two)
  await page.selectOption('#population-mode', 'live');
  await page.selectOption('#preset', preset);
  await page.fill('#population', pop);
  await page.fill('#generations', '20000');
  await page.click('#start');
  await page.waitForFunction(() => window.studio.run?.id);
  const id = await page.evaluate(() => window.studio.run.id);
  await page.locator('#population-view').scrollIntoViewIfNeeded();
  await page.selectOption('#population-speed', 'max');
  for (let t = Date.now(); Date.now() - t < 500000;) {
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    if (await page.evaluate((g) => window.studio.population.generation >= g, Number(gen))) break;
    await page.waitForTimeout(500);
  }
  await page.selectOption('#population-speed', '1');
  await page.locator('#population-view').scrollIntoViewIfNeeded();
  const gaps = await page.evaluate(() => new Promise((resolve) => {
    const out = []; let last = performance.now(); const end = last + 5000;
    const f = (now) => { out.push(now - last); last = now; if (now < end) requestAnimationFrame(f); else resolve(out); };
    requestAnimationFrame(f);
  }));
  const v = await page.evaluate(() => ({ ...window.studio.population }));
  const s = [...gaps].sort((a, b) => a - b);
  const med = s[Math.floor(s.length / 2)];
  const mean = gaps.reduce((a, b) => a + b, 0) / gaps.length;
  console.log(`${preset} ${v.creatures}+1 creatures, generation ${v.generation} (run at ${v.runGeneration}): ${gaps.length / 5} fps over 5 s, median ${med.toFixed(1)} ms, mean ${mean.toFixed(1)} ms, p95 ${s[Math.floor(s.length * 0.95)].toFixed(0)} ms, worst ${s.at(-1).toFixed(0)} ms; simulating the generation in the page took ${v.simulateMs.toFixed(0)} ms; exact ${v.exact}/${v.scored}`);
  await page.locator('#population-panel').screenshot({ path: join(tmpdir(), `skelevo-population-${preset}-${pop}.png`) });
  studio.runs.stop(id);
} else {
  // cpu: the same run (same seed) with the page's view watching, and with "watch live" unticked
  await page.selectOption('#preset', preset);
  await page.fill('#population', pop);
  await page.fill('#generations', gen);
  for (const watching of [false, true, false, true]) {
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    if (watching) await page.check('#population-watch'); else await page.uncheck('#population-watch');
    const before = await page.evaluate(() => window.studio.run?.id ?? null);
    const c0 = process.cpuUsage(); const t0 = performance.now(); const e0 = performance.eventLoopUtilization();
    await page.click('#start');
    await page.waitForFunction((old) => window.studio.run?.id && window.studio.run.id !== old, before);
    const id = await page.evaluate(() => window.studio.run.id);
    await studio.runs.get(id).done;
    const c = process.cpuUsage(c0); const wall = performance.now() - t0; const elu = performance.eventLoopUtilization(e0);
    const feed = studio.runs.get(id).population;
    console.log(`${watching ? 'view watching ' : 'view unticked '}: ${gen} generations of ${pop} ${preset}: ${((c.user + c.system) / 1000 / Number(gen)).toFixed(2)} ms CPU per generation (all threads), ${(wall / Number(gen)).toFixed(1)} ms wall, main thread busy ${(elu.utilization * 100).toFixed(1)}%, generations encoded ${feed.encodings}`);
  }
}
await browser.close();
await studio.close();
