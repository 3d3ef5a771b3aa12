// The population view's timelapse in Chromium, on the real server, engine
// and page (issue 35, items 1 and 6): a 30-generation mudfish run is shown
// generation by generation, every one of its 30 champions in order (the
// live view showed 6 of 30 and "skipped" the rest), each simulated in the
// page to the server's exact fitness and labelled in metres and seconds;
// after the run it can be watched again from any generation, and its
// message never offers to resume a finished run. The view is made on the
// panel it is given, and reaches no element outside it.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, axeViolations, VIEWPORTS } from './page.js';

const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];
const GENERATIONS = 30;
const LABEL = /^generation (\d+): champion, -?\d+\.\d\d m in \d+\.\d s(; best before it \(generation \d+\) -?\d+\.\d\d m)?(, paused)?$/;

describeWith(['chromium'], 'the population view’s timelapse', () => {
  let studio;
  let browser;
  let page;
  let errors;
  let runId;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-timelapse-page-')), workers: 1 });
    browser = await launchChromium();
    ({ page, errors } = await openPage(browser, studio, VIEWPORTS.laptop));
  }, 60_000);
  afterAll(async () => {
    await browser?.close();
    await studio?.close();
  });

  const view = () => page.evaluate(() => ({ ...window.studio.population }));
  const until = (test, arg, timeout = 120_000) => page.waitForFunction(test, arg, { timeout });

  it(`shows every one of a ${GENERATIONS}-generation run's champions, in order, each exact, in metres`, async () => {
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '12');
    await page.fill('#generations', String(GENERATIONS));
    await page.click('#start');
    await until(() => window.studio.run?.id);
    runId = await page.evaluate(() => window.studio.run.id);
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    expect(await page.inputValue('#population-mode')).toBe('timelapse');
    await page.selectOption('#population-speed', 'max');
    // the run ends long before the timelapse does: it plays on into the list
    await until((n) => window.studio.population.shownGenerations.length >= n, GENERATIONS, 150_000);
    const v = await view();
    console.log(`timelapse of a ${GENERATIONS}-generation mudfish run: ${new Set(v.shownGenerations).size} of ${GENERATIONS} generations shown, ${v.skipped} skipped`);
    expect(v.shownGenerations.slice(0, GENERATIONS)).toEqual([...Array(GENERATIONS).keys()]);
    expect(v.skipped).toBe(0);
    // off the page's thread: the page only draws while the run evaluates
    expect(v.simulatedOn).toBe('worker');
    // the champion and the best before it, each the server's fitness to the bit
    expect(v.exact).toBe(v.scored);
    const label = await page.locator('#population-view').getAttribute('aria-label');
    expect(label).toMatch(LABEL);
    expect(await page.textContent('#population-status')).toMatch(/^timelapse of every generation's champion: generation \d+ of \d+, -?\d+\.\d\d m in \d+\.\d s; simulated here, scored exactly as on the server/);
    // the feed is not opened for it: the timelapse reads the champions
    expect(studio.runs.get(runId).population.watching).toBe(0);
    // metres lead: the chart's metres axis has every champion's walk, and the status line the furthest
    await until(() => document.getElementById('run-status').textContent.includes('finished'));
    const walked = await page.evaluate(() => {
      const chart = /** @type {any} */ (window).Chart.getChart(document.getElementById('chart'));
      return chart.data.datasets.find((d) => d.yAxisID === 'm').data;
    });
    expect(walked.filter((m) => typeof m === 'number')).toHaveLength(GENERATIONS);
    const furthest = Math.max(...walked);
    await until(() => /furthest walk/.test(document.getElementById('run-status').textContent));
    expect(await page.textContent('#run-status')).toContain(`furthest walk ${furthest.toFixed(2)} m (generation ${walked.indexOf(furthest)})`);
    // the zoom on the elite zooms: its first tenth (a fall before the first walk) is clipped, not fitted
    await page.selectOption('#chart-view', 'zoom');
    const zoom = await page.evaluate(() => {
      const chart = /** @type {any} */ (window).Chart.getChart(document.getElementById('chart'));
      return { min: chart.scales.y.min, max: chart.scales.y.max, elite: chart.data.datasets[0].data };
    });
    const sorted = [...zoom.elite].sort((a, b) => a - b);
    expect(zoom.max).toBeGreaterThanOrEqual(sorted.at(-1));
    expect(zoom.min).toBeGreaterThan(sorted[0]);
    await page.selectOption('#chart-view', 'all');
  }, 300_000);

  it('ranks the champions shown on a leaderboard, best first, and a click plays that generation', async () => {
    const rows = page.locator('#population-board button');
    await expect.poll(() => rows.count()).toBe(8);
    const texts = await rows.allTextContents();
    const parsed = texts.map((t) => /^(\d+)\. gen\. (\d+) · (-?[\d.]+) m · (-?[\d,.]+)$/.exec(t));
    expect(parsed.every(Boolean)).toBe(true);
    const points = parsed.map((m) => Number(m[4].replace(/,/g, '')));
    expect(points).toEqual([...points].sort((a, b) => b - a));
    const pick = Number(parsed[3][2]);
    const before = (await view()).shownGenerations.length;
    await rows.nth(3).click();
    await until((n) => window.studio.population.shownGenerations.length > n, before);
    expect((await view()).shownGenerations[before]).toBe(pick);
  }, 120_000);

  it('plays a finished run again from any generation, and never offers to resume it', async () => {
    await until((id) => /finished/.test(document.getElementById('run-status').textContent), runId);
    // the range's own keys move it a generation at a time; set at once here, as a drag would, and counted in the same
    // task: at "max" a champion plays in a fraction of a second, and a loaded machine's round trip can outlast two
    const before = await page.locator('#population-from').evaluate((r) => {
      const n = window.studio.population.shownGenerations.length;
      r.value = '20';
      r.dispatchEvent(new Event('input', { bubbles: true }));
      return n;
    });
    await until((n) => window.studio.population.shownGenerations.slice(n).includes(22), before);
    const v = await view();
    const at = v.shownGenerations.indexOf(20, before);
    expect(v.shownGenerations.slice(at, at + 3)).toEqual([20, 21, 22]);
    // at most the one playing when it was asked (it may end its turn first), then 20
    expect(at - before).toBeLessThanOrEqual(1);
    // the whole latest generation of a finished run cannot be fed any more: the message says what can be done
    await page.selectOption('#population-mode', 'live');
    const status = await page.textContent('#population-status');
    expect(status).toMatch(/timelapse/);
    expect(status).not.toMatch(/resume/);
    await page.selectOption('#population-mode', 'timelapse');
  }, 120_000);

  it('comes back after a reload, the timelapse from the run’s first generation', async () => {
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    await page.selectOption('#population-speed', 'max');
    await until(() => window.studio.population.shownGenerations.length >= 3);
    expect((await view()).shownGenerations.slice(0, 3)).toEqual([0, 1, 2]);
  }, 120_000);

  it('has no accessibility violations, and no page errors', async () => {
    expect(await axeViolations(page, AXE_TAGS)).toEqual([]);
    expect(errors).toEqual([]);
  });

  it('is made on the panel it is given: a second copy of the panel answers its own controls, and one that lacks an element is named', async () => {
    // a page of its own: a second view takes over the page's test hook
    const { page: other, errors: otherErrors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    // (a string, so that the test runner leaves its import() alone)
    const seen = await other.evaluate(`(async () => {
      const { createPopulationView } = await import(new URL('studio/population-view.js', document.baseURI).href);
      const panel = document.getElementById('population-panel');
      const copy = panel.cloneNode(true);
      copy.id = 'population-copy';
      panel.after(copy);
      createPopulationView({ root: copy });
      copy.querySelector('#population-pause').click();
      const broken = panel.cloneNode(true);
      broken.id = 'population-broken';
      broken.querySelector('#population-rate').remove();
      let problem = '';
      try { createPopulationView({ root: broken }); } catch (e) { problem = e.message; }
      return { copy: copy.querySelector('#population-pause').textContent, page: panel.querySelector('#population-pause').textContent, problem };
    })()`);
    expect(seen).toEqual({ copy: 'play', page: 'pause', problem: 'studio: #population-broken has no element #population-rate' });
    expect(otherErrors).toEqual([]);
    await context.close();
  });
});
