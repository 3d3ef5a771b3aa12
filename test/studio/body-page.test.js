// An evolving body in the studio, in Chromium: the form asks for one (its
// choices are the registries', not a list of the page's own), the run
// records it, and the replay shows the evolved body against the drawn one,
// bone by bone, with the numbers the library gives (replay --json's).
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { OPTIMIZER_NAMES, CONTROLLER_NAMES, PROFILES, TASK_NAMES, BODY_MODES } from '../../lib/core-internals.js';
import { readEliteFile } from '../../lib/node/documents/elite-file.js';
import { bodySizes } from '../../lib/creature/body.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, waitText } from './page.js';

describeWith(['chromium'], 'studio: a body that evolves', () => {
  let studio;
  let browser;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-body-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  it('offers the registries\' choices, and shows the body table as drawn for a fixed body', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    const values = (id) => page.locator(`#${id} option`).evaluateAll((os) => os.map((o) => /** @type {HTMLOptionElement} */ (o).value));
    expect(await values('optimizer')).toEqual([...OPTIMIZER_NAMES]);
    expect(await values('controller')).toEqual([...CONTROLLER_NAMES]);
    expect(await values('fitness')).toEqual(Object.keys(PROFILES));
    expect(await values('task')).toEqual([...TASK_NAMES]);
    expect(await values('body')).toEqual([...BODY_MODES]);
    // the range is an evolving body's alone
    expect(await page.locator('#body-range').isVisible()).toBe(false);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '4');
    await page.fill('#generations', '1');
    const id = await startRun(page, ' · generation 1 of 1');
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    expect(await page.locator('#body tbody tr').first().textContent()).toMatch(/as drawn/);
    expect(await page.locator('#body-view').isVisible()).toBe(false);
    // a fixed body is a config without one, as the CLI's
    expect(JSON.parse(readFileSync(join(runsDir, id, 'config.json'), 'utf8')).config).not.toHaveProperty('body');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('runs an evolving body the form asks for, and shows each bone drawn → evolved with its change', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '6');
    await page.fill('#generations', '2');
    await page.selectOption('#body', 'proportions');
    expect(await page.locator('#body-range').isVisible()).toBe(true);
    await page.fill('#body-range', '0.3');
    const id = await startRun(page, ' · generation 2 of 2');
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    const elite = readEliteFile(join(runsDir, id, 'elite.json'));
    expect(elite.config).toBeDefined();
    expect(JSON.parse(readFileSync(join(runsDir, id, 'elite.json'), 'utf8')).config).toMatchObject({ body: 'proportions', bodyRange: 0.3 });
    const rows = await page.locator('#body tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
    const drawn = bodySizes(elite.drawnModel);
    const evolved = bodySizes(elite.model);
    const ids = Object.keys(drawn.bones);
    expect(rows.map((r) => r[0])).toEqual([...ids, 'whole body']);
    // each bone's length, in the library's numbers, to the centimetre
    ids.forEach((b, i) => {
      const cm = (x) => `${Math.round(x * 100)} cm`;
      expect(rows[i][1]).toMatch(new RegExp(`^${cm(drawn.bones[b].length)} → ${cm(evolved.bones[b].length)} \\([+−]\\d+%\\)$`));
    });
    expect(rows.at(-1)[2]).toBe('proportions, ±30%');
    // and the two bodies drawn side by side: pixels of the bones' colour in both halves
    expect(await page.locator('#body-view').isVisible()).toBe(true);
    await page.locator('#body-view').screenshot({ path: join(runsDir, 'body-view.png') });
    const halves = await page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('body-view'));
      const { data, width, height } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
      const count = [0, 0];
      for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) {
        const k = 4 * (y * width + x);
        if (data[k + 2] > data[k] + 40 && data[k + 2] > 100) count[x < width / 2 ? 0 : 1] += 1; // the bones' blue
      }
      return count;
    });
    expect(halves[0]).toBeGreaterThan(100);
    expect(halves[1]).toBeGreaterThan(100);
    expect(errors).toEqual([]);
    await context.close();
  });
});
