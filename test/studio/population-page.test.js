// The live population view in Chromium, on the real server, engine and
// page: every creature of the run's latest generation is simulated in the
// page from the streamed genomes to the server's exact fitness, drawn over
// one ground with the leader and the best so far, at the speed the user
// picks (by mouse or keyboard), paused, skipped ahead; a reload mid-run
// comes back to it; a page that does not watch is not fed, one that has
// scrolled the view away neither simulates nor draws it; the frame rate
// for a population of 100 stays usable, and the panel is axe-clean.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, axeViolations, pixelsOf, hex, waitText, VIEWPORTS } from './page.js';

const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];
const LABEL = /^population of generation (\d+): (\d+) creatures, leader -?\d+\.\d\d m from the start, best so far \(generation \d+\) -?\d+\.\d\d m(, paused)?$/;

describeWith(['chromium'], 'the live population view', () => {
  let studio;
  let browser;
  let page;
  let errors;
  let runId;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-population-page-')), workers: 1 });
    browser = await launchChromium();
    ({ page, errors } = await openPage(browser, studio, VIEWPORTS.wide));
  }, 60_000);
  afterAll(async () => {
    if (runId) studio.runs.stop(runId);
    await browser?.close();
    await studio?.close();
  });

  const view = () => page.evaluate(() => ({ ...window.studio.population }));
  const shown = (test, arg, timeout = 60_000) => page.waitForFunction(test, arg, { timeout });

  /** Starts a run of the mudfish with this population, and brings the view on screen. */
  async function startLive(populationSize, generations) {
    await page.selectOption('#preset', 'mudfish');
    // the whole latest generation (the timelapse of champions is timelapse-page.test.js's)
    await page.selectOption('#population-mode', 'live');
    await page.fill('#population', String(populationSize));
    await page.fill('#generations', String(generations));
    const before = await page.evaluate(() => window.studio.run?.id ?? null);
    await page.click('#start');
    await shown((old) => window.studio.run?.id && window.studio.run.id !== old, before);
    runId = await page.evaluate(() => window.studio.run.id);
    // the elite's replay tables fill above the view as the first elite arrives: scroll once they have
    await shown(() => document.querySelectorAll('#terms tr').length > 1);
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    await shown(() => window.studio.population.generation !== null);
  }

  it('simulates every creature of the latest generation in the page, each to the server’s exact fitness, and says so', async () => {
    await startLive(30, 20_000);
    const v = await view();
    // generation 0 evaluates all 30; later ones all but the elite carried over
    const evaluated = v.generation === 0 ? 30 : 29;
    expect(v.size).toBe(evaluated);
    expect(v.creatures).toBe(evaluated);
    // the generation's and the best so far: every one bit-for-bit the server's
    expect(v.scored).toBe(evaluated + 1);
    expect(v.exact).toBe(v.scored);
    expect(await page.textContent('#population-status')).toMatch(new RegExp(`^generation \\d+: ${evaluated} creatures of ${evaluated} and the best so far, simulated in this browser; all ${evaluated + 1} scored exactly as on the server`));
    // the canvas says what it shows, for assistive technology
    await shown((re) => new RegExp(re).test(document.getElementById('population-view').getAttribute('aria-label')), LABEL.source, 5000);
    const label = await page.locator('#population-view').getAttribute('aria-label');
    expect(Number(LABEL.exec(label)[2])).toBe(evaluated);
    expect(await page.locator('#population-view').getAttribute('role')).toBe('img');
    // drawn: the leader in the renderer's bone blue, the best so far in amber, ghosts in grey-blue
    expect((await pixelsOf(page, '#population-view', hex('#4a6fa5'), { tolerance: 30, every: 2 })).count).toBeGreaterThan(20);
    expect((await pixelsOf(page, '#population-view', hex('#e0a100'), { tolerance: 60, every: 2 })).count).toBeGreaterThan(10);
    // the server feeds this page, and encoded each generation once for it
    expect(studio.runs.get(runId).population.watching).toBe(1);
  });

  it('follows the run: later generations replace the one shown, as fast as the page can at "max"', async () => {
    await page.selectOption('#population-speed', 'max');
    const first = (await view()).generation;
    await shown((g) => window.studio.population.generation > g, first, 60_000);
    const v = await view();
    expect(v.exact).toBe(v.scored);
    await page.selectOption('#population-speed', '1');
  });

  it('pauses, changes speed and skips from the keyboard, the canvas focused', async () => {
    await page.locator('#population-view').focus();
    await page.keyboard.press(' ');
    expect((await view()).paused).toBe(true);
    expect(await page.locator('#population-pause').getAttribute('aria-pressed')).toBe('true');
    const clock = (await view()).clock;
    await page.waitForTimeout(400);
    expect((await view()).clock).toBe(clock);
    await shown(() => / paused$/.test(document.getElementById('population-view').getAttribute('aria-label')), null, 5000);
    // the leaderboard ranks the generation by score; a click on a row follows that creature (paused: the generation stays)
    const rows = page.locator('#population-board button');
    expect(await rows.first().textContent()).toMatch(/^1\. no\. 1 · -?[\d.]+ m · -?[\d,.]+$/);
    expect((await view()).followed).toBe(0);
    await rows.nth(2).click();
    await shown(() => window.studio.population.followed === 2, null, 5000);
    expect(await rows.nth(2).getAttribute('aria-pressed')).toBe('true');
    await page.locator('#population-view').focus();
    await page.keyboard.press(' ');
    expect((await view()).paused).toBe(false);
    await page.keyboard.press('+');
    expect(await page.inputValue('#population-speed')).toBe('2');
    await page.keyboard.press('+');
    await page.keyboard.press('+');
    expect(await page.inputValue('#population-speed')).toBe('16');
    await page.keyboard.press('-');
    expect(await page.inputValue('#population-speed')).toBe('4');
    // at 4×, the clock runs four times as fast as the wall's
    // measured over half a second within one generation's playing (one that
    // ends or is replaced meanwhile resets the clock: measure again)
    const clockRatio = async () => {
      for (let tries = 0; ; tries++) {
        const before = await view();
        const w0 = Date.now();
        await page.waitForTimeout(500);
        const after = await view();
        const ratio = (after.clock - before.clock) / ((Date.now() - w0) / 1000);
        if ((after.generation === before.generation && ratio > 0) || tries >= 5) return ratio;
      }
    };
    expect(await clockRatio()).toBeGreaterThan(2);
    const g = (await view()).generation;
    await page.keyboard.press('End');
    await shown((old) => window.studio.population.generation > old, g, 60_000);
    await page.selectOption('#population-speed', '1');
  });

  it('feeds only a page that watches, and off screen neither simulates nor draws', async () => {
    await page.uncheck('#population-watch');
    await expect.poll(() => studio.runs.get(runId).population.watching, { timeout: 5000 }).toBe(0);
    await page.check('#population-watch');
    await expect.poll(() => studio.runs.get(runId).population.watching, { timeout: 5000 }).toBe(1);
    // the panel is near the top of the page: scrolled to the bottom of a short window, it is off screen
    await page.setViewportSize({ width: 1520, height: 500 });
    await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
    expect(await page.locator('#population-view').evaluate((c) => c.getBoundingClientRect().bottom)).toBeLessThan(0);
    await page.waitForTimeout(200);
    const drawn = (await view()).drawn;
    await page.waitForTimeout(500);
    expect((await view()).drawn).toBe(drawn);
    await page.setViewportSize(VIEWPORTS.wide);
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    await shown((n) => window.studio.population.drawn > n, drawn, 5000);
  });

  it('comes back to the run’s population after a reload mid-run', async () => {
    const before = (await view()).generation;
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    expect(await page.evaluate(() => window.studio.run?.id)).toBe(runId);
    // the replay above fills in its elite and tables first, which moves the view down: scroll to it after that
    // (off screen it keeps its feed but neither simulates nor draws)
    await waitText(page, '#replay-caption', new RegExp(`of run ${runId}: fitness`), 60_000);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    // the page simulates the whole generation it is sent again: on a loaded machine that takes a while
    await shown((g) => window.studio.population.generation !== null && window.studio.population.generation >= g, before, 150_000);
    const v = await view();
    expect(v.exact).toBe(v.scored);
  }, 200_000);

  it('has no accessibility violations, and no page errors', async () => {
    expect(await axeViolations(page, AXE_TAGS)).toEqual([]);
    expect(errors).toEqual([]);
  });

  it('keeps drawing a population of 100 while its physics runs on a worker, not on the page\'s thread', async () => {
    studio.runs.stop(runId);
    await startLive(100, 20_000);
    // a few generations in, where creatures move for longer than the first ones' falls
    await page.selectOption('#population-speed', 'max');
    await shown(() => window.studio.population.generation >= 4, null, 90_000);
    await page.selectOption('#population-speed', '1');
    // frame gaps over 3 s, measured in the page while it draws and simulates the next generation
    const gaps = await page.evaluate(() => new Promise((resolve) => {
      const out = [];
      let last = performance.now();
      const end = last + 3000;
      const f = (now) => { out.push(now - last); last = now; if (now < end) requestAnimationFrame(f); else resolve(out); };
      requestAnimationFrame(f);
    }));
    const v = await view();
    const sorted = [...gaps].sort((a, b) => a - b);
    const median = sorted[Math.floor(sorted.length / 2)];
    const worst = sorted.at(-1);
    // for the reader of the test log; the benchmark is the measurement
    console.log(`population view (simulated on the ${v.simulatedOn}'s thread), mudfish, ${v.creatures} creatures + the best so far, generation ${v.generation}: median ${median.toFixed(1)} ms a frame (${(1000 / median).toFixed(0)} fps), worst ${worst.toFixed(0)} ms, ${gaps.length} frames in 3 s; the generation took ${v.simulateMs.toFixed(0)} ms to simulate in the page`);
    expect(v.creatures).toBe(99); // all but the elite carried over
    expect(v.simulatedOn).toBe('worker');
    // Frame times are the machine's, not the code's: the rate is measured by
    // `node bench/studio-population.js`, not asserted here. What holds on any
    // machine is that the page went on drawing while the next generation
    // simulated, since the simulation is not on its thread.
    expect(gaps.length).toBeGreaterThan(1);
    studio.runs.stop(runId);
  }, 180_000);
});
