#!/usr/bin/env node
// Regenerates the pictures in the README: each preset's elite under the
// report's fitness and under `natural`, side by side, as GIFs, and the
// fitness plot (with its gait panel) of one run, into docs/media/.
// Deterministic: the same code and engine build give the same runs (the
// pixels can differ slightly with the fonts installed).
// Usage: node scripts/readme-media.js [--seed 1]
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { evolve, loadPreset, loadEngine, listPresets, createEliteDocument, prepareReplay, renderGif, plotGenerations } from '../lib/internals.js';

const { values } = parseArgs({ options: { seed: { type: 'string', default: '1' } } });
const seed = Number(values.seed);
const OUT = fileURLToPath(new URL('../docs/media/', import.meta.url));
const engine = await loadEngine('box2d-wasm');
for (const name of listPresets()) {
  for (const fitness of ['report', 'natural']) {
    const model = loadPreset(name);
    const run = await evolve({ model, engine, config: { seed, generations: 300, fitness } });
    const doc = createEliteDocument({ model, elite: run.elite, config: run.config, engine });
    const gif = join(OUT, fitness === 'report' ? `${name}.gif` : `${name}-natural.gif`);
    const r = await renderGif(prepareReplay(doc, engine), gif, { width: 400, height: 225, fps: 20, holdEnd: 1 });
    const g = run.elite.gait;
    console.log(`${gif}: ${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB, elite ${run.elite.fitness.total.toFixed(1)} from generation ${run.elite.generation}, `
      + `goal ${run.elite.goalReached ? 'reached' : 'not reached'}, upright ${g.upright.toFixed(2)}, maxTilt ${g.maxTilt.toFixed(0)}°`);
    if (name === 'human' && fitness === 'natural') {
      const plot = join(OUT, 'human-fitness.png');
      await plotGenerations(run.reports, plot, { title: `human, natural fitness, seed ${seed}, population 20`, goal: 100000 });
      console.log(plot);
    }
  }
}
