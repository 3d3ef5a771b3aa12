// A locomotion run's film shows each elite's gait, not its stand-up: every
// elite of such a run spends its first seconds getting up from the drawn
// pose, so each clip starts where the profile starts judging the gait
// (LOCOMOTION_SETTLE), as far as the replay allows. Other profiles' clips
// start at the start, where their motion is.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runEvolution } from '../../../lib/node/runs/run.js';
import { prepareRun } from '../../../lib/node/runs/prepare.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { filmStart } from '../../../lib/node/render/film.js';
import { readRunElites } from '../../../lib/node/documents/run-elites.js';
import { prepareReplay } from '../../../lib/node/render/render.js';
import { clipTrajectory } from '../../../lib/simulation/trajectory.js';
import { LOCOMOTION_SETTLE } from '../../../lib/fitness/locomotion.js';

let engine;
beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

async function lastElite(config) {
  const outDir = mkdtempSync(join(tmpdir(), 'skelevo-film-start-'));
  await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine, config: { generations: 1, populationSize: 2, seed: 1, ...config }, outDir }), workers: 1, archiveMedia: false });
  const elite = readRunElites(outDir).elites.at(-1);
  return { elite, t: prepareReplay(elite, engine).trajectory };
}

describe('where a film starts each elite', () => {
  it('starts a locomotion elite past its stand-up, as far as its replay allows, and plays the clip as a motion of its own', async () => {
    const { elite, t } = await lastElite({ fitness: 'locomotion', locomotion: { seconds: 4 } });
    expect(t.steps[t.frameCount - 1] * t.timeStep).toBeCloseTo(4, 6);
    expect(LOCOMOTION_SETTLE).toBe(2);
    expect(filmStart(elite, t, 2)).toBe(2);
    // 4 s of replay hold 3 s of clip from 1 s on only
    expect(filmStart(elite, t, 3)).toBeCloseTo(1, 9);
    const clip = clipTrajectory(t, 2, filmStart(elite, t, 2));
    const from = t.steps.indexOf(Math.round(2 / t.timeStep));
    const per = t.bodies.length * 3;
    expect(clip.steps[0]).toBe(0);
    expect(clip.steps.at(-1) * clip.timeStep).toBeCloseTo(2, 6);
    expect(Array.from(clip.poses.slice(0, per))).toEqual(Array.from(t.poses.slice(from * per, (from + 1) * per)));
    expect(Array.from(clip.headContact)).toEqual(Array.from(t.headContact.slice(from, from + clip.frameCount)));
    expect(clip.contacts.length).toBe(clip.frameCount * (t.bodies.length - 1) * 2);
  }, 60_000);

  it('starts an elite of another profile at its start, the clip as before', async () => {
    const { elite, t } = await lastElite({ maxSteps: 180 });
    expect(filmStart(elite, t, 2)).toBe(0);
    expect(clipTrajectory(t, 5, 0)).toBe(t); // a clip as long as the replay is the replay
    const short = clipTrajectory(t, 1);
    expect(short.frameCount).toBe(61);
    expect(Array.from(short.poses)).toEqual(Array.from(t.poses.slice(0, 61 * t.bodies.length * 3)));
  }, 60_000);
});
