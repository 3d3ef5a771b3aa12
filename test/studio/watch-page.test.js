// Watch mode in Chromium, on the real server, engine and page (issue 35): with
// "wait for the view" ticked, the run breeds no generation before the page's
// timelapse has played the one before to its end, so every generation is seen
// as it comes; the result is the unwatched run's, and a reload keeps waiting.
// It waits only on a view that can be seen: scrolled off screen, the view
// tells the run to go on, and on screen again it is waited for again.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, axeViolations, VIEWPORTS } from './page.js';

const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];
const GENERATIONS = 6;
const withoutClock = (text) => text.trim().split('\n').map((l) => { const { seconds, ...r } = JSON.parse(l); return r; });

describeWith(['chromium'], 'watch mode: the run waits for the view', () => {
  let studio;
  let browser;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-watch-page-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  const files = (id) => ({
    elite: readFileSync(join(runsDir, id, 'elite.json'), 'utf8'),
    generations: withoutClock(readFileSync(join(runsDir, id, 'generations.jsonl'), 'utf8')),
  });
  const setUp = async (page) => {
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '8');
    await page.fill('#seed', '5');
    await page.fill('#generations', String(GENERATIONS));
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    await page.selectOption('#population-speed', 'max');
  };

  it('shows every generation before the next is bred, to the unwatched run\'s result; a reload keeps waiting', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await setUp(page);
    // unwatched first: the run does not wait, whatever the view does
    const free = await startRun(page, ` · generation ${GENERATIONS} of ${GENERATIONS}`);
    expect(studio.runs.get(free).gate.waits).toBe(0);

    await page.getByLabel('wait for the view').check();
    // a view off screen is not waited for: start without the scroll to the form that a click makes, so the view stays watched
    await page.$eval('#start', (b) => b.click());
    await page.waitForFunction((old) => window.studio.run?.id && window.studio.run.id !== old, free);
    const id = await page.evaluate(() => window.studio.run.id);
    const run = studio.runs.get(id);
    // sampled while it goes: the run is never more than one generation past the last one the view showed
    const ahead = [];
    while (run.live()) {
      const { acknowledged } = await page.evaluate(() => ({ acknowledged: [...window.studio.population.acknowledged] }));
      const bred = run.summary().generations;
      ahead.push(bred - 1 - (acknowledged.length ? Math.max(...acknowledged) : -1));
      await new Promise((r) => setTimeout(r, 25));
    }
    expect(Math.max(...ahead)).toBeLessThanOrEqual(1);
    expect(run.gate.waits).toBeGreaterThan(0);
    expect(run.gate.timeouts).toBe(0);
    const v = await page.evaluate(() => ({ ...window.studio.population }));
    expect(v.shownGenerations.slice(0, GENERATIONS)).toEqual([...Array(GENERATIONS).keys()]);
    expect(files(id)).toEqual(files(free));

    // the box is the tab's: after a reload it is still ticked, and the next run waits for the view again
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    expect(await page.getByLabel('wait for the view').isChecked()).toBe(true);
    expect(await axeViolations(page, AXE_TAGS)).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 240_000);

  it('does not hold the run while its view is scrolled off screen, and waits again once the view is back', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await setUp(page);
    await page.fill('#generations', '100000');
    await page.getByLabel('wait for the view').check();
    await page.click('#start');
    await page.waitForFunction(() => window.studio.run?.id);
    const id = await page.evaluate(() => window.studio.run.id);
    const run = studio.runs.get(id);
    // to the top of the page, the form: the view is below the window
    await page.evaluate(() => window.scrollTo(0, 0));
    expect(await page.locator('#population-view').evaluate((c) => c.getBoundingClientRect().top)).toBeGreaterThan(VIEWPORTS.laptop.height);
    // unseen, the run goes on by itself: no 30 s wait ran out, so none held it (at most one began before the view said so)
    await expect.poll(() => run.summary().generations, { timeout: 60_000 }).toBeGreaterThanOrEqual(4);
    expect(run.gate.timeouts).toBe(0);
    expect(run.gate.waits).toBeLessThanOrEqual(1);
    expect(await page.evaluate(() => window.studio.population.waiting)).toBe(false);
    // seen again, it is waited for again
    const waits = run.gate.waits;
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    await expect.poll(() => page.evaluate(() => window.studio.population.waiting), { timeout: 10_000 }).toBe(true);
    await expect.poll(() => run.gate.waits, { timeout: 60_000 }).toBeGreaterThan(waits);
    expect(run.gate.timeouts).toBe(0);
    studio.runs.stop(id);
    expect(errors).toEqual([]);
    await context.close();
  }, 180_000);
});
