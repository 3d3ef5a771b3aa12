#!/usr/bin/env node
// Renders the README's first row: each preset walking under the locomotion
// profile, as a seamless gait loop (what `skelevo render --loop --footfalls`
// makes) with its footfall diagram, from the elites `npm run bench:locomotion
// -- --elites DIR` wrote. Each preset's elite of the lowest seed that walks
// (the verdict natural, and for a creature with legs its gait a walk) is
// used (for the creatures whose target is a loop, the lowest seed with a
// loop), and the seed is printed, so that the README can say which it shows.
// Usage: node scripts/locomotion-media.js --elites DIR [--presets human,spider,…] [--out docs/media]
import { join } from 'node:path';
import { readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { loadEngine, readEliteFile, prepareReplay, findGaitLoop, renderGif } from '../lib/index.js';

const { values } = parseArgs({
  options: {
    elites: { type: 'string' },
    presets: { type: 'string', default: 'human,spider,mudfish,strider,snake,chain' },
    out: { type: 'string', default: fileURLToPath(new URL('../docs/media/', import.meta.url)) },
  },
});
if (!values.elites) throw new Error('give --elites DIR: the directory bench:locomotion --elites wrote');
const engine = await loadEngine('box2d-wasm');
const files = readdirSync(values.elites);
for (const name of values.presets.split(',')) {
  const seeds = files.map((f) => new RegExp(`^${name}-seed(\\d+)\\.json$`).exec(f)).filter(Boolean).map((m) => Number(m[1])).sort((a, b) => a - b);
  const elites = seeds.map((seed) => ({ seed, elite: readEliteFile(join(values.elites, `${name}-seed${seed}.json`)) }));
  const walks = (w) => w?.natural && (w.gait === 'walk' || w.gait === 'crawl');
  const pick = elites.find((e) => walks(e.elite.walk)) ?? elites.find((e) => e.elite.walk?.loopSeam !== null && e.elite.walk?.loopSeam <= 0.05);
  if (!pick) { console.log(`${name}: no elite with a natural walk or a loop among seeds ${seeds.join(', ')}`); continue; }
  const replay = prepareReplay(pick.elite, engine, { pastTheGoal: true });
  const loop = findGaitLoop(replay.trajectory);
  const gif = join(values.out, `${name}-locomotion.gif`);
  const legged = Boolean(replay.trajectory.legs?.length);
  const r = await renderGif(replay, gif, { loop, width: 400, height: 225, fps: 20, footfalls: legged });
  const w = pick.elite.walk;
  const pc = (x) => (x === null || x === undefined ? '—' : `${(x * 100).toFixed(0)}%`);
  console.log(`${gif}: seed ${pick.seed}, ${w.natural ? 'natural' : 'not natural, a loop'}${w.gait ? `, a ${w.gait}` : ''}: Froude ${w.froude.toFixed(3)}, tilt ${w.tiltRms.toFixed(1)}° RMS, `
    + `head bob ${w.headBob.toFixed(2)}, low ${w.headLow.toFixed(2)}${legged ? `, airborne ${pc(w.flight)}, duty ${w.feet.map((f) => f.duty.toFixed(2)).join('/')}` : ''}; `
    + `${loop.cycles} cycle(s) of ${loop.period.toFixed(2)} s, seam ${(loop.relativeSeamError * 100).toFixed(2)}%; ${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB`);
}
