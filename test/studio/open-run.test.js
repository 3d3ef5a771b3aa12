// Opening a run, in Chromium: the form and the editor then show that run's
// settings and creature (not the defaults, nor the last drawing), also
// after a reload and for a run read back from its directory; the list tells
// runs of one creature apart by their setup; and a run without an archive
// asks for none (no 404 in the console).
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, waitText, shownDoc } from './page.js';
import { call } from './http.js';

describeWith(['chromium'], 'studio: a run opened from the list', () => {
  let studio;
  let browser;
  let runsDir;
  let id;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-open-'));
    const first = await startStudio({ port: 0, runsDir, workers: 1 });
    const r = await call(first.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document,
      options: { populationSize: 4, generations: 1, seed: 9, controller: 'neural', selection: 'rank', task: 'climb', terrain: 'stairs', terrainSeed: 4 } } });
    id = r.json().id;
    await first.runs.get(id).done;
    await first.close();
    // a studio that knows the run from its directory only
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 90_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  const form = (page) => page.evaluate(() => Object.fromEntries(['population', 'generations', 'seed', 'controller', 'selection', 'task', 'terrain', 'terrain-seed']
    .map((k) => [k, /** @type {HTMLInputElement} */ (document.getElementById(k)).value])));
  const expected = { population: '4', generations: '1', seed: '9', controller: 'neural', selection: 'rank', task: 'climb', terrain: 'stairs', 'terrain-seed': '4' };

  it('leaves the drawing be on a reload of the page\'s own run on terrain: the form\'s terrain carries the ground', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '2');
    await page.fill('#generations', '1');
    await page.selectOption('#terrain', 'hills');
    const mine = await startRun(page);
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await waitText(page, '#replay-caption', new RegExp(`of run ${mine}: fitness`));
    expect(await page.inputValue('#terrain')).toBe('hills');
    expect((await shownDoc(page)).world).toBeUndefined();
    expect(await page.textContent('#editor-message')).toBe('your drawing from last time (clear starts a new one)');
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);

  it('reaches start within 14 Tab stops however many runs are listed', async () => {
    while ((await call(studio.port, '/api/runs')).json().runs.length < 6) {
      const r = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { populationSize: 2, generations: 1 } } });
      await studio.runs.get(r.json().id).done;
    }
    // as the page opens: the goal and start, the advanced settings closed
    const { page, errors, context } = await openPage(browser, studio, undefined, { advanced: false });
    await page.waitForFunction(() => document.querySelectorAll('#runs-body tr').length >= 6);
    let stops = 0;
    while (stops < 60 && !(await page.evaluate(() => document.activeElement?.id === 'start'))) {
      await page.keyboard.press('Tab');
      stops += 1;
    }
    // the editor's own controls come first (drawing is step 1), then start: the runs list's buttons after it
    expect(stops).toBeLessThanOrEqual(14);
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);

  it('keeps the opened run\'s own controller when its creature is not the one drawn: the goal\'s pick for the creature does not win over the run\'s', async () => {
    // a walk whose controller the user changed from the goal's pick (simbicon, for the spider's legs)
    const r = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('spider').document,
      options: { recipe: 'walk', controller: 'neural', optimizer: 'ga', populationSize: 2, generations: 1, evaluations: 2 } } });
    const walk = r.json().id;
    await studio.runs.get(walk).done;
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    const row = page.locator(`#runs-body tr[data-id="${walk}"]`);
    await row.getByRole('button', { name: new RegExp(`^open ${walk}`) }).click();
    await waitText(page, '#editor-message', `opened the creature of run ${walk}. Undo (Ctrl+Z) brings your drawing back.`);
    expect((await shownDoc(page)).name).toBe('spider');
    expect([await page.inputValue('#recipe'), await page.inputValue('#controller')]).toEqual(['walk', 'neural']);
    expect(errors).toEqual([]);
    await context.close();
  }, 90_000);

  it('shows the opened run\'s settings in the form and its creature in the editor, also after a reload', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    const consoleErrors = [];
    page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    await page.selectOption('#preset', 'spider');
    const row = page.locator(`#runs-body tr[data-id="${id}"]`);
    expect(await row.locator('td').nth(3).textContent()).toBe('ga · neural · stairs 4 · climb');
    await row.getByRole('button', { name: new RegExp(`^open ${id}`) }).click();
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    await waitText(page, '#editor-message', `opened the creature of run ${id}. Undo (Ctrl+Z) brings your drawing back.`);
    expect(await form(page)).toEqual(expected);
    const doc = await shownDoc(page);
    expect(doc.name).toBe('mudfish');
    expect(doc.world.terrain).toEqual({ kind: 'stairs', seed: 4 });
    // a reload comes back to the run, and so do the form and the editor
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    await page.waitForFunction(() => document.getElementById('controller').value === 'neural');
    expect(await form(page)).toEqual(expected);
    expect((await shownDoc(page)).name).toBe('mudfish');
    // start runs what the form and editor show: the same setup again
    const again = await startRun(page);
    expect(again).not.toBe(id);
    const s = (await call(studio.port, `/api/runs/${encodeURIComponent(again)}`)).json();
    expect([s.config.controller, s.config.task, s.config.seed, s.terrain]).toEqual(['neural', 'climb', 9, { kind: 'stairs', seed: 4 }]);
    expect(errors).toEqual([]);
    expect(consoleErrors).toEqual([]);
    await context.close();
  }, 120_000);
});
