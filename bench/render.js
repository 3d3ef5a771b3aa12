// Rendering throughput: frames/s for PNG and for GIF at 640×360, each as a
// ratio against simulating the same replay in the same run; then the same
// 600-frame GIF on 1 and on 2 threads (and on one per core, where there are
// more), interleaved, as a ratio against one thread, with the bytes compared.
import { mkdtempSync, rmSync, readFileSync } from 'node:fs';
import { tmpdir, availableParallelism } from 'node:os';
import { join } from 'node:path';
import { loadPreset, loadEngine, simulate, randomChromosome, createRandom, createEliteDocument, resolveConfig, replayElite } from '../lib/internals.js';
import { prepareReplay, renderGif, renderPngSequence } from '../lib/node/render/render.js';
import { simulationOptions } from '../lib/run/config.js';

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

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

export async function runRenderBench({ rounds = 3 } = {}) {
  const engine = await loadEngine('box2d-wasm');
  const doc = longElite(engine);
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-bench-render-'));
  const options = { width: 640, height: 360, fps: 30, holdEnd: 0 };
  try {
    // warm up both paths once
    const warm = prepareReplay(doc, engine);
    await renderGif(warm, join(dir, 'warm.gif'), { ...options, fps: 2, threads: 1 });

    let t = performance.now();
    replayElite(doc, engine, { recordEvery: 1 });
    const simMs = performance.now() - t;
    const replay = prepareReplay(doc, engine);

    t = performance.now();
    const png = await renderPngSequence(replay, join(dir, 'png'), { ...options, threads: 1 });
    const pngMs = performance.now() - t;
    t = performance.now();
    const gif = await renderGif(replay, join(dir, 'replay.gif'), { ...options, threads: 1 });
    const gifMs = performance.now() - t;

    console.log(`\nrendering at 640×360, 30 fps, one 20 s replay (${gif.frames} frames), in one thread`);
    console.log(`  simulate the replay (every step recorded)  ${simMs.toFixed(0).padStart(6)} ms`);
    console.log(`  PNG sequence   ${(png.frames / pngMs * 1000).toFixed(0).padStart(5)} frames/s  ${pngMs.toFixed(0).padStart(6)} ms  = ${(pngMs / simMs).toFixed(1)}× the simulation`);
    console.log(`  GIF            ${(gif.frames / gifMs * 1000).toFixed(0).padStart(5)} frames/s  ${gifMs.toFixed(0).padStart(6)} ms  = ${(gifMs / simMs).toFixed(1)}× the simulation, ${(gif.bytes / 1024).toFixed(0)} KiB`);
    console.log(`  ${gif.frames}-frame GIF: ${(gifMs / 1000).toFixed(2)} s (goal < 5 s)`);

    // The same GIF on more threads, interleaved with one thread, each round
    // starting its worker threads afresh (as `skelevo render` does).
    const cores = availableParallelism();
    const counts = [...new Set([1, 2, cores])];
    const times = Object.fromEntries(counts.map((n) => [n, []]));
    const reference = readFileSync(join(dir, 'replay.gif'));
    const same = Object.fromEntries(counts.map((n) => [n, true]));
    for (let round = 0; round < rounds; round++) {
      for (const n of counts) {
        const file = join(dir, `threads-${n}.gif`);
        t = performance.now();
        await renderGif(replay, file, { ...options, threads: n });
        times[n].push(performance.now() - t);
        same[n] &&= readFileSync(file).equals(reference);
      }
    }
    const one = median(times[1]);
    console.log(`\nthe ${gif.frames}-frame GIF on several threads (the calling thread draws too; median of ${rounds} interleaved rounds, worker start-up included)`);
    for (const n of counts) {
      const goal = n === 2 ? '  (goal >= 1.5×)' : '';
      console.log(`  ${String(n).padStart(2)} thread(s)  ${(median(times[n]) / 1000).toFixed(2).padStart(6)} s  ${(one / median(times[n])).toFixed(2)}×  ${same[n] ? 'byte-identical' : 'DIFFERENT BYTES'}${goal}`);
    }
    if (cores < 2) console.log('  (this machine has one core: 2 threads measure only the overhead)');
    return { twoThreads: one / median(times[2]), identical: same[2] };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) await runRenderBench();
