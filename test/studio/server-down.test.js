// The studio server going away under an open page, in Chromium: the page
// says so over everything (role="alert"), stops offering what needs the
// server and stops counting time left, and comes back by itself when a
// server answers on the same port again.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, waitText } from './page.js';

describeWith(['chromium'], 'studio: the server goes away and comes back', () => {
  let studio;
  let browser;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-down-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  it('shows that the server is unreachable, disables what needs it, and recovers when it returns', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '4');
    await page.fill('#generations', '2');
    const id = await startRun(page);
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    expect(await page.isHidden('#server-down')).toBe(true);
    const { port } = studio;
    await studio.close();
    studio = null;
    const alert = page.getByRole('alert');
    await alert.waitFor({ state: 'visible', timeout: 10_000 });
    expect(await alert.textContent()).toMatch(/^The studio server does not answer/);
    for (const sel of ['#start', '#pause', '#stop', '#import']) expect(await page.isDisabled(sel), sel).toBe(true);
    expect(await page.locator('#runs-body button:enabled').count()).toBe(0);
    expect(await page.textContent('#run-status')).toBe(`${id}: the studio server does not answer · last heard: finished, generation 2 of 2`);
    // back on the same port: the page notices by itself
    studio = await startStudio({ port, runsDir, workers: 1 });
    await alert.waitFor({ state: 'hidden', timeout: 10_000 });
    expect(await page.isEnabled('#start')).toBe(true);
    expect(await page.isEnabled('#import')).toBe(true);
    expect(await page.locator(`#runs-body tr[data-id="${id}"] button:enabled`).count()).toBeGreaterThan(0);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`));
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});
