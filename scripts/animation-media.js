#!/usr/bin/env node
// Regenerates docs/rendering.md's animation pictures: the natural mudfish's and
// snake's gait loops (seed 1, 300 generations, as in docs/how-it-works.md's gaits table) as
// GIFs walking in place, and the mudfish loop's sprite sheet with its atlas,
// into docs/media/. Deterministic, like scripts/readme-media.js (the pixels
// can differ slightly with the fonts installed).
// Usage: node scripts/animation-media.js [--seed 1]
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { evolve, loadPreset, loadEngine, createEliteDocument, prepareReplay, findGaitLoop, renderGif, renderSpriteSheet } from '../lib/internals.js';

const { values } = parseArgs({ options: { seed: { type: 'string', default: '1' } } });
const seed = Number(values.seed);
const OUT = fileURLToPath(new URL('../docs/media/', import.meta.url));
const engine = await loadEngine('box2d-wasm');
for (const name of ['mudfish', 'snake']) {
  const model = loadPreset(name);
  const run = await evolve({ model, engine, config: { seed, generations: 300, fitness: 'natural' } });
  const replay = prepareReplay(createEliteDocument({ model, elite: run.elite, config: run.config, engine }), engine);
  const loop = findGaitLoop(replay.trajectory);
  const gif = join(OUT, `${name}-loop.gif`);
  const r = await renderGif(replay, gif, { loop, width: 400, height: 225, fps: 20 });
  console.log(`${gif}: ${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB; ${loop.cycles} cycle(s) of ${loop.period.toFixed(2)} s, `
    + `seam ${(loop.seamError * 1000).toFixed(1)} mm (${((loop.seamError / loop.size) * 100).toFixed(2)}% of its size)`);
  if (name === 'mudfish') {
    const s = await renderSpriteSheet(replay, join(OUT, `${name}-spritesheet.png`), { loop, width: 96, height: 72, fps: 10, columns: 7 });
    console.log(`${s.image} and ${s.atlas}: ${s.frames} frames, ${s.size.w}×${s.size.h} px`);
  }
}
