// The chart's spread in Chromium, on the real server, engine and page (issue
// 35): each generation's percentiles, as generations.jsonl records them, are
// drawn as bands behind the elite, in points and in metres, and the default
// view follows the elite instead of fitting the worst.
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

describeWith(['chromium'], 'the chart’s spread', () => {
  let studio;
  let browser;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-spread-page-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  const chartOf = (page) => page.evaluate(() => {
    const c = /** @type {any} */ (window).Chart.getChart(document.getElementById('chart'));
    return {
      bands: Object.fromEntries(c.data.datasets.filter((d) => d.band).map((d) => [`${d.band.measure} ${d.band.p}`, d.data])),
      fills: c.data.datasets.filter((d) => d.band && d.fill !== false).map((d) => `${d.band.measure} ${d.band.p} to ${c.data.datasets[d.fill].band.p}`),
      legend: c.legend.legendItems.map((i) => i.text),
      y: { min: c.scales.y.min, max: c.scales.y.max },
      elite: c.data.datasets[0].data, worst: c.data.datasets[3].data,
    };
  });

  it('draws each generation’s percentiles as bands, in points and metres, from the run’s own records; the default view follows the elite', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '10');
    await page.fill('#seed', '2');
    await page.fill('#generations', String(GENERATIONS));
    const id = await startRun(page, ` · generation ${GENERATIONS} of ${GENERATIONS}`);
    const lines = readFileSync(join(runsDir, id, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    expect(lines).toHaveLength(GENERATIONS);
    await page.waitForFunction((n) => /** @type {any} */ (window).Chart.getChart(document.getElementById('chart')).data.labels.length === n, GENERATIONS);
    const c = await chartOf(page);
    const at = { p10: 0, p25: 1, p75: 3, p90: 4 };
    for (const measure of ['score', 'distance']) {
      for (const [p, k] of Object.entries(at)) expect(c.bands[`${measure} ${p}`], `${measure} ${p}`).toEqual(lines.map((l) => l.spread[measure][k]));
    }
    // p10..p90 lighter behind p25..p75, each filled down to its own lower edge
    expect(c.fills).toEqual(['score p90 to p10', 'score p75 to p25', 'distance p90 to p10', 'distance p75 to p25']);
    // one legend entry for the bands (the legend's row has room for no more at 800×600)
    expect(c.legend.filter((t) => /spread|p\d0|p\d5/.test(t))).toEqual(['spread']);
    // the default view: the elite's climb fills the axis; the worst, far below, does not set it
    expect(await page.inputValue('#chart-view')).toBe('elite');
    const lo = Math.min(...c.elite);
    const hi = Math.max(...c.elite);
    expect(c.y.max).toBeGreaterThanOrEqual(hi);
    expect(c.y.min).toBeLessThanOrEqual(lo);
    expect(c.y.min).toBeGreaterThanOrEqual(lo - Math.max(1, hi - lo) - 1e-9);
    // on the whole range the worst sets the bottom, as it did
    await page.selectOption('#chart-view', 'all');
    expect((await chartOf(page)).y.min).toBeLessThanOrEqual(Math.min(...c.worst));
    expect(await axeViolations(page, AXE_TAGS)).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});
