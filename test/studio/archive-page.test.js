// A MAP-Elites run in the studio, in Chromium: the optimizer is picked in the
// form, and when the run ends its archive appears as one button per filled
// cell; clicking one replays that cell's elite, named as such, to the fitness
// the archive recorded for it. A GA run has no archive, and the panel hides.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { readArchiveFile } from '../../lib/node/documents/archive-file.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, waitText, fitnessIn } from './page.js';

describeWith(['chromium', 'canvas'], 'studio: a MAP-Elites run and its archive', () => {
  let studio;
  let browser;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-archive-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  async function run(page, { optimizer, generations }) {
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '10');
    await page.fill('#generations', String(generations));
    await page.selectOption('#optimizer', optimizer);
    return startRun(page, ` · generation ${generations} of ${generations}`, 90_000);
  }

  it('shows the archive of a finished MAP-Elites run, and replays the cell the user picks', async () => {
    // a short window: the archive is below the first screen, as it is on a laptop
    const { page, errors, context } = await openPage(browser, studio, { width: 1280, height: 600 });
    const id = await run(page, { optimizer: 'map-elites', generations: 12 });
    await page.waitForFunction(() => window.studio.archive);
    const onDisk = readArchiveFile(join(runsDir, id, 'archive.json'));
    // one button per filled cell, each named by its place in the behaviour space
    const buttons = page.locator('#archive-grid button');
    expect(await buttons.count()).toBe(onDisk.cells.length);
    expect(await page.locator('#archive-grid .cell.empty').count()).toBe(100 - onDisk.cells.length);
    expect(await page.textContent('#archive-caption')).toMatch(new RegExp(`^${onDisk.cells.length} of 100 cells filled`));
    // the best cell, picked by its name
    const best = [...onDisk.cells].sort((a, b) => b.elite.fitness.total - a.elite.fitness.total)[0];
    const name = `cell ${best.index}: upright ${best.descriptor[0].toFixed(2)}, tilt ${best.descriptor[1].toFixed(2)}`;
    // the grid says how to read it: ticks on both axes, and what the colours and rings mean
    const { ranges } = onDisk.descriptor;
    const ticks = (sel) => page.locator(`${sel} span`).allTextContents();
    expect(await ticks('#archive-x')).toEqual([ranges[0][0], (ranges[0][0] + ranges[0][1]) / 2, ranges[0][1]].map((v) => String(Number(v.toFixed(2)))));
    expect(await ticks('#archive-y')).toEqual([ranges[1][1], (ranges[1][0] + ranges[1][1]) / 2, ranges[1][0]].map((v) => String(Number(v.toFixed(2)))));
    expect(await page.textContent('#archive-legend')).toMatch(/^colour: fitness -?[\d.]+-?[\d.]+ · ◯ reaches the goal · grey: no elite$/);
    await page.getByRole('button', { name: new RegExp(`^${name}`) }).click();
    const caption = await waitText(page, '#replay-caption', new RegExp(`archive cell ${best.index} \\(upright [\\d.]+, tilt [\\d.]+\\) of run ${id}: fitness`));
    // the replay is scrolled into view: the archive is below it, a screen away
    const box = await page.locator('#replay').boundingBox();
    const { height } = page.viewportSize();
    expect(box.y).toBeGreaterThanOrEqual(0);
    expect(box.y + box.height).toBeLessThanOrEqual(height);
    // the replay reproduces what the archive recorded, and the list says which cell it is
    expect(fitnessIn(caption).toFixed(1)).toBe(best.elite.fitness.total.toFixed(1));
    const replayed = await page.evaluate(() => window.studio.replay);
    expect(replayed.fitness.total).toBe(best.elite.fitness.total);
    expect(await page.locator('#elites-list option:checked').textContent()).toMatch(new RegExp(`^archive cell ${best.index} `));
    expect(await page.isChecked('#follow')).toBe(false);
    // follow the newest unticked by hand, a cell played, then another run: the old run's cell does not stay on screen
    await page.check('#follow');
    await page.uncheck('#follow');
    await page.getByRole('button', { name: new RegExp(`^${name}`) }).click();
    await waitText(page, '#replay-caption', new RegExp(`archive cell ${best.index} .* of run ${id}: fitness`));
    const next = await run(page, { optimizer: 'ga', generations: 1 });
    expect(await page.textContent('#replay-caption')).toBe(`pick an elite of run ${next} ("follow the newest" is off)`);
    expect(await page.locator('#elites-list option:checked').textContent()).toBe('pick an elite');
    // a cell the archive does not have is a one-line 404
    const res = await fetch(`${studio.url}api/runs/${encodeURIComponent(id)}/cells/100000`);
    expect(res.status).toBe(404);
    expect((await res.json()).error).toBe(`run "${id}" has no elite in archive cell 100000`);
    expect(errors).toEqual([]);
    await context.close();
  }, 180_000);

  it('hides the archive for a run without one', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    const id = await run(page, { optimizer: 'ga', generations: 2 });
    expect(await page.isHidden('#archive-panel')).toBe(true);
    const res = await fetch(`${studio.url}api/runs/${encodeURIComponent(id)}/archive`);
    expect(res.status).toBe(404);
    expect((await res.json()).error).toBe(`run "${id}" has no archive (only MAP-Elites runs write one)`);
    expect(await page.evaluate(() => window.studio.archive)).toBe(null);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});
