#!/usr/bin/env node
// The static site against the CLI, on this machine: one run in the built
// page (served by a plain file server, in headless Chromium, on its Web
// Workers) and the same run with `skelevo evolve`, timed, and their elites
// compared bit for bit. Also how long the page takes to be ready to use,
// and the folder's size: the goals are a page run within 1.5× the
// CLI's time, a first screen interactive within 2 s, and at most 5 MB.
//
//   node bench/static-site.js [PRESET] [GENERATIONS] [recipe|defaults] [SECONDS]
//   node bench/static-site.js human 10             # the README's walking recipe, 10 generations
//   node bench/static-site.js human 3 recipe 4     # the same, each evaluation 4 s (locomotion.seconds)
//   node bench/static-site.js mudfish 30 defaults  # the default GA, open-loop, report fitness
//   BENCH_SECONDS=4 node bench/static-site.js human 40  # the same as the fourth argument
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import { buildSite } from '../scripts/build-site.js';
import { serveStatic } from '../test/support/static-server.js';
import { launchChromium } from '../test/support/browser.js';

const BIN = fileURLToPath(new URL('../bin/skelevo.js', import.meta.url));
const [preset = 'human', generations = '10', settings = 'recipe', seconds] = process.argv.slice(2);
// the README's recipe for the human: locomotion under simbicon, by CMA-ES; or the form's defaults
const RECIPE = settings === 'defaults' ? { seed: '1' } : { fitness: 'locomotion', controller: 'simbicon', optimizer: 'cmaes', seed: '1' };

const pick = (r) => ({ best: r.best, mean: r.mean, worst: r.worst, elite: r.elite });
const dir = mkdtempSync(join(tmpdir(), 'skelevo-bench-site-'));
try {
  const built = buildSite({ out: join(dir, 'site') });
  const site = await serveStatic(join(dir, 'site'));
  const browser = await launchChromium();
  const page = await (await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true })).newPage();
  const t0 = Date.now();
  await page.goto(site.url);
  await page.waitForFunction(() => window.studio?.ready, null, { timeout: 0 });
  const ready = Date.now() - t0;
  await page.selectOption('#preset', preset);
  // the settings below sit under the form's "advanced"; open it as a user does
  if (!(await page.locator('#advanced').evaluate((d) => d.open))) await page.click('#advanced > summary');
  for (const id of ['fitness', 'controller', 'optimizer']) if (RECIPE[id]) await page.selectOption(`#${id}`, RECIPE[id]);
  if (process.env.BENCH_SECONDS) await page.fill('#locomotion-seconds', process.env.BENCH_SECONDS);
  await page.fill('#seed', RECIPE.seed);
  await page.fill('#generations', generations);
  if (seconds) await page.fill('#locomotion-seconds', seconds);
  if (process.env.BENCH_UNWATCHED) await page.uncheck('#population-watch');
  const workers = await page.evaluate(() => Math.min(navigator.hardwareConcurrency, 4));
  const t1 = Date.now();
  await page.click('#start');
  // a run the page refuses says why under start: that, rather than a bare timeout
  await page.waitForFunction(() => window.studio.run?.id || document.querySelector('#options-error')?.textContent, null, { timeout: 30_000 }).catch(() => {});
  if (!(await page.evaluate(() => window.studio.run?.id))) throw new Error(`the page did not start the run: ${await page.locator('#options-error').textContent()}`);
  const id = await page.evaluate(() => window.studio.run.id);
  await page.waitForFunction((rid) => new RegExp(`^${rid}: (finished|failed)`).test(document.querySelector('#run-status').textContent), id, { timeout: 0, polling: 500 });
  const pageMs = Date.now() - t1;
  const status = await page.locator('#run-status').textContent();
  const { elite, config, reports } = await page.evaluate(async (rid) => {
    const { localApi } = await import('./studio/api.js');
    const parts = await (await localApi()).runs.folderParts(rid);
    return { elite: parts.elites.at(-1) ?? null, config: parts.config, reports: parts.reports };
  }, id);
  await browser.close();
  await site.close();

  // the page's own settings, as its form resolved them (its population field, say, where the CLI would let CMA-ES pick)
  writeFileSync(join(dir, 'config.json'), JSON.stringify({ config }));
  const t2 = Date.now();
  const cli = spawnSync(process.execPath, [BIN, 'evolve', '--preset', preset, '--config', join(dir, 'config.json'), '--out', join(dir, 'cli'), '--quiet'], { encoding: 'utf8' });
  const cliMs = Date.now() - t2;
  if (cli.status !== 0) throw new Error(`skelevo evolve failed: ${cli.stderr}`);
  const theirs = JSON.parse(readFileSync(join(dir, 'cli', 'elite.json'), 'utf8'));
  // the first generation where the two runs part, if they do: its best, mean and worst in each
  const cliReports = readFileSync(join(dir, 'cli', 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  const parted = reports.findIndex((r, g) => ['best', 'mean', 'worst', 'elite'].some((k) => r[k] !== cliReports[g]?.[k]));
  const bits = (d) => d && JSON.stringify([d.chromosome, d.fitness]);
  console.log(JSON.stringify({
    preset, generations: Number(generations), recipe: RECIPE, seconds: process.env.BENCH_SECONDS ?? null, load: loadavg().map((x) => x.toFixed(2)).join(' '), populationSize: config.populationSize, workers,
    siteBytes: built.bytes, readyMs: ready,
    pageMs, cliMs, ratio: Number((pageMs / cliMs).toFixed(2)), pageStatus: status,
    partedAt: parted < 0 ? null : { generation: parted, page: pick(reports[parted]), cli: pick(cliReports[parted]) },
    sameElite: bits(elite) !== null && bits(elite) === bits(theirs), pageFitness: elite?.fitness.total ?? null, cliFitness: theirs.fitness.total,
  }, null, 2));
} finally {
  rmSync(dir, { recursive: true, force: true });
}
