#!/usr/bin/env node
// npm run bench:animations: the animation outputs' two measured goals.
//  1. Gait loops: for each preset bred with the natural profile (seeds, 300
//     generations × 20, the default GA), does its elite have a gait loop,
//     and what is the loop's seam error (as a share of the creature's size)?
//  2. The evolution film: a run's improved elites, 600 frames in all, to one
//     GIF at the film's default size (480×270, 30 fps), on 1 thread and on
//     auto, timed from the run directory to the file (replays included),
//     median of 3, the bytes compared.
// Usage: node bench/animations.js [--presets human,spider] [--seeds 1-5] [--generations 300] [--only loops,film]
import { parseArgs } from 'node:util';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join } from 'node:path';
import {
  evolve, loadPreset, loadEngine, listPresets, createEliteDocument, prepareReplay, findGaitLoop, runEvolution, prepareRun, readRunElites, renderFilm,
} from '../lib/internals.js';
import { seedRange } from './support.js';

const { values } = parseArgs({
  options: {
    presets: { type: 'string' },
    seeds: { type: 'string', default: '1-5' },
    generations: { type: 'string', default: '300' },
    only: { type: 'string', default: 'loops,film' },
  },
});
const only = values.only.split(',');
const engine = await loadEngine('box2d-wasm');
console.log(`load average at start: ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);

if (only.includes('loops')) {
  console.log(`gait loops of natural-profile elites (${values.generations} generations × 20, seeds ${values.seeds}); tolerance 5% of the creature's size`);
  console.log('preset    seed  replay s  loop                                         seam (pose)  seam (with motion)');
  for (const name of values.presets ? values.presets.split(',') : listPresets()) {
    for (const seed of seedRange(values.seeds)) {
      const model = loadPreset(name);
      const run = await evolve({ model, engine, workers: 1, config: { seed, generations: Number(values.generations), fitness: 'natural' } });
      const replay = prepareReplay(createEliteDocument({ model, elite: run.elite, config: run.config, engine }), engine);
      const seconds = ((replay.trajectory.frameCount - 1) * replay.trajectory.timeStep).toFixed(2).padStart(8);
      let line;
      try {
        const loop = findGaitLoop(replay.trajectory);
        line = `${`${loop.cycles} cycle(s), ${loop.duration.toFixed(2)} s from ${(loop.startFrame / 60).toFixed(2)} s, ${loop.speed.toFixed(2)} m/s`.padEnd(44)} `
          + `${`${((loop.seamError / loop.size) * 100).toFixed(2)}%`.padStart(11)}  ${`${(loop.relativeSeamError * 100).toFixed(2)}%`.padStart(18)}`;
      } catch (e) {
        line = `none: ${String(e.message).replace(/^no gait cycle: /, '').slice(0, 110)}`;
      }
      console.log(`${name.padEnd(9)} ${String(seed).padStart(4)}  ${seconds}  ${line}`);
    }
  }
}

if (only.includes('film')) {
  // A run whose improved elites make about 600 frames at 2 s each (61 frames + 15 held).
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-bench-film-'));
  await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), config: { seed: 1, generations: 40 }, outDir: join(dir, 'run') }), workers: 1 });
  const { elites } = readRunElites(join(dir, 'run'));
  const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  const times = { 1: [], auto: [] };
  let bytes = null;
  let frames = 0;
  let identical = true;
  for (let round = 0; round < 3; round++) {
    for (const threads of /** @type {const} */ ([1, 'auto'])) {
      const file = join(dir, `film-${threads}.gif`);
      const t0 = performance.now();
      const r = await renderFilm(readRunElites(join(dir, 'run')).elites, engine, file, { threads });
      times[threads].push((performance.now() - t0) / 1000);
      frames = r.frames;
      const b = readFileSync(file);
      if (bytes && !b.equals(bytes)) identical = false;
      bytes = b;
    }
  }
  console.log(`the evolution film: ${elites.length} improved elites of a 40-generation mudfish run, ${frames} frames at 480×270, 30 fps, ${(bytes.length / 1024).toFixed(0)} KiB`);
  console.log(`  1 thread    ${median(times[1]).toFixed(2)} s  (${(frames / median(times[1])).toFixed(0)} frames/s, replays included)`);
  console.log(`  auto        ${median(times.auto).toFixed(2)} s  (${(frames / median(times.auto)).toFixed(0)} frames/s)  ${identical ? 'byte-identical' : 'BYTES DIFFER'}`);
  console.log(`  ${frames}-frame film: ${median(times.auto).toFixed(2)} s (goal < 5 s)`);
}
console.log(`load average at end: ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);
