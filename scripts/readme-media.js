#!/usr/bin/env node
// Regenerates the pictures in the README: each preset's elite as a GIF and
// the fitness plot of one run, into docs/media/. Deterministic: the same
// code and engine build give the same runs (the pixels can differ slightly
// with the fonts installed).  Usage: node scripts/readme-media.js
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { evolve, loadPreset, loadEngine, listPresets, createEliteDocument, prepareReplay, renderGif, plotGenerations } from '../lib/index.js';

const OUT = fileURLToPath(new URL('../docs/media/', import.meta.url));
const engine = await loadEngine('box2d-wasm');
for (const name of listPresets()) {
  const model = loadPreset(name);
  const run = await evolve({ model, engine, config: { seed: 1, generations: 300 } });
  const doc = createEliteDocument({ model, elite: run.elite, config: run.config, engine });
  const gif = join(OUT, `${name}.gif`);
  const r = await renderGif(prepareReplay(doc, engine), gif, { width: 400, height: 225, fps: 20, holdEnd: 1 });
  console.log(`${gif}: ${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB, elite ${run.elite.fitness.total.toFixed(1)} from generation ${run.elite.generation}`);
  if (name === 'human') {
    const plot = join(OUT, 'human-fitness.png');
    await plotGenerations(run.reports, plot, { title: 'human, seed 1, population 20' });
    console.log(plot);
  }
}
