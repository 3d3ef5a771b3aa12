// Runs on disk as the studio reads them, hostile ones among them: a run
// directory that is a link, a FIFO where config.json goes, a line nested a
// million deep, a history too long to read whole, a run another process is
// writing. The listing answers at once for all of them; each is skipped,
// listed as unreadable, or listed as running elsewhere, never a hang, a 500
// or a deletion outside the runs folder.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, existsSync, cpSync, symlinkSync, appendFileSync, readdirSync, truncateSync, rmSync } from 'node:fs';
import { spawn, spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startStudio } from '../../lib/node/studio/server.js';
import { readRunDirectory, listRunDirectories, cachedRuns, historyPage, START } from '../../lib/node/studio/run-directory.js';
import { call, readEvents } from './http.js';
import { runSkelevo as skelevo } from '../support/cli.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const canFifo = spawnSync('mkfifo', ['--help']).status === 0;

describe('runs on disk, as the studio lists them', () => {
  let runsDir;
  let outside;
  let studio;
  let run;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-run-dir-'));
    outside = mkdtempSync(join(tmpdir(), 'skelevo-run-dir-outside-'));
    const r = await skelevo(['evolve', '--preset', 'mudfish', '--generations', '3', '--population', '4', '--workers', '1', '--quiet', '--out', join(outside, 'target')]);
    expect(r.status, r.stderr).toBe(0);
    run = join(outside, 'target');
    cpSync(run, join(runsDir, 'plain'), { recursive: true });
    // a run directory that is a link to a run outside the runs folder
    symlinkSync(run, join(runsDir, 'link'));
    // a run one of whose lines nests a million deep: valid JSON
    cpSync(run, join(runsDir, 'deep'), { recursive: true });
    appendFileSync(join(runsDir, 'deep', 'generations.jsonl'), `{"generation": 3, "x": ${'['.repeat(1e6)}${']'.repeat(1e6)}}\n`);
    if (canFifo) {
      mkdirSync(join(runsDir, 'fifo'));
      writeFileSync(join(runsDir, 'fifo', '.skelevo-run'), '{"kind": "skelevo-run", "version": 1}');
      expect(spawnSync('mkfifo', [join(runsDir, 'fifo', 'config.json')]).status).toBe(0);
    }
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
  }, 60_000);
  afterAll(() => studio?.close());

  it('skips a run directory that is a link, and never deletes through one', async () => {
    const { runs } = (await call(studio.port, '/api/runs')).json();
    expect(runs.map((r) => r.id)).not.toContain('link');
    const del = await call(studio.port, '/api/runs/link', { method: 'DELETE' });
    expect([del.status, del.json().error]).toEqual([404, `no run "link" in ${runsDir}`]);
    expect(readdirSync(run).sort()).toEqual(['.skelevo-run', 'champions.jsonl', 'checkpoint.json', 'config.json', 'elite.json', 'elites.jsonl', 'generations.jsonl']);
    expect((await call(studio.port, '/api/runs/link')).status).toBe(404);
  });

  it.runIf(canFifo)('lists a run whose config.json is a FIFO as unreadable, at once, and keeps answering', async () => {
    const { runs } = (await call(studio.port, '/api/runs')).json();
    expect(runs.find((r) => r.id === 'fifo')).toMatchObject({ state: 'unreadable', error: `${join(runsDir, 'fifo', 'config.json')}: is a FIFO (a named pipe), expected a regular file` });
    expect((await call(studio.port, '/')).status).toBe(200);
  });

  it('lists a run with a line nested a million deep as unreadable, and the others as they are', async () => {
    const r = await call(studio.port, '/api/runs');
    expect(r.status).toBe(200);
    const byId = Object.fromEntries(r.json().runs.map((s) => [s.id, s]));
    expect(byId.deep).toMatchObject({ state: 'unreadable', error: `${join(runsDir, 'deep', 'generations.jsonl')}: line 4 nests arrays and objects more than 64 deep (skelevo's limit): skelevo writes none so deep` });
    expect(byId.plain).toMatchObject({ state: 'finished', generations: 3 });
  });

  it('reads only the lines appended since the last listing, and reads again a history cut back and grown past where it was', () => {
    const dir = join(mkdtempSync(join(tmpdir(), 'skelevo-run-dir-grow-')), 'run');
    cpSync(run, dir, { recursive: true });
    const lines = readFileSync(join(dir, 'generations.jsonl'), 'utf8');
    expect(readRunDirectory(dir).summary.generations).toBe(3);
    const line = (g, elite) => `${JSON.stringify({ ...JSON.parse(lines.split('\n')[0]), generation: g, elite })}\n`;
    appendFileSync(join(dir, 'generations.jsonl'), line(3, 11));
    expect(readRunDirectory(dir).summary).toMatchObject({ generations: 4, generation: 3, bestFitness: 11 });
    // as a resume does: cut back to its checkpoint, then on past the old end, between two listings
    truncateSync(join(dir, 'generations.jsonl'), Buffer.byteLength(lines.split('\n').slice(0, 2).join('\n')) + 1);
    appendFileSync(join(dir, 'generations.jsonl'), line(2, 21) + line(3, 22) + line(4, 23));
    expect(readRunDirectory(dir).summary).toMatchObject({ generations: 5, generation: 4, bestFitness: 23 });
  });

  it('keeps a bounded number of summaries, and forgets a run once its directory is gone', () => {
    const few = mkdtempSync(join(tmpdir(), 'skelevo-run-dir-few-'));
    for (let i = 0; i < 3; i++) cpSync(run, join(few, `r${i}`), { recursive: true });
    expect(listRunDirectories(few)).toHaveLength(3);
    const kept = cachedRuns();
    rmSync(join(few, 'r1'), { recursive: true });
    expect(listRunDirectories(few)).toHaveLength(2);
    expect(cachedRuns()).toBe(kept - 1);
    const many = mkdtempSync(join(tmpdir(), 'skelevo-run-dir-many-'));
    for (let i = 0; i < 1100; i++) cpSync(run, join(many, `r${i}`), { recursive: true });
    expect(listRunDirectories(many)).toHaveLength(1100);
    expect(cachedRuns()).toBeLessThanOrEqual(1000);
  }, 120_000);

  it('pages a history from a cursor: no page longer than asked, every generation once, in order', () => {
    const dir = join(mkdtempSync(join(tmpdir(), 'skelevo-run-dir-long-')), 'run');
    cpSync(run, dir, { recursive: true });
    const first = readFileSync(join(dir, 'generations.jsonl'), 'utf8').split('\n')[0];
    writeFileSync(join(dir, 'generations.jsonl'), Array.from({ length: 5000 }, (_, g) => `${JSON.stringify({ ...JSON.parse(first), generation: g })}\n`).join(''));
    writeFileSync(join(dir, 'elites.jsonl'), '');
    let cursor = START;
    const seen = [];
    for (let pages = 0; ; pages++) {
      const page = historyPage(dir, cursor, { lines: 64 });
      expect(page.events.length).toBeLessThanOrEqual(64);
      seen.push(...page.events.map((e) => e.data.generation));
      cursor = page.cursor;
      if (!page.more) break;
      expect(pages).toBeLessThan(100);
    }
    expect(seen).toEqual(Array.from({ length: 5000 }, (_, g) => g));
  });
});

