// Terrain in pictures: the ground is drawn where the terrain is, obstacles
// on it, and the camera follows the ground's height as the creature climbs.
import { describe, it, expect, beforeAll } from 'vitest';
import { loadCanvas } from '../../lib/node/render/canvas.js';
import { drawFrame } from '../../lib/render/draw.js';
import { createCamera } from '../../lib/render/view.js';
import { DEFAULT_STYLE } from '../../lib/render/style.js';
import { prepareReplay, renderFrames } from '../../lib/node/render/render.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { withTerrain } from '../../lib/creature/ground.js';
import { evolve } from '../../lib/run/evolve.js';
import { createEliteDocument } from '../../lib/run/elite.js';
import { scene } from './scenes.js';
import { describeWith } from '../support/requirements.js';

const W = 160;
const H = 90;
const hex = (c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
/** A step 0.4 m high at x = 0.5, and a stump on it at x = 0.8. */
const STEP = { kind: 'stairs', seed: 1, ground: Float64Array.from([-1e4, 0, 0.5, 0, 0.5, 0.4, 1e4, 0.4]),
  obstacles: [Float64Array.from([0.8, 0.4, 0.8, 0.6, 0.9, 0.6, 0.9, 0.4])] };

describe('the camera over terrain', () => {
  it('follows the height of the ground under the creature, with the lag it follows x with', () => {
    const cam = createCamera(1, 30, 0.4, STEP);
    expect((cam.next([0, 1, 0], 0), cam.y)).toBe(0);
    cam.next([2, 1, 0], 0);
    // one frame closes 1 − e^(−1/(30 × 0.4)) of the gap, as x does
    expect(cam.y).toBeCloseTo(0.4 * (1 - Math.exp(-1 / 12)), 12);
    for (let i = 0; i < 120; i++) cam.next([2, 1, 0], 0);
    expect(cam.y).toBeCloseTo(0.4, 3);
    const flat = createCamera(1, 30, 0.4);
    for (let i = 0; i < 60; i++) flat.next([2, 1, 0], 0);
    expect(flat.y).toBe(0);
  });
});

describeWith(['canvas'], 'drawing terrain', () => {
  let canvasLib;
  beforeAll(async () => { canvasLib = await loadCanvas(); });

  /** The colour at world (x, y) of a frame drawn with the camera at cameraY. */
  function colourAt(trajectory, cameraY, [x, y]) {
    const c = canvasLib.createCanvas(W, H);
    const scale = H / 2;
    const groundY = H * 0.78;
    drawFrame(c.getContext('2d'), { trajectory, frame: 0, cameraX: 0.5, cameraY, scale, groundY, width: W, height: H }, { ...DEFAULT_STYLE, labels: false });
    const px = Math.round(W / 2 + (x - 0.5) * scale);
    const py = Math.round(groundY - (y - cameraY) * scale);
    return Array.from(c.getContext('2d').getImageData(px, py, 1, 1).data.slice(0, 3));
  }

  it('fills the ground below the terrain line and draws obstacles on it', () => {
    const t = { ...scene([{ kind: 'circle', id: 'head', parent: -1, radius: 0.05 }], [[-0.5, 1.2, 0]]), terrain: STEP };
    expect(colourAt(t, 0, [0.25, 0.2])).toEqual(hex(DEFAULT_STYLE.background));
    expect(colourAt(t, 0, [0.7, 0.2])).toEqual(hex(DEFAULT_STYLE.ground));
    expect(colourAt(t, 0, [0.85, 0.5])).toEqual(hex(DEFAULT_STYLE.obstacle));
    // with the camera up the step, the same world points are drawn in the same colours
    expect(colourAt(t, 0.4, [0.7, 0.2])).toEqual(hex(DEFAULT_STYLE.ground));
    expect(colourAt(t, 0.4, [0.25, 0.2])).toEqual(hex(DEFAULT_STYLE.background));
  });

  it('records the stairs with the replay and draws them under the creature in every frame', async () => {
    const engine = await loadEngine('box2d-wasm');
    const model = withTerrain(loadPreset('mudfish'), { kind: 'stairs', seed: 1 });
    const run = await evolve({ model, engine, config: { seed: 1, generations: 2, populationSize: 8 } });
    const doc = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: run.elite, config: run.config, engine })));
    const replay = prepareReplay(doc, engine);
    expect(replay.trajectory.terrain.kind).toBe('stairs');
    let frames = 0;
    for await (const f of renderFrames(replay, { width: 320, height: 180, fps: 10 })) {
      frames += 1;
      // the ground is drawn: some of the bottom row is ground colour
      const bottom = f.ctx.getImageData(0, 179, 320, 1).data;
      const g = hex(DEFAULT_STYLE.ground);
      let ground = 0;
      for (let i = 0; i < bottom.length; i += 4) if (bottom[i] === g[0] && bottom[i + 1] === g[1] && bottom[i + 2] === g[2]) ground += 1;
      expect(ground).toBeGreaterThan(0);
    }
    expect(frames).toBeGreaterThan(1);
  });
});
