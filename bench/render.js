// Rendering throughput: frames/s for PNG and for GIF at 640×360, the time
// of a 600-frame GIF (goal: under 5 s on one core), each as a ratio against
// simulating the same replay in the same run.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { loadPreset, loadEngine, simulate, randomChromosome, createRandom, createEliteDocument, resolveConfig, replayElite } from '../lib/index.js';
import { prepareReplay, renderGif, renderPngSequence } from '../lib/node/render.js';
import { simulationOptions } from '../lib/config.js';

/** A moving mudfish that lasts the whole 20 s (1,200 steps): 601 frames at 30 fps. */
function longElite(engine) {
  const model = loadPreset('mudfish');
  const config = resolveConfig({});
  const r = createRandom(600);
  for (;;) {
    const c = randomChromosome(model.joints.length, r);
    const res = simulate(engine, model, c, simulationOptions(config));
    if (res.steps === config.maxSteps && !res.headTouched && res.maxDistance > 1) {
      return createEliteDocument({ model, elite: { chromosome: c, fitness: res.fitness, generation: 0, steps: res.steps, goalReached: res.goalReached }, config, engine });
    }
  }
}

export async function runRenderBench() {
  const engine = await loadEngine('box2d-wasm');
  const doc = longElite(engine);
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-bench-render-'));
  const options = { width: 640, height: 360, fps: 30, holdEnd: 0 };
  try {
    // warm up both paths once
    const warm = prepareReplay(doc, engine);
    await renderGif(warm, join(dir, 'warm.gif'), { ...options, fps: 2 });

    let t = performance.now();
    replayElite(doc, engine, { recordEvery: 1 });
    const simMs = performance.now() - t;
    const replay = prepareReplay(doc, engine);

    t = performance.now();
    const png = await renderPngSequence(replay, join(dir, 'png'), options);
    const pngMs = performance.now() - t;
    t = performance.now();
    const gif = await renderGif(replay, join(dir, 'replay.gif'), options);
    const gifMs = performance.now() - t;

    console.log(`\nrendering at 640×360, 30 fps, one 20 s replay (${gif.frames} frames), in one thread`);
    console.log(`  simulate the replay (every step recorded)  ${simMs.toFixed(0).padStart(6)} ms`);
    console.log(`  PNG sequence   ${(png.frames / pngMs * 1000).toFixed(0).padStart(5)} frames/s  ${pngMs.toFixed(0).padStart(6)} ms  = ${(pngMs / simMs).toFixed(1)}× the simulation`);
    console.log(`  GIF            ${(gif.frames / gifMs * 1000).toFixed(0).padStart(5)} frames/s  ${gifMs.toFixed(0).padStart(6)} ms  = ${(gifMs / simMs).toFixed(1)}× the simulation, ${(gif.bytes / 1024).toFixed(0)} KiB`);
    console.log(`  ${gif.frames}-frame GIF: ${(gifMs / 1000).toFixed(2)} s (goal < 5 s)`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
