// The page at 1520×1000, 1280×720 and 800×600 in Chromium: nothing is off
// to the side, a laptop screen has the creature, start, the chart and the
// population view (the timelapse of the run) on it without scrolling (issue
// 35: the view was 1,900 px down, under the replay), text is legible in the page and on its canvases, and axe-core
// finds no violation of WCAG 2.1 A and AA (nor of its best practices).
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, waitText, axeViolations, VIEWPORTS } from './page.js';
import { call } from './http.js';
import { loadPreset } from '../../lib/node/runs/presets.js';

const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];
const MIN_TEXT_PX = 12;

describeWith(['chromium'], 'studio layout and accessibility', () => {
  let studio;
  let browser;
  let context;
  let runId;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-layout-')), workers: 1 });
    browser = await launchChromium();
    context = await browser.newContext({ deviceScaleFactor: 1 });
    // every text the canvases draw, in the CSS pixels it is shown at
    await context.addInitScript(() => {
      const w = /** @type {any} */ (window);
      w.canvasText = [];
      const fillText = CanvasRenderingContext2D.prototype.fillText;
      CanvasRenderingContext2D.prototype.fillText = function (...args) {
        const px = Number(/([\d.]+)px/.exec(this.font)?.[1]);
        const c = this.canvas;
        const m = this.getTransform();
        if (c.clientWidth) w.canvasText.push({ canvas: c.id, text: String(args[0]), px: px * Math.hypot(m.a, m.b) * (c.clientWidth / c.width) });
        return fillText.apply(this, args);
      };
    });
    // one finished run, so that the chart, the replay and its tables have something in them
    const r = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { populationSize: 6, generations: 2 } } });
    runId = r.json().id;
    await studio.runs.get(runId).done;
  }, 90_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  /** A page at `viewport`, as it opens; with `withRun`, showing the run with its elite replaying. */
  async function at(viewport, { withRun = true } = {}) {
    const { page, errors } = await openPage(browser, studio, viewport, { context, advanced: false });
    await page.setViewportSize(viewport);
    await page.selectOption('#preset', 'spider');
    if (withRun) {
      await page.locator(`#runs-body tr[data-id="${runId}"]`).getByRole('button', { name: new RegExp(`^open ${runId}`) }).click();
      await waitText(page, '#replay-caption', new RegExp(`of run ${runId}: fitness`));
    }
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    return { page, errors };
  }
  const box = (page, sel) => page.locator(sel).boundingBox();

  for (const [[name, viewport], withRun] of Object.entries(VIEWPORTS).flatMap((v) => [[v, false], [v, true]])) {
    it(`fits ${viewport.width}×${viewport.height} (${name}) ${withRun ? 'with a run open' : 'as it opens'}: nothing off to the side, legible text, no accessibility violations`, async () => {
      const { page, errors } = await at(viewport, { withRun });
      // nothing wider than the window, start included
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(viewport.width);
      for (const sel of ['#start', '#stop', '#editor', '#replay', '#chart', '#population-view', '#export', '#download-gif', '#runs']) {
        const b = await box(page, sel);
        expect(b.x, sel).toBeGreaterThanOrEqual(0);
        expect(b.x + b.width, sel).toBeLessThanOrEqual(viewport.width);
      }
      // on a laptop screen and above, the creature, start, the chart and the live view or timelapse are on the first screen
      if (viewport.height >= 720) {
        for (const sel of ['#start', '#editor', '#chart', '#population-view']) {
          const b = await box(page, sel);
          expect(b.y + b.height, sel).toBeLessThanOrEqual(viewport.height);
        }
      }
      // text in the page: at least 12 px
      const small = await page.evaluate((min) => [...document.querySelectorAll('body *')].filter((el) => {
        const own = [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
        const r = el.getBoundingClientRect();
        return own && r.width > 0 && r.height > 0 && parseFloat(getComputedStyle(el).fontSize) < min;
      }).map((el) => `${el.tagName}#${el.id}: ${getComputedStyle(el).fontSize} "${el.textContent.trim().slice(0, 30)}"`), MIN_TEXT_PX);
      expect(small).toEqual([]);
      // text on the canvases, as shown: at least 12 px too (a canvas is drawn at its displayed size)
      await page.evaluate(() => { /** @type {any} */ (window).canvasText = []; });
      await page.locator('#editor').focus();
      await page.keyboard.press('+'); // each canvas draws again, at this size
      await page.keyboard.press('-');
      await page.selectOption('#chart-view', 'zoom');
      await page.selectOption('#chart-view', 'all');
      // the editor and the chart; the replay too once it plays (it redraws every frame)
      await page.waitForFunction((n) => new Set(/** @type {any} */ (window).canvasText.map((t) => t.canvas)).size >= n, withRun ? 3 : 2);
      const drawn = await page.evaluate(() => /** @type {any} */ (window).canvasText);
      const tiny = drawn.filter((t) => t.px < MIN_TEXT_PX - 0.01).map((t) => `${t.canvas}: ${t.px.toFixed(1)} px "${t.text}"`);
      expect([...new Set(tiny)]).toEqual([]);
      for (const sel of ['#editor', '#replay']) {
        const scale = await page.locator(sel).evaluate((c) => c.width / c.clientWidth);
        expect(scale, sel).toBe(1);
      }
      expect(await axeViolations(page, AXE_TAGS)).toEqual([]);
      expect(errors).toEqual([]);
      await page.close();
    }, 60_000);
  }

  it('keeps the page within 1280 px with a spider\'s and a human\'s gait tables, whose duty factors list every bone', async () => {
    const { page, errors } = await at(VIEWPORTS.laptop, { withRun: false });
    for (const creature of ['spider', 'human']) {
      const r = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset(creature).document, options: { populationSize: 4, generations: 1 } } });
      const id = r.json().id;
      await studio.runs.get(id).done;
      await page.locator(`#runs-body tr[data-id="${id}"]`).getByRole('button', { name: new RegExp(`^open ${id}`) }).click();
      await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
      await page.waitForFunction(() => window.studio.replay?.gait);
      const duty = page.locator('#gait tbody tr', { hasText: 'duty factors' }).locator('td').first();
      // the many-bone list is there, and wraps rather than widen the page
      expect((await duty.textContent()).split(', ').length, creature).toBeGreaterThan(2);
      expect(await page.evaluate(() => document.documentElement.scrollWidth), creature).toBeLessThanOrEqual(1280);
      const b = await page.locator('#replay-tables').boundingBox();
      expect(b.x + b.width, creature).toBeLessThanOrEqual(1280);
    }
    expect(errors).toEqual([]);
    await page.close();
  }, 120_000);

  it('gives the scrub bar, the canvases and every button a name, and the scrub bar a time label', async () => {
    const { page } = await at(VIEWPORTS.laptop);
    await page.click('#play'); // paused, so that the label holds still
    expect(await page.locator('#play').textContent()).toBe('play');
    const scrub = page.getByRole('slider', { name: 'time' });
    expect(await scrub.getAttribute('aria-valuetext')).toMatch(/^t = [\d.]+ s of [\d.]+ s · /);
    expect(await page.locator('#replay-time').textContent()).toBe(await scrub.getAttribute('aria-valuetext'));
    expect(await page.getByRole('img', { name: /^skeleton editor/ }).count()).toBe(1);
    expect(await page.getByRole('img', { name: /^fitness chart: elite [\d,.-]+ after 2 of 2 generations$/ }).count()).toBe(1);
    expect(await page.getByRole('img', { name: new RegExp(`^mudfish, generation \\d+ of run ${runId}`) }).count()).toBe(1);
    const unnamed = await page.locator('button').evaluateAll((bs) => bs.filter((b) => !b.hidden && !(b.getAttribute('aria-label') || b.textContent.trim())).length);
    expect(unnamed).toBe(0);
    await page.close();
  });
});
