// Watch mode on the studio's server (issue 35): a run whose page asks for it
// breeds no generation until the page has said it showed the one before,
// lets go when the page stops asking, and gives exactly the result it gives
// unwatched: the same elite.json and generations.jsonl (timings aside).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { call } from './http.js';

const GENERATIONS = 5;
const withoutClock = (text) => text.trim().split('\n').map((l) => { const { seconds, ...r } = JSON.parse(l); return r; });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

describe('watch mode', () => {
  let studio;
  let runsDir;
  const post = (path, body = {}) => call(studio.port, path, { method: 'POST', body });
  const start = async () => (await post('/api/runs', { skeleton: loadPreset('mudfish').document, options: { populationSize: 6, seed: 4, generations: GENERATIONS } })).json();
  const summary = async (id) => (await call(studio.port, `/api/runs/${id}`)).json();
  async function until(id, test) {
    for (;;) {
      const s = await summary(id);
      if (test(s)) return s;
      await sleep(20);
    }
  }
  const files = (id) => ({
    elite: readFileSync(join(runsDir, id, 'elite.json'), 'utf8'),
    generations: withoutClock(readFileSync(join(runsDir, id, 'generations.jsonl'), 'utf8')),
  });
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-watch-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
  }, 60_000);
  afterAll(async () => { await studio?.close(); });

  it('holds a watched run until each generation is shown, and its result is the unwatched run\'s, byte for byte', async () => {
    const free = await start();
    await until(free.id, (s) => s.state === 'finished');

    const watched = await start();
    // paused after generation 0, so that the page's "watch" is in before generation 1 is bred
    expect((await post(`/api/runs/${watched.id}/pause`)).status).toBe(200);
    await until(watched.id, (s) => s.generations === 1);
    expect((await post(`/api/runs/${watched.id}/watch`, { on: true })).json()).toEqual({ id: watched.id, watching: true });
    await post(`/api/runs/${watched.id}/resume`);
    for (let g = 1; g < GENERATIONS - 1; g++) {
      // generation g is bred, then the run waits for the view: it breeds no more meanwhile
      await until(watched.id, (s) => s.generations === g + 1);
      await sleep(300);
      expect((await summary(watched.id)).generations).toBe(g + 1);
      expect((await post(`/api/runs/${watched.id}/shown/${g}`)).json()).toEqual({ id: watched.id, shown: g });
    }
    // a page that stops watching lets the run go on to its end
    await until(watched.id, (s) => s.generations === GENERATIONS - 1);
    await post(`/api/runs/${watched.id}/watch`, { on: false });
    await until(watched.id, (s) => s.state === 'finished');
    expect(files(watched.id)).toEqual(files(free.id));
    // a late acknowledgement is no error; a wrong "on" is named; a finished run has no view to wait for
    expect((await post(`/api/runs/${watched.id}/shown/${GENERATIONS - 1}`)).status).toBe(200);
    expect((await post(`/api/runs/${watched.id}/watch`, { on: true })).status).toBe(409);
    expect((await post('/api/runs/no-such-run/shown/0')).status).toBe(404);
  }, 120_000);

  it('names a watch setting that is not true or false', async () => {
    const run = await start();
    const r = await post(`/api/runs/${run.id}/watch`, { on: 'yes' });
    expect(r.status).toBe(400);
    expect(r.json().error).toMatch(/^on: expected true or false/);
    await post(`/api/runs/${run.id}/stop`);
    await until(run.id, (s) => !s.live);
  }, 60_000);
});
