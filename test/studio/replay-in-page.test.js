// Replays in the page, in Chromium on the real server and engine (issue 35):
// the replay panel replays a run's elite and an imported file on this
// browser's own physics, asks the server nothing to replay them, and says
// where it replayed and how the replay compares with the recorded fitness;
// the server replays only what the page cannot (here: a worker that fails to load).
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, waitText, axeViolations, VIEWPORTS } from './page.js';
import { eliteOf } from './http.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];

describeWith(['chromium'], 'replays in the page', () => {
  let studio;
  let browser;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-replay-in-page-')), workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  /** The server's replays the page asked for: POST /api/replay and GET .../elites/N (which replay there). */
  const serverReplays = (page) => {
    const asked = [];
    page.on('request', (r) => { if (/\/api\/replay$|\/api\/runs\/[^/]+\/elites\/\d+$/.test(new URL(r.url()).pathname)) asked.push(r.url()); });
    return asked;
  };

  it('replays a run\'s elite and an imported file in this browser, exactly, asking the server for no replay', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    const asked = serverReplays(page);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '6');
    await page.fill('#seed', '3');
    await page.fill('#generations', '2');
    const id = await startRun(page, ' · generation 2 of 2');
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    expect(await waitText(page, '#replay-where', /^replayed/)).toBe('replayed in this browser: exact');
    expect(await page.evaluate(() => window.studio.replay.replayedIn)).toBe('browser');

    // an import is checked here too: one whose recorded terms are all 0 differs, and the panel says by how much
    const elite = eliteOf(loadPreset('mudfish').document, {}, await loadEngine('box2d-wasm'));
    const file = join(mkdtempSync(join(tmpdir(), 'skelevo-replay-in-page-')), 'mudfish-elite.json');
    writeFileSync(file, JSON.stringify(elite));
    await page.setInputFiles('#import-file', file);
    await waitText(page, '#elite-result', /^imported, but it replays differently: /);
    const where = await waitText(page, '#replay-where', /^replayed in this browser: differs/);
    expect(where).toMatch(/^replayed in this browser: differs from its recorded fitness by [\d.e+-]+ points \(.*total recorded 0\.00, replayed -?[\d,]+\.\d\d/);
    // a document the library refuses is said as the server says it, without asking it
    const bad = join(mkdtempSync(join(tmpdir(), 'skelevo-replay-in-page-')), 'no-skeleton.json');
    writeFileSync(bad, JSON.stringify({ ...elite, skeleton: undefined }));
    await page.setInputFiles('#import-file', bad);
    await waitText(page, '#elite-result', /^import failed: no-skeleton\.json: .*skeleton/);
    expect(asked).toEqual([]);
    expect(await axeViolations(page, AXE_TAGS)).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('asks the server when this browser cannot replay, and says so', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    // the page's replay worker does not load: as in a browser without module workers
    await page.route('**/replay-worker.js', (route) => route.abort());
    const asked = serverReplays(page);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '6');
    await page.fill('#seed', '4');
    await page.fill('#generations', '2');
    const id = await startRun(page, ' · generation 2 of 2');
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    expect(await waitText(page, '#replay-where', /^replayed/)).toMatch(/^replayed on the server \(this browser could not: .+\): exact$/);
    expect(asked.length).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});
