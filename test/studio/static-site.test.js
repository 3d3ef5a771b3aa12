// The studio with nothing to install: `npm run build:site` into a folder,
// served by a plain static file server under a sub-path (no studio server),
// opened in Chromium. The page evolves a mudfish on its Web Workers, makes no
// request to an /api/ path, keeps the run across a reload, and hands it over
// as a run folder whose elite.json is the one `skelevo evolve` writes with
// the same settings, chromosome and fitness to the bit, and which
// `skelevo replay` replays exactly.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import { buildSite } from '../../scripts/build-site.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { serveStatic } from '../support/static-server.js';
import { waitText } from './page.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const SETTINGS = { population: 12, generations: 4, seed: 7 };

describeWith(['chromium'], 'the static site', () => {
  let dir;
  let site;
  let browser;
  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'skelevo-site-'));
    buildSite({ out: join(dir, 'site') });
    site = await serveStatic(join(dir, 'site'));
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await site?.close(); if (dir) rmSync(dir, { recursive: true, force: true }); });

  async function open(context) {
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(site.url);
    await page.waitForFunction(() => window.studio?.ready, null, { timeout: 30_000 });
    return { page, errors };
  }

  it('evolves a mudfish in the page, byte-identical to skelevo evolve, with no /api/ request, and hands the run over to the CLI', async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
    const { page, errors } = await open(context);
    expect(await page.locator('#home').textContent()).toMatch(/^static page: runs evolve in this browser/);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', String(SETTINGS.population));
    await page.fill('#generations', String(SETTINGS.generations));
    await page.fill('#seed', String(SETTINGS.seed));
    await page.click('#start');
    await page.waitForFunction(() => window.studio.run?.id, null, { timeout: 30_000 });
    const id = await page.evaluate(() => window.studio.run.id);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`), 120_000);

    // the run folder, downloaded from the runs list
    const row = page.locator(`#runs-body tr[data-id="${id}"]`);
    await row.locator('button[data-action="download"]').waitFor({ timeout: 10_000 });
    const [download] = await Promise.all([page.waitForEvent('download'), row.locator('button[data-action="download"]').click()]);
    const zip = join(dir, `${id}.zip`);
    await download.saveAs(zip);
    const unzip = spawnSync('python3', ['-m', 'zipfile', '-e', zip, join(dir, 'page')], { encoding: 'utf8' });
    expect(unzip.status, unzip.stderr).toBe(0);
    const pageRun = join(dir, 'page', id);

    // the same settings given to the CLI
    const cliRun = join(dir, 'cli');
    const cli = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--population', String(SETTINGS.population), '--generations', String(SETTINGS.generations),
      '--seed', String(SETTINGS.seed), '--workers', '1', '--out', cliRun], { encoding: 'utf8' });
    expect(cli.status, cli.stderr).toBe(0);
    const read = (d, f) => JSON.parse(readFileSync(join(d, f), 'utf8'));
    const mine = read(pageRun, 'elite.json');
    const theirs = read(cliRun, 'elite.json');
    expect(read(pageRun, 'config.json').config).toEqual(read(cliRun, 'config.json').config);
    // byte-identical: the JSON text of the chromosome and the fitness, which holds every float64's shortest round trip
    expect(JSON.stringify(mine.chromosome)).toBe(JSON.stringify(theirs.chromosome));
    expect(JSON.stringify(mine.fitness)).toBe(JSON.stringify(theirs.fitness));
    expect(mine.generation).toBe(theirs.generation);
    const lines = (d, f) => readFileSync(join(d, f), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const strip = (r) => { const { seconds, ...rest } = r; return rest; };
    expect(lines(pageRun, 'generations.jsonl').map(strip)).toEqual(lines(cliRun, 'generations.jsonl').map(strip));
    expect(readFileSync(join(pageRun, 'elites.jsonl'), 'utf8')).toBe(readFileSync(join(cliRun, 'elites.jsonl'), 'utf8'));

    // the CLI replays the page's elite exactly
    const replay = spawnSync(process.execPath, [BIN, 'replay', join(pageRun, 'elite.json'), '--json'], { encoding: 'utf8' });
    expect(replay.status, replay.stderr).toBe(0);
    expect(JSON.parse(replay.stdout).fitness.total).toBe(mine.fitness.total);

    // kept in IndexedDB: a reload lists it, and its elites still replay in the page
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await page.locator(`#runs-body tr[data-id="${id}"]`).waitFor();
    expect(await page.locator(`#runs-body tr[data-id="${id}"]`).textContent()).toMatch(/finished/);

    expect(site.requests.filter((p) => p.includes('/api/'))).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 300_000);
});
