// The studio's runs on terrain: the page's terrain, terrain seed and task
// reach the run as the CLI's flags do, the elite records the ground, and a
// bad choice is a 400 naming the form's field.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { call } from './http.js';

describe('studio runs on terrain', () => {
  let studio;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-terrain-')), workers: 1 });
  });
  afterAll(() => studio.close());
  const post = (options) => call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options } });

  it('starts a run on the terrain and task the page asks for; its elite records them and replays with the terrain drawn', async () => {
    const r = await post({ generations: 2, seed: 3, terrain: 'stairs', terrainSeed: 6, task: 'climb', terrainSamples: 2 });
    expect(r.status).toBe(200);
    const { id, dir } = r.json();
    await studio.runs.get(id).done;
    const elite = JSON.parse(readFileSync(join(dir, 'elite.json'), 'utf8'));
    expect(elite.skeleton.world.terrain).toEqual({ kind: 'stairs', seed: 6 });
    expect(elite.config).toMatchObject({ task: 'climb', terrainSamples: 2 });
    expect(Object.keys(elite.fitness)).toContain('climb');
    const replay = (await call(studio.port, '/api/replay', { method: 'POST', body: { elite } })).json();
    expect(replay.trajectory.terrain).toMatchObject({ kind: 'stairs', seed: 6 });
    expect(Array.isArray(replay.trajectory.terrain.ground)).toBe(true);
  });

  it("keeps the skeleton's own ground when the page says so, and ignores a seed flat ground cannot take", async () => {
    const r = await post({ generations: 1, terrain: '', terrainSeed: 4 });
    expect(r.status).toBe(200);
    await studio.runs.get(r.json().id).done;
    expect(JSON.parse(readFileSync(join(r.json().dir, 'elite.json'), 'utf8')).skeleton.world).toBeUndefined();
  });

  it('refuses a bad choice with a 400 naming the field', async () => {
    const bad = await post({ terrain: 'lava' });
    expect([bad.status, bad.json().path]).toEqual([400, 'options.terrain']);
    const climb = await post({ task: 'climb' });
    expect([climb.status, climb.json().path]).toEqual([400, 'task']);
    expect(climb.json().error).toMatch(/the climb task needs ground that rises/);
  });
});
