// A studio whose machine has no node-canvas, in Chromium: the page says up
// front that it cannot make a GIF, beside the button, which is greyed out
// (rather than looking available and failing after the click). The package
// is hidden from the server's process as on such a machine.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawn } from 'node:child_process';
import { once } from 'node:events';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, waitText } from './page.js';
import { eliteOf } from './http.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const HOOK = fileURLToPath(new URL('../fixtures/hide-canvas.js', import.meta.url));

describeWith(['chromium'], 'studio without node-canvas', () => {
  let child;
  let url;
  let browser;
  beforeAll(async () => {
    const runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-nocanvas-'));
    child = spawn(process.execPath, ['--import', HOOK, BIN, 'studio', '--port', '0', '--runs', runsDir, '--workers', '1'], { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    while (!/on (http:\S+)/.test(out)) out += (await once(child.stdout, 'data'))[0];
    url = /on (http:\S+)/.exec(out)[1];
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => {
    await browser?.close();
    if (child && child.exitCode === null) { child.kill('SIGTERM'); await once(child, 'exit'); }
  });

  it('greys out "download GIF" with its reason, while an elite plays', async () => {
    const { page, errors, context } = await openPage(browser, { url });
    const elite = eliteOf(loadPreset('mudfish').document, {}, await loadEngine('box2d-wasm'));
    await page.fill('#elite-json', JSON.stringify(elite));
    await page.click('#import');
    await waitText(page, '#replay-caption', /^mudfish, generation 0, imported/);
    await waitText(page, '#gif-note', 'GIF: the server has no node-canvas');
    expect(await page.isDisabled('#download-gif')).toBe(true);
    expect(await page.getAttribute('#download-gif', 'title')).toMatch(/^rendering needs node-canvas/);
    // the rest of the panel works as ever
    expect(await page.isEnabled('#download-elite')).toBe(true);
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);
});