describe('a run another process is writing', () => {
  let runsDir;
  let studio;
  let cli;
  const dir = () => join(runsDir, 'elsewhere');
  const lines = () => (existsSync(join(dir(), 'generations.jsonl')) ? readFileSync(join(dir(), 'generations.jsonl'), 'utf8').split('\n').filter(Boolean).length : 0);
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-run-elsewhere-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    cli = spawn(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--generations', '100000', '--population', '4', '--steps', '120', '--workers', '1', '--quiet', '--out', dir()], { stdio: 'ignore' });
    const t0 = Date.now();
    while (lines() < 3) {
      if (Date.now() - t0 > 30_000) throw new Error('the run did not start');
      await new Promise((r) => setTimeout(r, 50));
    }
  }, 60_000);
  afterAll(async () => {
    cli?.kill('SIGKILL');
    await studio?.close();
  });

  it('is listed as running elsewhere, naming its writer, and is neither deleted (409: nothing deleted) nor resumed', async () => {
    const s = (await call(studio.port, '/api/runs')).json().runs.find((r) => r.id === 'elsewhere');
    expect(s).toMatchObject({ state: 'elsewhere', resumable: false, live: false });
    expect(s.writer).toMatch(new RegExp(`^process ${cli.pid} has held it since \\S+ \\(evolve\\)$`));
    const before = lines();
    const del = await call(studio.port, '/api/runs/elsewhere', { method: 'DELETE' });
    expect(del.status).toBe(409);
    expect(del.json().error).toMatch(new RegExp(`^run "elsewhere" is running elsewhere \\(process ${cli.pid} has held it since \\S+ \\(evolve\\)\\): it cannot be deleted until that ends; nothing was changed$`));
    const resume = await call(studio.port, '/api/runs/elsewhere/resume', { method: 'POST', body: {} });
    expect([resume.status, resume.json().error]).toEqual([409, expect.stringMatching(/^run "elsewhere" is running elsewhere .*: it cannot be resumed until that ends; nothing was changed$/)]);
    for (const f of ['config.json', 'generations.jsonl', 'elites.jsonl', '.skelevo-run']) expect(existsSync(join(dir(), f)), f).toBe(true);
    expect(lines()).toBeGreaterThanOrEqual(before);
    // its events: the history so far, read from its files while it is written
    const events = await readEvents(studio.port, 'elsewhere', { until: 'never' });
    expect(events.filter((e) => e.type === 'generation').length).toBeGreaterThanOrEqual(before);
  });

  it('is stopped once its writer is killed (its lock is stale), and can then be deleted', async () => {
    cli.kill('SIGKILL');
    await new Promise((r) => cli.on('exit', r));
    const s = (await call(studio.port, '/api/runs')).json().runs.find((r) => r.id === 'elsewhere');
    expect(s).toMatchObject({ state: 'stopped', resumable: true });
    expect((await call(studio.port, '/api/runs/elsewhere', { method: 'DELETE' })).json()).toEqual({ id: 'elsewhere', deleted: true });
    expect(existsSync(dir())).toBe(false);
    expect(readdirSync(runsDir)).toEqual([]);
  });
});
