// The studio's runs are ordinary run directories: GET /api/runs lists the
// CLI's runs beside the studio's, reports a half-written directory and skips
// a foreign one (any directory without skelevo's marker, whatever it holds);
// a stopped run resumes from its checkpoint to exactly the result an
// uninterrupted run has; a run is deleted only once stopped, file by file,
// and never with a file no run writes; and no run id reaches outside the
// runs folder.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, existsSync, cpSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { call, readEvents } from './http.js';
import { runSkelevo as skelevo } from '../support/cli.js';

/** What skelevo writes into a directory it makes for a run (lib/node/runs/run-files.js). */
const mark = (dir) => writeFileSync(join(dir, '.skelevo-run'), '{"kind": "skelevo-run", "version": 1}');
const withoutClock = (text) => text.trim().split('\n').map((l) => { const { seconds, ...r } = JSON.parse(l); return r; });

describe('studio runs on disk', () => {
  let studio;
  let runsDir;
  const post = (path, body = {}) => call(studio.port, path, { method: 'POST', body });
  const start = async (options) => (await post('/api/runs', { skeleton: loadPreset('mudfish').document, options: { populationSize: 6, ...options } })).json();
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-disk-'));
    const cli = await skelevo(['evolve', '--preset', 'mudfish', '--generations', '2', '--population', '4', '--workers', '1', '--out', join(runsDir, 'mudfish-cli')]);
    expect(cli.status, cli.stderr).toBe(0);
    const natural = await skelevo(['evolve', '--preset', 'mudfish', '--fitness', 'natural', '--generations', '1', '--population', '4', '--workers', '1', '--out', join(runsDir, 'mudfish-natural')]);
    expect(natural.status, natural.stderr).toBe(0);
    mkdirSync(join(runsDir, 'torn'));
    mark(join(runsDir, 'torn'));
    writeFileSync(join(runsDir, 'torn', 'config.json'), '{"version": 1, "skel');
    // a run whose generations file holds something else: copied from the CLI's run, then overwritten
    mkdirSync(join(runsDir, 'odd'));
    mark(join(runsDir, 'odd'));
    writeFileSync(join(runsDir, 'odd', 'config.json'), readFileSync(join(runsDir, 'mudfish-cli', 'config.json')));
    writeFileSync(join(runsDir, 'odd', 'generations.jsonl'), 'null\n');
    // a project of the user's own that happens to hold a config.json: not a run, whatever it holds
    mkdirSync(join(runsDir, 'proj', 'src'), { recursive: true });
    writeFileSync(join(runsDir, 'proj', 'config.json'), readFileSync(join(runsDir, 'mudfish-cli', 'config.json')));
    writeFileSync(join(runsDir, 'proj', 'src', 'main.c'), 'int main(void) { return 0; }\n');
    // a run the user has put a file of their own into
    cpSync(join(runsDir, 'mudfish-cli'), join(runsDir, 'annotated'), { recursive: true });
    writeFileSync(join(runsDir, 'annotated', 'notes.md'), 'seed 1 looked promising');
    // a run started again with --force: its earlier files are in replaced-1/
    for (const extra of [[], ['--force']]) {
      const r = await skelevo(['evolve', '--preset', 'mudfish', '--generations', '1', '--population', '2', '--workers', '1', '--quiet', ...extra, '--out', join(runsDir, 'twice')]);
      expect(r.status, r.stderr).toBe(0);
    }
    mkdirSync(join(runsDir, 'notes'));
    writeFileSync(join(runsDir, 'notes', 'readme.txt'), 'not a run');
    writeFileSync(join(runsDir, 'stray.txt'), 'not a directory');
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
  }, 60_000);
  afterAll(() => studio?.close());

  it('lists the CLI’s run, reports the half-written one and skips what is not a run', async () => {
    const { runs, runsDir: dir } = (await call(studio.port, '/api/runs')).json();
    expect(dir).toBe(runsDir);
    const byId = Object.fromEntries(runs.map((r) => [r.id, r]));
    expect(Object.keys(byId).sort()).toEqual(['annotated', 'mudfish-cli', 'mudfish-natural', 'odd', 'torn', 'twice']);
    expect(byId.odd).toMatchObject({ state: 'unreadable', error: `${join(runsDir, 'odd', 'generations.jsonl')}: line 1 is not a generation's report` });
    // each run's goal level is its own profile's: the report's goal weight; none under natural, whose scores go past it
    expect(byId['mudfish-cli'].goal).toBe(100000);
    expect(byId['mudfish-natural']).toMatchObject({ state: 'finished', goal: null, generations: 1 });
    expect(byId['mudfish-cli']).toMatchObject({ creature: 'mudfish', state: 'finished', generations: 2, planned: 2, generation: 1, live: false, resumable: false });
    expect(typeof byId['mudfish-cli'].bestFitness).toBe('number');
    expect(byId.torn.state).toBe('unreadable');
    expect(byId.torn.error).toMatch(/config\.json: not valid JSON at line 1/);
    // the CLI's run opens like the studio's: its generations, its elite, its end
    expect((await readEvents(studio.port, 'mudfish-cli')).map((e) => e.type)).toEqual(expect.arrayContaining(['generation', 'elite', 'done']));
    const elite = JSON.parse(readFileSync(join(runsDir, 'mudfish-cli', 'elite.json'), 'utf8'));
    const replay = await call(studio.port, `/api/runs/mudfish-cli/elites/${elite.generation}`);
    expect(replay.status).toBe(200);
    expect(replay.json().fitness).toEqual(elite.fitness);
  });

  it("prepares a posted run as the CLI does, within the studio's limits: one beyond them is refused at its field and leaves nothing", async () => {
    const before = readdirSync(runsDir).sort();
    const r = await post('/api/runs', { skeleton: loadPreset('mudfish').document, options: { generations: 200_000 } });
    expect([r.status, r.json().path, r.json().error]).toEqual([400, 'generations', "generations: expected at most 100000 generations (the studio's limit), found 200000"]);
    expect(readdirSync(runsDir).sort()).toEqual(before);
  });

  it('resumes a stopped run from its checkpoint to the result of an uninterrupted one (determinism untouched)', async () => {
    const whole = await start({ generations: 6, seed: 9 });
    await studio.runs.get(whole.id).done;
    const cut = await start({ generations: 6, seed: 9 });
    expect(cut.id).not.toBe(whole.id);
    await readEvents(studio.port, cut.id, { until: 'generation' });
    await post(`/api/runs/${cut.id}/stop`);
    await studio.runs.get(cut.id).done;
    const stopped = (await call(studio.port, `/api/runs/${cut.id}`)).json();
    expect(stopped).toMatchObject({ state: 'stopped', resumable: true });
    expect(stopped.generations).toBeLessThan(6);
    const resumed = (await post(`/api/runs/${cut.id}/resume`)).json();
    expect(resumed.state).toBe('running');
    await studio.runs.get(cut.id).done;
    expect((await call(studio.port, `/api/runs/${cut.id}`)).json()).toMatchObject({ state: 'finished', generations: 6 });
    // the whole run's story, generations before the stop included
    expect((await readEvents(studio.port, cut.id)).filter((e) => e.type === 'generation').map((e) => e.data.generation)).toEqual([0, 1, 2, 3, 4, 5]);
    const read = (id, f) => readFileSync(join(runsDir, id, f), 'utf8');
    expect(withoutClock(read(cut.id, 'generations.jsonl'))).toEqual(withoutClock(read(whole.id, 'generations.jsonl')));
    const [a, b] = [whole.id, cut.id].map((id) => JSON.parse(read(id, 'elite.json')));
    expect([b.chromosome, b.fitness, b.generation]).toEqual([a.chromosome, a.fitness, a.generation]);
    const again = await post(`/api/runs/${cut.id}/resume`);
    expect([again.status, again.json().error]).toEqual([409, `run "${cut.id}" has finished all 6 generations: nothing to resume`]);
  }, 60_000);

  it('deletes a stopped run with its directory, refuses a live one, and never reaches outside the runs folder', async () => {
    const live = await start({ generations: 100000 });
    const refused = await call(studio.port, `/api/runs/${live.id}`, { method: 'DELETE' });
    expect([refused.status, refused.json().error]).toEqual([409, `run "${live.id}" is running: stop it before deleting it`]);
    await post(`/api/runs/${live.id}/stop`);
    await studio.runs.get(live.id).done;
    const gone = await call(studio.port, `/api/runs/${live.id}`, { method: 'DELETE' });
    expect(gone.json()).toEqual({ id: live.id, deleted: true });
    expect(existsSync(join(runsDir, live.id))).toBe(false);
    expect((await call(studio.port, '/api/runs')).json().runs.map((r) => r.id)).not.toContain(live.id);
    for (const id of ['..', '%2e%2e', 'notes', '%2Fetc', 'a%00b']) {
      const r = await call(studio.port, `/api/runs/${id}`, { method: 'DELETE' });
      expect(r.status, id).toBe(404);
    }
    expect(existsSync(join(runsDir, 'notes', 'readme.txt'))).toBe(true);
    const bad = await call(studio.port, '/api/runs/%E0%A4%A', {});
    expect(bad.status).toBe(404);
  });

  it("deletes only what a run writes: never a directory without skelevo's marker, nor one holding a file of the user's", async () => {
    // the issue's: runs/proj/config.json and runs/proj/src/main.c, answered {"deleted": true} and removed whole
    const proj = await call(studio.port, '/api/runs/proj', { method: 'DELETE' });
    expect([proj.status, proj.json().error]).toEqual([404, `no run "proj" in ${runsDir}`]);
    expect(readFileSync(join(runsDir, 'proj', 'src', 'main.c'), 'utf8')).toMatch(/int main/);
    expect((await post('/api/runs/proj/resume')).status).toBe(404);
    expect((await call(studio.port, '/api/runs/proj')).status).toBe(404);
    const annotated = await call(studio.port, '/api/runs/annotated', { method: 'DELETE' });
    expect(annotated.status).toBe(409);
    expect(annotated.json().error).toBe(`${join(runsDir, 'annotated')}: holds a file that no run writes ("notes.md"): delete it by hand, or move those out first; nothing was deleted`);
    expect(existsSync(join(runsDir, 'annotated', 'notes.md'))).toBe(true);
    expect(existsSync(join(runsDir, 'annotated', 'elite.json'))).toBe(true);
    // what --force moved aside is the run's too
    expect(existsSync(join(runsDir, 'twice', 'replaced-1', 'elite.json'))).toBe(true);
    expect((await call(studio.port, '/api/runs/twice', { method: 'DELETE' })).json()).toEqual({ id: 'twice', deleted: true });
    expect(existsSync(join(runsDir, 'twice'))).toBe(false);
  });

  it('runs the controller the form chooses, records it in the elite, and replays it', async () => {
    const run = await start({ generations: 2, seed: 3, controller: 'cpg', maxSteps: 240 });
    await studio.runs.get(run.id).done;
    const elite = JSON.parse(readFileSync(join(runsDir, run.id, 'elite.json'), 'utf8'));
    expect(elite.config.controller).toBe('cpg');
    expect(elite).not.toHaveProperty('controller'); // the config's, recorded once
    const replay = await call(studio.port, `/api/runs/${run.id}/elites/${elite.generation}`);
    expect(replay.status).toBe(200);
    expect(replay.json().fitness).toEqual(elite.fitness);
    const bad = await post('/api/runs', { skeleton: loadPreset('mudfish').document, options: { controller: 'pid' } });
    expect([bad.status, bad.json().path]).toEqual([400, 'controller']);
  }, 60_000);

  it('names the field of a bad option in its 400, for the page to show under the field', async () => {
    const r = await post('/api/runs', { skeleton: loadPreset('mudfish').document, options: { mutationRate: 7 } });
    expect(r.status).toBe(400);
    expect(r.json()).toEqual({ error: 'mutationRate: expected a number in [0, 1], found 7', path: 'mutationRate' });
  });
});
