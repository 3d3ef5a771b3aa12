// The replay panel's elite menu keeps its width whatever it lists: the cells
// of a MAP-Elites archive over three measures have long names ("archive cell
// 13 (upright 0.83, tilt 0.17, contact 0.50): 99,993.1"), and a menu that
// grew with them widened its toolbar. The whole name stays in its title.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, waitText, VIEWPORTS } from './page.js';
import { call } from './http.js';

describeWith(['chromium'], 'studio: the elite menu', () => {
  let studio;
  let browser;
  let id;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-menu-')), workers: 1 });
    const options = { populationSize: 10, generations: 6, optimizer: 'map-elites', mapElites: { descriptor: { names: ['upright', 'tilt', 'contact'], bins: [3, 3, 3] } } };
    id = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options } })).json().id;
    await studio.runs.get(id).done;
    browser = await launchChromium();
  }, 90_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  for (const [name, viewport] of Object.entries(VIEWPORTS)) {
    it(`keeps its width with an archive cell of three measures picked, at ${viewport.width}×${viewport.height} (${name})`, async () => {
      const { page, errors } = await openPage(browser, studio, viewport);
      await page.locator(`#runs-body tr[data-id="${id}"]`).getByRole('button', { name: new RegExp(`^open ${id}`) }).click();
      await page.waitForFunction(() => window.studio.archive);
      const before = await page.locator('#elites-list').boundingBox();
      await page.locator('#archive-panel button.cell').first().click();
      const caption = await waitText(page, '#replay-caption', new RegExp(`^[^]*archive cell \\d+ \\(upright [\\d.]+, tilt [\\d.]+, contact [\\d.]+\\) of run ${id}: fitness`));
      expect(caption).toBeTruthy();
      const menu = page.locator('#elites-list');
      const picked = await page.locator('#elites-list option:checked').textContent();
      expect(picked).toMatch(/^archive cell \d+ \(upright [\d.]+, tilt [\d.]+, contact [\d.]+\): /);
      expect((await menu.boundingBox()).width).toBe(before.width);
      expect(await menu.getAttribute('title')).toBe(picked);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(viewport.width);
      expect(errors).toEqual([]);
      await page.close();
    }, 60_000);
  }
});
