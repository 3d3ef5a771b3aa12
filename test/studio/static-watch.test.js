// Watch mode in the static page (issue 35): there is no server, and the
// page's own runner waits on its own view. With "wait for the view" ticked,
// the run never gets more than one generation past the last one the view
// played, and its elite is the unwatched run's; nothing asks an /api/ path.
// A view scrolled off screen is not waited for: the run goes on unseen.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { buildSite } from '../../scripts/build-site.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { serveStatic } from '../support/static-server.js';
import { waitText, openAdvanced } from './page.js';

const GENERATIONS = 5;

describeWith(['chromium'], 'watch mode in the static page', () => {
  let dir;
  let site;
  let browser;
  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'skelevo-static-watch-'));
    buildSite({ out: join(dir, 'site') });
    site = await serveStatic(join(dir, 'site'));
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await site?.close(); if (dir) rmSync(dir, { recursive: true, force: true }); });

  it('holds the page\'s own run until its view has shown each generation, to the unwatched run\'s elite', async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(site.url);
    await page.waitForFunction(() => window.studio?.ready, null, { timeout: 30_000 });
    await openAdvanced(page); // the settings below sit under the Evolve form's "advanced"
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '8');
    await page.fill('#generations', String(GENERATIONS));
    await page.fill('#seed', '6');
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    await page.selectOption('#population-speed', 'max');
    // the run's best fitness, as the page's own runner lists it (a float64 through JSON: equal text, equal bits)
    // (a string, so that the test runner leaves its import() alone)
    const bestOf = (id) => page.evaluate(`(async () => {
      const { api } = await import(new URL('studio/api.js', document.baseURI).href);
      return (await api('/api/runs')).runs.find((r) => r.id === ${JSON.stringify(id)})?.bestFitness;
    })()`);
    const runOnce = async () => {
      const before = await page.evaluate(() => window.studio.run?.id ?? null);
      // a view off screen is not waited for: start without the scroll to the form that a click makes, so the view stays watched
      await page.$eval('#start', (b) => b.click());
      await page.waitForFunction((old) => window.studio.run?.id && window.studio.run.id !== old, before, { timeout: 30_000 });
      return page.evaluate(() => window.studio.run.id);
    };
    const free = await runOnce();
    await waitText(page, '#run-status', new RegExp(`^${free}: finished`), 120_000);

    await page.getByLabel('wait for the view').check();
    const watched = await runOnce();
    const ahead = [];
    while (!/finished/.test(await page.textContent('#run-status'))) {
      ahead.push(await page.evaluate(() => {
        const p = window.studio.population;
        return p.runGeneration === null ? 0 : p.runGeneration - (p.acknowledged.length ? Math.max(...p.acknowledged) : -1);
      }));
      await new Promise((r) => setTimeout(r, 25));
    }
    expect(Math.max(...ahead)).toBeLessThanOrEqual(1);
    expect((await page.evaluate(() => window.studio.population.acknowledged)).length).toBeGreaterThanOrEqual(GENERATIONS - 1);
    expect(await bestOf(watched)).toBe(await bestOf(free));
    expect(typeof await bestOf(free)).toBe('number');

    // the box still ticked, the view scrolled away (to the form at the top): the run is not held for it, and ends
    const seen = (await page.evaluate(() => window.studio.population.acknowledged)).length;
    await page.click('#start');
    await page.evaluate(() => window.scrollTo(0, 0));
    expect(await page.locator('#population-view').evaluate((c) => c.getBoundingClientRect().top)).toBeGreaterThan(900);
    await page.waitForFunction((old) => window.studio.run?.id && window.studio.run.id !== old, watched, { timeout: 30_000 });
    const unseen = await page.evaluate(() => window.studio.run.id);
    await waitText(page, '#run-status', new RegExp(`^${unseen}`));
    const waiting = [];
    while (!/finished/.test(await page.textContent('#run-status'))) {
      waiting.push(await page.evaluate(() => window.studio.population.waiting));
      await new Promise((r) => setTimeout(r, 25));
    }
    expect(waiting.filter(Boolean)).toEqual([]);
    expect((await page.evaluate(() => window.studio.population.acknowledged)).length).toBe(seen);
    expect(await bestOf(unseen)).toBe(await bestOf(free));
    expect(site.requests.filter((p) => p.includes('/api/'))).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 240_000);
});
