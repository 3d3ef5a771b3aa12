#!/usr/bin/env node
// Takes docs/studio.md's screenshot of the studio (docs/media/studio.png) at
// 1280×720, a laptop's screen, with what a first-time user needs on it: the
// spider preset in the editor, the settings and start, 30 generations on the
// chart, the elite replaying mid-walk with its terms, and export. Needs
// Debian's chromium (apt-get install chromium).
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startStudio } from '../lib/node/studio/server.js';
import { launchChromium } from '../test/support/browser.js';

// `runs` in a scratch folder: the page names the folder as `skelevo studio` run from a project would
process.chdir(mkdtempSync(join(tmpdir(), 'skelevo-shot-')));
const studio = await startStudio({ port: 0, runsDir: 'runs' });
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  await page.goto(studio.url);
  await page.waitForFunction(() => window.studio?.ready);
  await page.selectOption('#preset', 'spider');
  await page.fill('#generations', '30');
  await page.click('#start');
  await page.waitForFunction(() => / finished · /.test(document.getElementById('run-status').textContent), null, { timeout: 300_000 });
  await page.waitForFunction(() => /^spider, generation \d+ of run /.test(document.getElementById('replay-caption').textContent));
  // held at a moment of the walk, so that the picture is the same each time it is taken
  await page.click('#play');
  await page.evaluate(() => {
    const scrub = /** @type {HTMLInputElement} */ (document.getElementById('scrub'));
    scrub.value = String(Math.round(Number(scrub.max) * 0.55));
    scrub.dispatchEvent(new Event('input'));
  });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const file = fileURLToPath(new URL('../docs/media/studio.png', import.meta.url));
  await page.screenshot({ path: file });
  console.log(file);
} finally {
  await browser.close();
  await studio.close();
}
