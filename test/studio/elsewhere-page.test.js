// A run another process is writing, in the page: the list says "running
// elsewhere" with its writer, offers open and no resume or delete, and the
// run opened shows its chart so far and who writes it. In Chromium, on a
// real studio, beside a real `skelevo evolve`.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, existsSync, readFileSync } from 'node:fs';
import { spawn } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, waitText, VIEWPORTS } from './page.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));

describeWith(['chromium'], 'a run written elsewhere, in the page', () => {
  let studio;
  let browser;
  let page;
  let cli;
  beforeAll(async () => {
    const runsDir = mkdtempSync(join(tmpdir(), 'skelevo-elsewhere-page-'));
    const out = join(runsDir, 'from-the-terminal');
    cli = spawn(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--generations', '100000', '--population', '4', '--steps', '120', '--workers', '1', '--quiet', '--out', out], { stdio: 'ignore' });
    const lines = () => (existsSync(join(out, 'generations.jsonl')) ? readFileSync(join(out, 'generations.jsonl'), 'utf8').split('\n').filter(Boolean).length : 0);
    for (const t0 = Date.now(); lines() < 3;) {
      if (Date.now() - t0 > 30_000) throw new Error('the run did not start');
      await new Promise((r) => setTimeout(r, 50));
    }
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
    ({ page } = await openPage(browser, studio, VIEWPORTS.wide));
  }, 60_000);
  afterAll(async () => {
    cli?.kill('SIGKILL');
    await browser?.close();
    await studio?.close();
  });

  it('is listed as running elsewhere with its writer, can be opened, and offers no resume or delete', async () => {
    const row = '#runs-body tr[data-id="from-the-terminal"]';
    await waitText(page, `${row} td:nth-child(3)`, /^running elsewhere: \d+ of 100000$/);
    expect(await page.locator(`${row} td:nth-child(3)`).getAttribute('title')).toMatch(new RegExp(`^process ${cli.pid} has held it since \\S+ \\(evolve\\)$`));
    expect(await page.locator(`${row} button`).allTextContents()).toEqual(['open']);
    await page.locator(`${row} button`).click();
    await waitText(page, '#run-status', new RegExp(`^from-the-terminal: running elsewhere \\(process ${cli.pid} has held it since \\S+ \\(evolve\\)\\) · generation \\d+ of 100000`));
    await page.waitForFunction(() => (window.studio.generations?.length ?? 0) >= 3);
  }, 60_000);
});
