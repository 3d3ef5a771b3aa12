// The studio in a real browser (Debian's Chromium driven by playwright-core):
// draw a 3-bone creature with the mouse, watch the JSON and validation
// follow, run 5 generations, see the chart and replay update, export the
// elite and check that the CLI replays it to the same fitness. In CI this
// always runs; elsewhere it is skipped only when Chromium is not installed.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { existsSync, mkdtempSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import pixelmatch from 'pixelmatch';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadCanvas } from '../../lib/node/render/canvas.js';
import { describeWith, itWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { drag as dragTo, shownDoc, openAdvanced } from './page.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const GOLDEN = fileURLToPath(new URL('../golden/studio/editor.png', import.meta.url));

describeWith(['chromium'], 'studio in a browser', () => {
  let studio;
  let browser;
  let page;
  const errors = [];
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-ui-')), workers: 2 });
    browser = await launchChromium();
    page = await browser.newPage({ viewport: { width: 1520, height: 1100 }, deviceScaleFactor: 1 });
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(studio.url);
    await page.waitForFunction(() => window.studio?.ready);
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  const drag = (a, b) => dragTo(page, a, b);
  const doc = () => shownDoc(page);

  it('draws a torso and two jointed legs with the mouse; the JSON and live validation follow', async () => {
    await drag([0, 0.6], [1, 0.6]);
    await drag([0.2, 0.6], [0, 0.05]);
    await drag([0.8, 0.6], [1, 0.05]);
    await page.waitForFunction(() => document.getElementById('validation').textContent === 'valid: 3 bones, 2 joints');
    const d = await doc();
    expect(d.bones.map((b) => [b.id, b.parent])).toEqual([['torso', undefined], ['bone1', 'torso'], ['bone2', 'torso']]);
    expect(d.bones[0]).toMatchObject({ from: [0, 0.6], to: [1, 0.6] }); // snapped to the 5 cm grid
    // a drag that starts off every bone makes no bone (it pans the view)
    await drag([2.5, 2], [3, 2]);
    expect((await doc()).bones).toHaveLength(3);
  });

  it('undoes and redoes, and reports an invalid edit with the library’s message', async () => {
    await page.click('#undo');
    expect((await doc()).bones).toHaveLength(2);
    await page.click('#redo');
    expect((await doc()).bones).toHaveLength(3);
    const d = await doc();
    d.bones[2].parent = 'shin';
    await page.fill('#json', JSON.stringify(d));
    await page.waitForFunction(() => document.getElementById('validation').textContent.includes('unknown bone'));
    expect(await page.locator('#validation').textContent()).toBe('skeleton: bones[2].parent: unknown bone "shin"');
    await page.click('#undo');
    await page.waitForFunction(() => document.getElementById('validation').textContent === 'valid: 3 bones, 2 joints');
  });

  itWith(['canvas'], 'looks like its golden screenshot (within a tolerance for fonts and anti-aliasing)', async () => {
    const shot = await page.locator('#editor').screenshot();
    // A missing golden fails: writing it here would compare it with itself.
    if (process.env.UPDATE_GOLDEN) writeFileSync(GOLDEN, shot);
    else if (!existsSync(GOLDEN)) throw new Error(`missing golden screenshot ${GOLDEN} (UPDATE_GOLDEN=1 writes it)`);
    const { createCanvas, loadImage } = await loadCanvas();
    const rgba = async (buf) => {
      const img = await loadImage(buf);
      const c = createCanvas(img.width, img.height);
      c.getContext('2d').drawImage(img, 0, 0);
      return { data: c.getContext('2d').getImageData(0, 0, img.width, img.height).data, w: img.width, h: img.height };
    };
    const a = await rgba(shot);
    const b = await rgba(readFileSync(GOLDEN));
    expect([a.w, a.h]).toEqual([b.w, b.h]);
    expect(pixelmatch(a.data, b.data, null, a.w, a.h, { threshold: 0.15 })).toBeLessThan(a.w * a.h * 0.01);
  });

  it('runs 5 generations live: the chart, the elites list and the replay update', async () => {
    await openAdvanced(page); // generations sit under the Evolve form's "advanced"
    await page.fill('#generations', '5');
    await page.click('#start');
    await page.waitForFunction(() => / finished · generation 5 of 5/.test(document.getElementById('run-status').textContent), null, { timeout: 60_000 });
    const state = await page.evaluate(() => ({ gens: window.studio.generations.length, frames: window.studio.framesDrawn }));
    expect(state.gens).toBe(5);
    await page.waitForFunction((n) => window.studio.framesDrawn > n + 5, state.frames);
    expect(await page.locator('#elites-list option').count()).toBeGreaterThanOrEqual(1);
    expect(await page.locator('#terms').textContent()).toMatch(/total/);
    // the chart and the replay have drawn something other than background
    for (const id of ['#chart', '#replay']) {
      const colours = await page.evaluate((sel) => {
        const c = document.querySelector(sel);
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        const seen = new Set();
        for (let i = 0; i < d.length; i += 4 * 97) seen.add(`${d[i]},${d[i + 1]},${d[i + 2]}`);
        return seen.size;
      }, id);
      expect(colours, id).toBeGreaterThan(4);
    }
  });

  it('exports the elite as JSON that the CLI replays to the same fitness, and imports it back', async () => {
    await page.click('#export');
    const text = await page.locator('#elite-json').inputValue();
    const elite = JSON.parse(text);
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-studio-export-'));
    writeFileSync(join(dir, 'elite.json'), text);
    const r = spawnSync(process.execPath, [BIN, 'replay', join(dir, 'elite.json')], { encoding: 'utf8' });
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/fitness matches the recording exactly/);
    expect(r.stdout).toContain(elite.fitness.total.toFixed(4));
    await page.click('#import');
    await page.waitForFunction(() => document.getElementById('elite-result').textContent.startsWith('imported'));
    expect(await page.locator('#elite-result').textContent()).toBe('imported: replays to its recorded fitness exactly');
    expect(errors).toEqual([]);
  });
});
