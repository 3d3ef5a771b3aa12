// The studio with nothing to install: `npm run build:site` into a folder,
// served by a plain static file server under a sub-path (no studio server),
// opened in Chromium. The page evolves a mudfish on its Web Workers (and a
// human under the walk recipe's CMA-ES, simbicon and locomotion), makes no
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
import { deflateRawSync } from 'node:zlib';
import { buildSite } from '../../scripts/build-site.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { serveStatic } from '../support/static-server.js';
import { waitText, openAdvanced } from './page.js';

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

  /** A fresh profile whose navigator says it has `cores` cores: the page starts min(cores, 4) workers. */
  async function contextWith(cores) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
    await context.addInitScript((n) => Object.defineProperty(Navigator.prototype, 'hardwareConcurrency', { get: () => n }), cores);
    return context;
  }

  /** The run folder of run `id`, downloaded from the runs list and unzipped; its path. */
  async function downloadRun(page, id, where) {
    const button = page.locator(`#runs-body tr[data-id="${id}"] button[data-action="download"]`);
    await button.waitFor({ timeout: 10_000 });
    const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
    const zip = join(dir, `${where}.zip`);
    await download.saveAs(zip);
    const unzip = spawnSync('python3', ['-m', 'zipfile', '-e', zip, join(dir, where)], { encoding: 'utf8' });
    expect(unzip.status, unzip.stderr).toBe(0);
    return join(dir, where, id);
  }

  async function settings(page) {
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', String(SETTINGS.population));
    await page.fill('#generations', String(SETTINGS.generations));
    await page.fill('#seed', String(SETTINGS.seed));
  }

  async function open(context) {
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(site.url);
    await page.waitForFunction(() => window.studio?.ready, null, { timeout: 30_000 });
    await openAdvanced(page);
    return { page, errors };
  }

  const read = (d, f) => JSON.parse(readFileSync(join(d, f), 'utf8'));
  /** elite.json's chromosome and fitness as text: JSON holds every float64's shortest round trip, so equal text is equal bits */
  const bitsOf = (doc) => JSON.stringify({ generation: doc.generation, chromosome: doc.chromosome, fitness: doc.fitness });
  let cliElite;
  let shareUrl;

  it('evolves a mudfish on 4 workers, byte-identical to skelevo evolve, with no /api/ request, and hands the run over to the CLI', async () => {
    const context = await contextWith(4);
    const { page, errors } = await open(context);
    expect(await page.locator('#home').textContent()).toMatch(/^static page: runs evolve in this browser/);
    await settings(page);
    await page.click('#start');
    await page.waitForFunction(() => window.studio.run?.id, null, { timeout: 30_000 });
    const id = await page.evaluate(() => window.studio.run.id);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`), 120_000);
    // the population view, fed by the page's own runner, simulates each generation again on the main thread's engine
    await page.locator('#population-view').scrollIntoViewIfNeeded();
    await waitText(page, '#population-status', new RegExp(`^generation \\d+: \\d+ creatures of ${SETTINGS.population}.*all \\d+ scored exactly as on this page's workers`), 60_000);
    const pageRun = await downloadRun(page, id, 'four');

    // the same settings given to the CLI
    const cliRun = join(dir, 'cli');
    const cli = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--population', String(SETTINGS.population), '--generations', String(SETTINGS.generations),
      '--seed', String(SETTINGS.seed), '--workers', '1', '--out', cliRun], { encoding: 'utf8' });
    expect(cli.status, cli.stderr).toBe(0);
    const mine = read(pageRun, 'elite.json');
    cliElite = read(cliRun, 'elite.json');
    expect(read(pageRun, 'config.json').config).toEqual(read(cliRun, 'config.json').config);
    expect(bitsOf(mine)).toBe(bitsOf(cliElite));
    const lines = (d, f) => readFileSync(join(d, f), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const strip = (r) => { const { seconds, ...rest } = r; return rest; };
    expect(lines(pageRun, 'generations.jsonl').map(strip)).toEqual(lines(cliRun, 'generations.jsonl').map(strip));
    expect(readFileSync(join(pageRun, 'elites.jsonl'), 'utf8')).toBe(readFileSync(join(cliRun, 'elites.jsonl'), 'utf8'));
    // every generation's champions, kept in the page as the CLI writes them
    expect(readFileSync(join(pageRun, 'champions.jsonl'), 'utf8')).toBe(readFileSync(join(cliRun, 'champions.jsonl'), 'utf8'));

    // the CLI replays the page's elite exactly
    const replay = spawnSync(process.execPath, [BIN, 'replay', join(pageRun, 'elite.json'), '--json'], { encoding: 'utf8' });
    expect(replay.status, replay.stderr).toBe(0);
    expect(JSON.parse(replay.stdout).fitness.total).toBe(mine.fitness.total);

    // its checkpoint, sealed in the page, resumes in the CLI: run on to more generations, it ends where a CLI run of as many does
    const more = String(SETTINGS.generations + 2);
    const resumed = spawnSync(process.execPath, [BIN, 'evolve', '--resume', pageRun, '--generations', more, '--workers', '1', '--quiet'], { encoding: 'utf8' });
    expect(resumed.status, resumed.stderr).toBe(0);
    const longer = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--population', String(SETTINGS.population), '--generations', more,
      '--seed', String(SETTINGS.seed), '--workers', '1', '--out', join(dir, 'cli-longer'), '--quiet'], { encoding: 'utf8' });
    expect(longer.status, longer.stderr).toBe(0);
    expect(bitsOf(read(pageRun, 'elite.json'))).toBe(bitsOf(read(join(dir, 'cli-longer'), 'elite.json')));
    expect(readFileSync(join(pageRun, 'elites.jsonl'), 'utf8')).toBe(readFileSync(join(dir, 'cli-longer', 'elites.jsonl'), 'utf8'));
    expect(readFileSync(join(pageRun, 'champions.jsonl'), 'utf8')).toBe(readFileSync(join(dir, 'cli-longer', 'champions.jsonl'), 'utf8'));

    // a link to the creature, the settings and the elite the replay shows (the run's last)
    await waitText(page, '#replay-caption', new RegExp(`generation ${mine.generation}`), 30_000);
    await page.click('#share');
    await waitText(page, '#share-message', /characters: the creature, the settings and the elite shown/);
    shareUrl = await page.locator('#share-url').inputValue();
    process.stdout.write(`static site: share link of the mudfish with its elite: ${shareUrl.length} characters\n`);

    // kept in IndexedDB: a reload lists it
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await page.locator(`#runs-body tr[data-id="${id}"]`).waitFor();
    expect(await page.locator(`#runs-body tr[data-id="${id}"]`).textContent()).toMatch(/finished/);

    expect(site.requests.filter((p) => p.includes('/api/'))).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 300_000);

  it('evolves a human under the walk recipe\'s settings (locomotion, simbicon, CMA-ES) to the elite skelevo evolve gives, bit for bit: the core computes with lib/math, not the browser\'s Math', async () => {
    const context = await contextWith(2);
    const { page, errors } = await open(context);
    await page.selectOption('#preset', 'human');
    for (const [id, value] of [['fitness', 'locomotion'], ['controller', 'simbicon'], ['optimizer', 'cmaes']]) await page.selectOption(`#${id}`, value);
    await page.fill('#generations', '3');
    await page.fill('#seed', '1');
    // 4 s evaluations, to keep the test short (3 generations bound CMA-ES's growth, so 20 s would pass the limits too)
    await page.fill('#locomotion-seconds', '4');
    await page.click('#start');
    await page.waitForFunction(() => window.studio.run?.id, null, { timeout: 60_000 });
    const id = await page.evaluate(() => window.studio.run.id);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`), 240_000);
    const pageRun = await downloadRun(page, id, 'walk');
    const { config } = read(pageRun, 'config.json');
    expect(config).toMatchObject({ fitness: 'locomotion', controller: 'simbicon', optimizer: 'cmaes', generations: 3, seed: 1 });

    // the page's settings (its population field sets CMA-ES's λ) given to the CLI
    const cliRun = join(dir, 'cli-walk');
    const cli = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'human', '--config', join(pageRun, 'config.json'), '--workers', '1', '--out', cliRun, '--quiet'], { encoding: 'utf8' });
    expect(cli.status, cli.stderr).toBe(0);
    expect(read(cliRun, 'config.json').config).toEqual(config);
    expect(bitsOf(read(pageRun, 'elite.json'))).toBe(bitsOf(read(cliRun, 'elite.json')));
    const lines = (d, f) => readFileSync(join(d, f), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const strip = (r) => { const { seconds, ...rest } = r; return rest; };
    expect(lines(pageRun, 'generations.jsonl').map(strip)).toEqual(lines(cliRun, 'generations.jsonl').map(strip));
    expect(readFileSync(join(pageRun, 'elites.jsonl'), 'utf8')).toBe(readFileSync(join(cliRun, 'elites.jsonl'), 'utf8'));
    expect(errors).toEqual([]);
    await context.close();
  }, 400_000);

  it('gives the same elite on 1 worker, reloaded mid-run: the tab takes its run up again from its last generation', async () => {
    const context = await contextWith(1);
    const { page, errors } = await open(context);
    await settings(page);
    await page.click('#start');
    const id = (await waitText(page, '#run-status', /^mudfish-[\w-]+: generation [12] of \d+/, 60_000)).split(':')[0];
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    // taken up again, not finished before the reload (which would test nothing)
    await waitText(page, '#run-status', new RegExp(`^${id}: generation [1-3] of ${SETTINGS.generations}`), 60_000);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`), 120_000);
    const pageRun = await downloadRun(page, id, 'one');
    expect(bitsOf(read(pageRun, 'elite.json'))).toBe(bitsOf(cliElite));
    const generations = readFileSync(join(pageRun, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l).generation);
    expect(generations).toEqual([...Array(SETTINGS.generations).keys()]);
    expect(errors).toEqual([]);
    await context.close();
  }, 300_000);

  it('opens a share link in a fresh profile: the creature, the settings and the elite, and start evolves the same elite', async () => {
    expect(shareUrl).toMatch(/#share=1\./);
    const context = await contextWith(2);
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(shareUrl);
    await page.waitForFunction(() => window.studio?.ready);
    await waitText(page, '#share-message', /^opened a share link: mudfish, with its elite in the replay/);
    await waitText(page, '#elite-result', 'imported: replays to its recorded fitness exactly', 30_000);
    expect(await page.locator('#population').inputValue()).toBe(String(SETTINGS.population));
    expect(await page.locator('#seed').inputValue()).toBe(String(SETTINGS.seed));
    await page.click('#start');
    await page.waitForFunction(() => window.studio.run?.id, null, { timeout: 30_000 });
    const id = await page.evaluate(() => window.studio.run.id);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`), 120_000);
    expect(bitsOf(read(await downloadRun(page, id, 'shared'), 'elite.json'))).toBe(bitsOf(cliElite));

    // run folders uploaded back: the first test's download (stored entries), and the CLI's run directory zipped by another tool (deflated)
    await page.setInputFiles('#import-run', join(dir, 'four.zip'));
    const imported = (await waitText(page, '#import-run-message', /^imported four\.zip as run /)).replace('imported four.zip as run ', '');
    await page.locator(`#runs-body tr[data-id="${imported}"]`).waitFor();
    const zipped = spawnSync('python3', ['-c', 'import sys, zipfile, os\nz = zipfile.ZipFile(sys.argv[1], "w", zipfile.ZIP_DEFLATED)\nfor f in os.listdir(sys.argv[2]): z.write(os.path.join(sys.argv[2], f), "cli/" + f)',
      join(dir, 'cli.zip'), join(dir, 'cli')], { encoding: 'utf8' });
    expect(zipped.status, zipped.stderr).toBe(0);
    await page.setInputFiles('#import-run', join(dir, 'cli.zip'));
    const cliId = (await waitText(page, '#import-run-message', /^imported cli\.zip as run /)).replace('imported cli.zip as run ', '');
    await page.locator(`#runs-body tr[data-id="${cliId}"] button[data-action="open"]`).click();
    await waitText(page, '#run-status', new RegExp(`^${cliId}: finished · generation ${SETTINGS.generations} of ${SETTINGS.generations}`));
    await waitText(page, '#replay-caption', new RegExp(`generation ${cliElite.generation}`), 30_000);
    expect(errors).toEqual([]);
    await context.close();
  }, 300_000);

  it('lists a run another tab is running as running elsewhere, with neither resume nor delete, and as stopped once that tab is gone', async () => {
    const context = await contextWith(2);
    const one = await open(context);
    await settings(one.page);
    await one.page.fill('#generations', '400');
    await one.page.click('#start');
    const id = (await waitText(one.page, '#run-status', /^mudfish-[\w-]+: generation [1-9]\d* of 400/, 60_000)).split(':')[0];
    const two = await open(context);
    const row = two.page.locator(`#runs-body tr[data-id="${id}"]`);
    await row.waitFor();
    expect(await row.locator('td').nth(1).textContent()).toMatch(/^running elsewhere: \d+ of 400$/);
    expect(await row.locator('button').evaluateAll((bs) => bs.map((b) => b.dataset.action))).toEqual(['open', 'download']);
    // the tab running it closes: its lock goes with it, and the run is stopped, to be resumed
    await one.page.close();
    await two.page.waitForFunction((rid) => /^stopped: \d+ of 400$/.test(document.querySelector(`#runs-body tr[data-id="${rid}"] td:nth-of-type(2)`)?.textContent ?? ''), id, { timeout: 30_000 });
    expect(await row.locator('button').evaluateAll((bs) => bs.map((b) => b.dataset.action))).toEqual(['open', 'resume', 'delete', 'download']);
    expect(one.errors.concat(two.errors)).toEqual([]);
    await context.close();
  }, 300_000);

  it('lists a run whose IndexedDB record is past the studio\'s limits as unreadable, with the reason, and deletes it', async () => {
    const context = await contextWith(2);
    const { page, errors } = await open(context);
    const skeleton = JSON.parse(readFileSync(fileURLToPath(new URL('../../fixtures/mudfish.json', import.meta.url)), 'utf8'));
    // what any script of the site's origin could write into the page's store
    await page.evaluate(`new Promise((resolve, reject) => {
      const r = indexedDB.open('skelevo-studio', 1);
      r.onsuccess = () => {
        const t = r.result.transaction(['runs'], 'readwrite');
        t.objectStore('runs').put({ id: 'forged', creature: 'forged', skeleton: ${JSON.stringify({ ...skeleton, bones: Array.from({ length: 500 }, () => skeleton.bones[0]) })},
          config: { generations: 4 }, created: 1, updated: 1, state: 'finished', generations: 4 });
        t.oncomplete = () => resolve(undefined);
        t.onerror = () => reject(t.error);
      };
      r.onerror = () => reject(r.error);
    })`);
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    const row = page.locator('#runs-body tr[data-id="forged"]');
    await row.waitFor();
    expect(await row.locator('td').nth(1).textContent()).toBe('unreadable');
    expect(await row.locator('td').nth(1).getAttribute('title')).toMatch(/bones: expected at most 64 bones \(the studio's limit\), found 500/);
    page.once('dialog', (d) => d.accept());
    await row.locator('button[data-action="delete"]').click();
    await row.waitFor({ state: 'detached' });
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('refuses a hostile link in one line, at once: a deflate bomb, a deep nest, a skeleton past the limits, garbage', async () => {
    const link = (json) => `${site.url}#share=1.${deflateRawSync(Buffer.from(typeof json === 'string' ? json : JSON.stringify(json))).toString('base64url')}`;
    const skeleton = JSON.parse(readFileSync(fileURLToPath(new URL('../../fixtures/mudfish.json', import.meta.url)), 'utf8'));
    const cases = [
      [`${site.url}#share=1.${deflateRawSync(Buffer.alloc(64 * 1024 * 1024, 32)).toString('base64url')}`, /^share link: inflates to more than 2 MiB/],
      [link(`${'['.repeat(100_000)}${']'.repeat(100_000)}`), /^share link: nests arrays and objects deeper/],
      [link({ kind: 'skelevo-share', version: 1, skeleton, options: { populationSize: 1e9 } }), /^share link: .*populationSize/],
      [link({ kind: 'skelevo-share', version: 1, skeleton: { ...skeleton, bones: Array.from({ length: 5000 }, () => skeleton.bones[0]) }, options: {} }), /^share link: .*bones/],
      [`${site.url}#share=1.%%%not-base64`, /^share link: is not a skelevo link/],
      [`${site.url}#share=1.${Buffer.from('not deflate at all').toString('base64url')}`, /^share link: is damaged/],
    ];
    const context = await contextWith(2);
    for (const [url, message] of cases) {
      const page = await context.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(url);
      await page.waitForFunction(() => window.studio?.ready, null, { timeout: 30_000 });
      const text = await page.locator('#share-message').textContent();
      expect(text).toMatch(message);
      expect(text).not.toMatch(/\n/);
      // read and refused in moments, whatever the link inflates to: in Node each takes 15-130 ms here; the page's
      // awaits share its thread with the rest of its start, on a machine other work shares
      expect(await page.evaluate(() => window.studio.shareMs)).toBeLessThan(5000);
      expect(errors).toEqual([]);
      await page.close();
    }

    // a run folder past the bounds, refused before it is inflated
    const bomb = join(dir, 'bomb.zip');
    const made = spawnSync('python3', ['-c', 'import sys, zipfile\nz = zipfile.ZipFile(sys.argv[1], "w", zipfile.ZIP_DEFLATED)\nz.writestr("r/config.json", b" " * (64 << 20))', bomb], { encoding: 'utf8' });
    expect(made.status, made.stderr).toBe(0);
    const page = await context.newPage();
    await page.goto(site.url);
    await page.waitForFunction(() => window.studio?.ready);
    await page.setInputFiles('#import-run', bomb);
    expect(await waitText(page, '#import-run-message', /^import failed: /)).toMatch(/^import failed: bomb\.zip: r\/config\.json: is 67108864 bytes, more than skelevo reads of such a run file \(2097152, the studio's limit\)$/);

    // no link to a drawing that is not a skeleton yet: the share box gives the editor's own reason
    await page.click('#clear');
    await page.click('#share');
    expect(await waitText(page, '#share-message', /^the skeleton/)).toBe('the skeleton is not valid yet: draw a torso to start');
    await context.close();
  }, 300_000);
});
