// The history of a run in Chromium after the page or the server went away
// (issue 35, item 5): the elite menu holds every improved elite that
// elites.jsonl holds, one entry each named by its generation, after a
// reload and after the studio restarted on the same folder; and the
// timelapse of a run the restarted studio never ran plays every
// generation's champion from the run's files, in order, each to its
// recorded fitness.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, VIEWPORTS } from './page.js';
import { call } from './http.js';

describeWith(['chromium'], 'the history of elites after a reload and a restart', () => {
  let studio;
  let browser;
  let runsDir;
  let id;
  let generations;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-elite-history-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    const options = { populationSize: 12, generations: 25, seed: 1 };
    id = (await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options } })).json().id;
    await studio.runs.get(id).done;
    generations = readFileSync(join(runsDir, id, 'elites.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l).generation);
    browser = await launchChromium();
  }, 90_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  const menu = (page) => page.evaluate(() => [...document.querySelectorAll('#elites-list option')].filter((o) => o.value.startsWith('run:')).map((o) => o.textContent));
  const menuFilled = (page, n) => page.waitForFunction((k) => document.querySelectorAll('#elites-list option[value^="run:"]').length >= k, n, { timeout: 30_000 });

  for (const restart of [false, true]) {
    it(`keeps every improved elite in the menu after a reload${restart ? ', the studio restarted' : ''}`, async () => {
      if (restart) {
        await studio.close();
        studio = await startStudio({ port: 0, runsDir, workers: 1 });
      }
      expect(generations.length).toBeGreaterThan(2);
      const { page, errors } = await openPage(browser, studio, VIEWPORTS.laptop);
      await page.locator(`#runs-body tr[data-id="${id}"]`).getByRole('button', { name: new RegExp(`^open ${id}`) }).click();
      await menuFilled(page, generations.length);
      await page.reload();
      await page.waitForFunction(() => window.studio?.ready);
      await menuFilled(page, generations.length);
      const entries = await menu(page);
      expect(entries.map((t) => Number(/^generation (\d+): /.exec(t)[1]))).toEqual(generations);
      if (restart) {
        // a run this studio did not run: the timelapse plays every generation's champion from the
        // run's champions.jsonl on disk, in order, each exactly
        const all = Array.from({ length: 25 }, (_, g) => g);
        await page.selectOption('#population-speed', 'max');
        await page.waitForFunction((n) => window.studio.population.shownGenerations.length >= n, all.length, { timeout: 60_000 });
        const v = await page.evaluate(() => ({ ...window.studio.population }));
        expect(v.shownGenerations.slice(0, all.length)).toEqual(all);
        expect(v.exact).toBe(v.scored);
        expect(await page.textContent('#population-status')).toMatch(/^timelapse of every generation's champion/);
      }
      expect(errors).toEqual([]);
      await page.close();
    }, 120_000);
  }
});
