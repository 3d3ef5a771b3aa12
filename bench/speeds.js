#!/usr/bin/env node
// node bench/speeds.js: one controller bred over several speeds at once,
// asked for each in turn during one replay. Each seed evolves a creature under
// the locomotion profile with `--froude F1,F2,…` (each speed asked for over an
// equal share of the time, the controller told the speed of the step), and
// its final elite is replayed once; each share of that replay, less its first
// second (the change of speed), is judged on its own: its Froude number and
// its feet's gait (lib/gait/feet.js), as a viewer would see the creature walk
// slowly and run fast.
//
// Usage: node bench/speeds.js [--preset human] [--seeds 1-10] [--froude 0.1,0.25,0.4,1] [--seconds 20]
//   [--evaluations 6000] [--controller simbicon] [--jobs 2] [--elites DIR] [--json]
import { parseArgs } from 'node:util';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir, availableParallelism } from 'node:os';
import { join } from 'node:path';
import { createRunner } from './locomotion/processes.js';
import { seedRange } from './support.js';
import { loadEngine, readEliteFile, replayElite, readFeet, froudeHeight, loadPreset, loadSkeletonFile } from '../lib/internals.js';

const { values } = parseArgs({
  options: {
    preset: { type: 'string', default: 'human' },
    seeds: { type: 'string', default: '1-10' },
    froude: { type: 'string', default: '0.1,0.25,0.4,1' },
    seconds: { type: 'string', default: '20' },
    evaluations: { type: 'string', default: '6000' },
    controller: { type: 'string', default: 'simbicon' },
    jobs: { type: 'string', default: String(availableParallelism()) },
    elites: { type: 'string' },
    json: { type: 'boolean', default: false },
  },
});
const speeds = values.froude.split(',').map(Number);
const seeds = seedRange(values.seeds);
const dir = values.elites ?? mkdtempSync(join(tmpdir(), 'skelevo-speeds-'));
const run = createRunner(Number(values.jobs));
const engine = await loadEngine('box2d-wasm');
const model = values.preset.endsWith('.json') ? loadSkeletonFile(values.preset) : loadPreset(values.preset);
const g = Math.hypot(...model.world.gravity) || 10;
const h = froudeHeight(model);

const started = performance.now();
await Promise.all(seeds.map((seed) => run({
  creature: values.preset, elitesDir: dir,
  config: { seed, optimizer: 'cmaes', controller: values.controller, fitness: 'locomotion', evaluations: Number(values.evaluations), locomotion: { seconds: Number(values.seconds), froude: speeds } },
})));

const rows = [];
for (const seed of seeds) {
  const elite = readEliteFile(join(dir, `${model.name}-seed${seed}.json`));
  const r = replayElite(elite, engine, { recordEvery: 1, contacts: true });
  const t = /** @type {any} */ (r.result.trajectory);
  const n = t.frameCount - 1;
  const share = Math.round(Number(values.seconds) / t.timeStep / speeds.length);
  const settle = Math.round(1 / t.timeStep);
  const nb = t.bodies.length;
  const segments = speeds.map((asked, k) => {
    const from = k * share + settle, end = Math.min(n, (k + 1) * share);
    if (end - from < settle) return { asked, froude: null, gait: 'fell' };
    const v = (t.poses[end * nb * 3] - t.poses[from * nb * 3]) / ((end - from) * t.timeStep);
    const froude = (Math.sign(v) * v * v) / (g * h);
    const feet = readFeet(t, { from, end, gravity: g, froude });
    return { asked, froude, gait: feet.gait, flight: feet.flight, duty: feet.feet.map((f) => f.duty) };
  });
  rows.push({ seed, survived: r.result.steps * t.timeStep, segments });
}
if (!values.elites) rmSync(dir, { recursive: true, force: true });

if (values.json) console.log(JSON.stringify(rows));
else {
  const f = (x, d) => (x === null || x === undefined ? '—' : x.toFixed(d));
  console.log(`bench:speeds: ${values.preset}, ${values.controller}, ${values.evaluations} evaluations, seeds ${values.seeds}, asked for Froude ${speeds.join(', ')} in turn over ${values.seconds} s; `
    + `${((performance.now() - started) / 60000).toFixed(1)} min`);
  const head = `| seed | survived s | ${speeds.map((s) => `asked ${s}: Froude, gait, airborne`).join(' | ')} |`;
  console.log(head);
  console.log(head.replace(/[^|]+/g, '---'));
  for (const r of rows) {
    console.log(`| ${r.seed} | ${f(r.survived, 1)} | ${r.segments.map((s) => `${f(s.froude, 2)}, ${s.gait}, ${s.flight === undefined ? '—' : `${(s.flight * 100).toFixed(0)}%`}`).join(' | ')} |`);
  }
  const counts = speeds.map((s, k) => {
    const walks = rows.filter((r) => r.segments[k].gait === 'walk').length;
    const runs = rows.filter((r) => r.segments[k].gait === 'run').length;
    return `asked ${s}: ${walks} walk, ${runs} run of ${rows.length}`;
  });
  console.log(`\n${counts.join('; ')}`);
}
