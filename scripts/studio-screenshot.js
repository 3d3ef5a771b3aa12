#!/usr/bin/env node
// Takes the README's screenshot of the studio (docs/media/studio.png): the
// spider preset loaded, 30 generations run, an elite replaying. Needs
// Debian's chromium (apt-get install chromium).
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startStudio } from '../lib/node/studio/server.js';

const studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-shot-')) });
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'] });
try {
  const page = await browser.newPage({ viewport: { width: 1520, height: 1000 } });
  await page.goto(studio.url);
  await page.waitForFunction(() => window.studio?.ready);
  await page.selectOption('#preset', 'spider');
  await page.fill('#generations', '30');
  await page.click('#start');
  await page.waitForFunction(() => document.getElementById('run-status').textContent.startsWith('finished'), null, { timeout: 120_000 });
  await page.waitForTimeout(1500);
  const file = fileURLToPath(new URL('../docs/media/studio.png', import.meta.url));
  await page.screenshot({ path: file });
  console.log(file);
} finally {
  await browser.close();
  await studio.close();
}
