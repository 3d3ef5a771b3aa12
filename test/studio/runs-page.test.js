// Runs in the studio page, in Chromium, as people use them: a reload in the
// middle of a run, a double click on start, a second page stopping the first
// page's run, progress and pause, the list of runs with the CLI's runs and a
// broken directory in it, resume and delete, and downloads named for what
// they hold. Real server, real physics; every wait is for a state the page
// shows.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith, itWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, drag, waitText, VIEWPORTS } from './page.js';
import { call } from './http.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));

describeWith(['chromium'], 'studio runs, used for real', () => {
  let studio;
  let browser;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-runs-'));
    const cli = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--generations', '2', '--population', '4', '--workers', '1', '--out', join(runsDir, 'mudfish-cli')], { encoding: 'utf8' });
    expect(cli.status, cli.stderr).toBe(0);
    const natural = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--fitness', 'natural', '--generations', '1', '--population', '4', '--workers', '1', '--out', join(runsDir, 'mudfish-natural')], { encoding: 'utf8' });
    expect(natural.status, natural.stderr).toBe(0);
    mkdirSync(join(runsDir, 'torn'));
    // a run directory skelevo made (its marker), whose config.json was then damaged
    writeFileSync(join(runsDir, 'torn', '.skelevo-run'), '{"kind": "skelevo-run", "version": 1}');
    writeFileSync(join(runsDir, 'torn', 'config.json'), '{"version": 1, "skel');
    mkdirSync(join(runsDir, 'notes'));
    writeFileSync(join(runsDir, 'notes', 'readme.txt'), 'not a run');
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  const liveRuns = async () => (await call(studio.port, '/api/runs')).json().runs.filter((r) => r.live).map((r) => r.id);
  const row = (page, id) => page.locator(`#runs-body tr[data-id="${id}"]`);
  async function settings(page, { population = 6, generations }) {
    await page.fill('#population', String(population));
    await page.fill('#generations', String(generations));
  }

  it('keeps the drawing across a reload and comes back to the run still going, with its chart and its stop', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await drag(page, [0, 0.6], [1, 0.6]);
    await drag(page, [0.2, 0.6], [0, 0.05]);
    await drag(page, [0.8, 0.6], [1, 0.05]);
    await waitText(page, '#validation', 'valid: 3 bones, 2 joints');
    await settings(page, { generations: 400 });
    await page.click('#start');
    const before = await waitText(page, '#run-status', /: generation [2-9]\d* of 400/);
    const id = before.split(':')[0];
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    // the drawing is the one drawn, not an empty editor
    await waitText(page, '#validation', 'valid: 3 bones, 2 joints');
    expect(JSON.parse(await page.locator('#json').inputValue()).bones.map((b) => b.id)).toEqual(['torso', 'bone1', 'bone2']);
    // the page is back on its run: the chart from generation 0, the status going on, stop enabled
    const after = await waitText(page, '#run-status', new RegExp(`^${id}: generation \\d+ of 400`));
    expect(Number(/generation (\d+) of/.exec(after)[1])).toBeGreaterThanOrEqual(Number(/generation (\d+) of/.exec(before)[1]));
    expect(await page.locator('#chart').getAttribute('aria-label')).toMatch(/^fitness chart: elite [\d,.-]+ after \d+ of 400 generations$/);
    expect(await page.locator('#stop').isEnabled()).toBe(true);
    expect(await page.locator('#start').isDisabled()).toBe(true);
    await waitText(page, `#runs-body tr[data-id="${id}"] td:nth-child(3)`, /^running: \d+ of 400$/);
    await page.click('#stop');
    await waitText(page, '#run-status', new RegExp(`^${id}: stopped after generation \\d+ of 400 .* · resume continues it$`));
    expect(await liveRuns()).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 90_000);

  it('asks before leaving only when the drawing could not be kept', async () => {
    const leave = async (page) => {
      const dialog = new Promise((resolve) => page.once('dialog', (d) => { resolve(d.type()); d.accept(); }));
      const closed = new Promise((resolve) => page.once('close', () => resolve('closed')));
      await page.close({ runBeforeUnload: true });
      return Promise.race([dialog, closed]);
    };
    const kept = await openPage(browser, studio);
    await drag(kept.page, [0, 0.6], [1, 0.6]);
    expect(await leave(kept.page)).toBe('closed');
    await kept.context.close();

    const context = await browser.newContext({ viewport: VIEWPORTS.wide });
    await context.addInitScript(() => { Storage.prototype.setItem = () => { throw new DOMException('full', 'QuotaExceededError'); }; });
    const full = await openPage(browser, studio, VIEWPORTS.wide, { context });
    await drag(full.page, [0, 0.6], [1, 0.6]);
    expect(await leave(full.page)).toBe('beforeunload');
    await context.close();
  });

  it('starts one run per click of start, offers another only when asked, and any page can stop any run', async () => {
    const one = await openPage(browser, studio);
    await one.page.selectOption('#preset', 'mudfish');
    await settings(one.page, { generations: 100000 });
    await one.page.dblclick('#start');
    const first = (await waitText(one.page, '#run-status', /^mudfish-[\w-]+: generation \d+ of 100000/)).split(':')[0];
    expect(await liveRuns()).toEqual([first]);
    expect(await one.page.locator('#start').isDisabled()).toBe(true);
    // progress: generation k of N, the time left; pause shows as paused
    expect(await one.page.locator('#run-status').textContent()).toMatch(/ · about .+ left$/);
    await one.page.click('#pause');
    await waitText(one.page, '#run-status', new RegExp(`^${first}: paused after generation \\d+ of 100000(?: · furthest walk -?[\\d.]+ m \\(generation \\d+\\))? · elite [\\d,.-]+ · resume goes on$`));
    expect(await one.page.locator('#pause').textContent()).toBe('resume');
    await one.page.click('#pause');
    await waitText(one.page, '#run-status', /generation \d+ of 100000 .*about .+ left$/);
    expect(await one.page.locator('#pause').textContent()).toBe('pause');

    await one.page.click('#start-another');
    const second = (await waitText(one.page, '#run-status', new RegExp(`^(?!${first}:)mudfish-[\\w-]+: generation \\d+ of 100000`))).split(':')[0];
    expect((await liveRuns()).sort()).toEqual([first, second].sort());

    // another page, which started neither, lists both with a stop, and stops the first
    const two = await openPage(browser, studio, VIEWPORTS.small);
    for (const id of [first, second]) await row(two.page, id).getByRole('button', { name: `stop ${id}` }).waitFor();
    await row(two.page, first).getByRole('button', { name: `stop ${first}` }).click();
    await waitText(two.page, `#runs-body tr[data-id="${first}"] td:nth-child(3)`, /^stopped: \d+ of 100000$/);
    await waitText(one.page, `#runs-body tr[data-id="${first}"] td:nth-child(3)`, /^stopped: \d+ of 100000$/);
    // the first page goes on showing its second run, and stops it
    expect(await one.page.locator('#run-status').textContent()).toMatch(new RegExp(`^${second}: generation`));
    await one.page.click('#stop');
    await waitText(one.page, '#run-status', new RegExp(`^${second}: stopped after`));
    expect(await liveRuns()).toEqual([]);
    expect([...one.errors, ...two.errors]).toEqual([]);
    await one.context.close();
    await two.context.close();
  }, 90_000);

  it('lists the CLI’s runs and the studio’s, reports a broken directory, and opens, resumes and deletes runs', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await waitText(page, '#runs-body tr[data-id="mudfish-cli"] td:nth-child(3)', 'finished: 2 of 2');
    await waitText(page, '#runs-body tr[data-id="torn"] td:nth-child(3)', 'unreadable');
    expect(await row(page, 'torn').locator('td:nth-child(3)').getAttribute('title')).toMatch(/config\.json: not valid JSON at line 1/);
    expect(await row(page, 'notes').count()).toBe(0);

    // the CLI's run opens as a studio run does: its chart, and its elite replaying
    const elite = JSON.parse(readFileSync(join(runsDir, 'mudfish-cli', 'elite.json'), 'utf8'));
    await row(page, 'mudfish-cli').getByRole('button', { name: /^open mudfish-cli/ }).click();
    await waitText(page, '#run-status', /^mudfish-cli: finished · generation 2 of 2(?: · furthest walk -?[\d.]+ m \(generation \d+\))? · elite /);
    await waitText(page, '#replay-caption', `mudfish, generation ${elite.generation} of run mudfish-cli: fitness ${elite.fitness.total.toLocaleString('en-US', { minimumFractionDigits: 1, maximumFractionDigits: 1 })}`);

    // a run of another fitness profile: its own terms, each with its weight
    await row(page, 'mudfish-natural').getByRole('button', { name: /^open mudfish-natural/ }).click();
    await waitText(page, '#replay-caption', /^mudfish, generation 0 of run mudfish-natural: fitness/);
    expect(await page.locator('#terms tbody th').allTextContents()).toEqual(['progress', 'survival', 'finish', 'tilt', 'energy', 'total']);
    expect(await page.locator('#terms tbody tr').first().locator('td').nth(1).textContent()).toMatch(/^[\d.]+ × 100,000: head progress towards the goal/);

    // a stopped run resumes from the list to its end (paused first, so that it stops before its end)
    await page.selectOption('#preset', 'mudfish');
    await settings(page, { generations: 30 });
    await page.click('#start');
    const id = (await waitText(page, '#run-status', /^mudfish-[\w-]+: generation \d+ of 30/)).split(':')[0];
    await page.click('#pause');
    await waitText(page, '#run-status', new RegExp(`^${id}: paused after`));
    await page.click('#stop');
    await waitText(page, '#run-status', new RegExp(`^${id}: stopped after generation \\d+ of 30(?: · furthest walk -?[\\d.]+ m \\(generation \\d+\\))? · elite [\\d,.-]+ · resume continues it$`));
    await waitText(page, `#runs-body tr[data-id="${id}"] td:nth-child(3)`, /^stopped: \d+ of 30$/);
    await row(page, id).getByRole('button', { name: `resume ${id}` }).click();
    await waitText(page, '#run-status', new RegExp(`^${id}: finished · generation 30 of 30`), 60_000);
    await waitText(page, `#runs-body tr[data-id="${id}"] td:nth-child(3)`, 'finished: 30 of 30');
    // the chart has the whole run, the generations before the stop too
    expect(await page.evaluate(() => window.studio.generations.map((g) => g.generation))).toEqual([...Array(30).keys()]);

    // delete asks first; cancelled, nothing happens
    page.once('dialog', (d) => d.dismiss());
    await row(page, id).getByRole('button', { name: `delete ${id} and its directory` }).click();
    expect(existsSync(join(runsDir, id))).toBe(true);
    page.once('dialog', (d) => d.accept());
    await row(page, id).getByRole('button', { name: `delete ${id} and its directory` }).click();
    await row(page, id).waitFor({ state: 'detached' });
    expect(existsSync(join(runsDir, id))).toBe(false);
    expect(await page.locator('#run-status').textContent()).toMatch(/^no run shown/);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it("shows a profile's own settings only with that profile, and runs with them", async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await page.selectOption('#preset', 'mudfish');
    expect(await page.locator('#locomotion-seconds').isVisible()).toBe(false);
    await page.selectOption('#fitness', 'locomotion');
    expect(await page.locator('#locomotion-seconds').isVisible()).toBe(true);
    await page.fill('#locomotion-seconds', '1');
    await settings(page, { population: 4, generations: 1 });
    const id = await startRun(page, ' · generation 1 of 1');
    const { config } = JSON.parse(readFileSync(join(runsDir, id, 'config.json'), 'utf8'));
    expect(config.fitness).toBe('locomotion');
    expect(config.locomotion.seconds).toBe(1);
    await waitText(page, '#walk', /natural walk.*watched for 1 s with the goal out of reach/s);
    await page.selectOption('#fitness', 'report');
    expect(await page.locator('#locomotion-seconds').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await context.close();
  }, 90_000);

  itWith(['canvas'], 'names downloads after the creature, run and generation, and renders one GIF at a time', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await settings(page, { generations: 2 });
    const id = await startRun(page, ' · generation 2 of 2');
    const caption = await waitText(page, '#replay-caption', new RegExp(`^mudfish, generation \\d+ of run ${id}: fitness`));
    const generation = /generation (\d+)/.exec(caption)[1];
    const [json] = await Promise.all([page.waitForEvent('download'), page.click('#download-elite')]);
    expect(json.suggestedFilename()).toBe(`${id}-generation-${generation}.json`);
    const gifRequests = [];
    page.on('request', (r) => { if (r.url().endsWith('/api/gif')) gifRequests.push(r); });
    const download = page.waitForEvent('download', { timeout: 60_000 });
    await page.click('#download-gif');
    expect(await page.locator('#download-gif').textContent()).toBe('rendering GIF…');
    expect(await page.locator('#download-gif').isDisabled()).toBe(true);
    await page.click('#download-gif', { force: true }); // a second click on the busy button
    const gif = await download;
    expect(gif.suggestedFilename()).toBe(`${id}-generation-${generation}.gif`);
    await waitText(page, '#download-gif', 'download GIF');
    expect(gifRequests).toHaveLength(1);
    expect(await page.locator('#elite-result').textContent()).toBe(`downloaded ${id}-generation-${generation}.gif`);
    expect(errors).toEqual([]);
    await context.close();
  }, 90_000);
});
