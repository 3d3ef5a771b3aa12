// A MAP-Elites run in the static page, in Chromium: when it ends its archive
// (made from the state the page keeps in IndexedDB) appears in the same
// panel as the studio server's, a cell plays its elite, and it is still there
// after a reload; the downloaded run folder holds archive.json as the CLI
// writes it, so that `skelevo replay --cell N` replays a cell exactly.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import { buildSite } from '../../scripts/build-site.js';
import { readArchiveFile } from '../../lib/node/documents/archive-file.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { serveStatic } from '../support/static-server.js';
import { waitText, fitnessIn, openAdvanced } from './page.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));

describeWith(['chromium'], 'the static page: a MAP-Elites run and its archive', () => {
  let dir;
  let site;
  let browser;
  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'skelevo-site-archive-'));
    buildSite({ out: join(dir, 'site') });
    site = await serveStatic(join(dir, 'site'));
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await site?.close(); if (dir) rmSync(dir, { recursive: true, force: true }); });

  it('shows the archive of a finished run, replays a cell, keeps it over a reload, and downloads it for skelevo replay --cell', async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(site.url);
    await page.waitForFunction(() => window.studio?.ready, null, { timeout: 30_000 });
    await openAdvanced(page); // the settings below sit under the Evolve form's "advanced"
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '10');
    await page.fill('#generations', '6');
    await page.fill('#seed', '3');
    await page.selectOption('#optimizer', 'map-elites');
    await page.click('#start');
    await page.waitForFunction(() => window.studio.run?.id, null, { timeout: 30_000 });
    const id = await page.evaluate(() => window.studio.run.id);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`), 120_000);
    await page.waitForFunction(() => window.studio.archive, null, { timeout: 30_000 });
    const shown = await page.evaluate(() => window.studio.archive);
    expect(shown.runId).toBe(id);
    expect(shown.cells).toBeGreaterThan(1);
    expect(await page.locator('#archive-grid button').count()).toBe(shown.cells);
    expect(await page.textContent('#archive-caption')).toMatch(new RegExp(`^${shown.cells} of 100 cells filled`));

    // the downloaded folder's archive.json: the CLI reads it, and replays a cell of it exactly
    const button = page.locator(`#runs-body tr[data-id="${id}"] button[data-action="download"]`);
    const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
    const zip = join(dir, 'run.zip');
    await download.saveAs(zip);
    const unzip = spawnSync('python3', ['-m', 'zipfile', '-e', zip, join(dir, 'run')], { encoding: 'utf8' });
    expect(unzip.status, unzip.stderr).toBe(0);
    const runDir = join(dir, 'run', id);
    const archive = readArchiveFile(join(runDir, 'archive.json'));
    expect(archive.cells.length).toBe(shown.cells);
    // the same settings given to the CLI: the same archive, cell for cell (the default fitness and controller call no Math function the two round apart)
    const cli = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--population', '10', '--generations', '6', '--seed', '3', '--optimizer', 'map-elites',
      '--workers', '1', '--out', join(dir, 'cli'), '--quiet'], { encoding: 'utf8' });
    expect(cli.status, cli.stderr).toBe(0);
    const theirs = readArchiveFile(join(dir, 'cli', 'archive.json'));
    const cellsOf = (a) => a.cells.map((c) => ({ index: c.index, bin: c.bin, descriptor: c.descriptor, chromosome: c.elite.chromosome, fitness: c.elite.fitness, generation: c.elite.generation }));
    expect(cellsOf(archive)).toEqual(cellsOf(theirs));
    for (const k of ['generation', 'evaluations', 'coverage', 'qdScore', 'qdScoreOffset', 'descriptor']) expect(archive[k], k).toEqual(theirs[k]);
    const best = [...archive.cells].sort((a, b) => b.elite.fitness.total - a.elite.fitness.total)[0];
    const replay = spawnSync(process.execPath, [BIN, 'replay', '--cell', String(best.index), runDir, '--json'], { encoding: 'utf8' });
    expect(replay.status, replay.stderr).toBe(0);
    expect(JSON.parse(replay.stdout).fitness.total).toBe(best.elite.fitness.total);
    // written as the CLI writes it: two-space JSON and a newline
    expect(readFileSync(join(runDir, 'archive.json'), 'utf8')).toBe(`${JSON.stringify(JSON.parse(readFileSync(join(runDir, 'archive.json'), 'utf8')), null, 2)}\n`);

    // the best cell, picked by its name, plays its elite to the fitness the archive recorded
    const name = `cell ${best.index}: upright ${best.descriptor[0].toFixed(2)}, tilt ${best.descriptor[1].toFixed(2)}`;
    await page.getByRole('button', { name: new RegExp(`^${name}`) }).click();
    const caption = await waitText(page, '#replay-caption', new RegExp(`archive cell ${best.index} \\(upright [\\d.]+, tilt [\\d.]+\\) of run ${id}: fitness`));
    expect(fitnessIn(caption).toFixed(1)).toBe(best.elite.fitness.total.toFixed(1));
    expect((await page.evaluate(() => window.studio.replay)).fitness.total).toBe(best.elite.fitness.total);

    // kept in IndexedDB: after a reload, opening the run shows its archive again
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await page.locator(`#runs-body tr[data-id="${id}"] button[data-action="open"]`).click();
    await page.waitForFunction((rid) => window.studio.archive?.runId === rid, id, { timeout: 30_000 });
    expect(await page.evaluate(() => window.studio.archive.cells)).toBe(shown.cells);
    expect(site.requests.filter((p) => p.includes('/api/'))).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 300_000);
});
