#!/usr/bin/env node
// npm run bench:gaits: do the creatures walk? Presets × fitness profiles ×
// seeds, each an evolution of 300 generations × 20 with the default GA, and
// for each the final elite's gait: goal reached, upright, maxTilt, speed,
// cost of transport, the first generation at the goal, and its steps to the
// goal then and at the end (does the search keep improving after the goal?).
// Runs are independent, so they go in parallel, one per core.
// Usage: node bench/gaits.js [--presets a,b|file.json] [--profiles report,natural] [--seeds 1-10]
//          [--generations 300] [--selection roulette] [--jobs N] [--json]
import { parseArgs } from 'node:util';
import { availableParallelism } from 'node:os';
import { Piscina } from 'piscina';
import { listPresets } from '../lib/index.js';
import { seedRange } from './support.js';

const { values } = parseArgs({
  options: {
    presets: { type: 'string' },
    profiles: { type: 'string', default: 'report,natural' },
    seeds: { type: 'string', default: '1-10' },
    generations: { type: 'string', default: '300' },
    population: { type: 'string', default: '20' },
    selection: { type: 'string' },
    jobs: { type: 'string', default: String(availableParallelism()) },
    json: { type: 'boolean', default: false },
  },
});
const creatures = values.presets ? values.presets.split(',') : listPresets();
const profiles = values.profiles.split(',');
const seeds = seedRange(values.seeds);
const pool = new Piscina({ filename: new URL('./gaits/run-one.js', import.meta.url).href, minThreads: Number(values.jobs), maxThreads: Number(values.jobs), idleTimeout: Infinity });

const tasks = [];
for (const creature of creatures) for (const profile of profiles) for (const seed of seeds) {
  const config = { seed, generations: Number(values.generations), populationSize: Number(values.population), fitness: profile };
  if (values.selection) config.selection = values.selection;
  tasks.push({ creature, profile, seed, run: pool.run({ creature, config }) });
}
const rows = [];
for (const t of tasks) rows.push({ creature: t.creature, profile: t.profile, seed: t.seed, ...(await t.run) });
await pool.destroy();

if (values.json) {
  console.log(JSON.stringify(rows));
} else {
  const f = (x, d) => (x === null || x === undefined ? '—' : x.toFixed(d));
  console.log(`gaits: ${values.generations} generations × ${values.population}, ${values.selection ?? 'roulette'} selection, seeds ${values.seeds}`);
  console.log('creature  profile  seed  goal  upright  maxTilt  speed   CoT    upright progress  first gen at goal  steps to goal (first → final)');
  for (const r of rows) {
    console.log(`${r.creature.padEnd(9)} ${r.profile.padEnd(8)} ${String(r.seed).padStart(4)}  ${r.goal ? 'yes ' : 'no  '} ${f(r.upright, 2).padStart(7)} ${f(r.maxTilt, 0).padStart(7)}° ${f(r.speed, 2).padStart(6)} ${f(r.costOfTransport, 2).padStart(7)}  ${`${f(r.uprightProgress * 100, 0)}%`.padStart(16)}  ${String(r.firstGoalGeneration ?? '—').padStart(17)}  ${r.stepsToGoalFirst ?? '—'} → ${r.stepsToGoalFinal ?? '—'}`);
  }
  console.log();
  console.log('(upright progress: how far the elite gets, as a share of the goal distance, before it first falls, scored by the natural profile\'s progress term)');
  console.log('summary (seeds that reach the goal; of those, upright ≥ 0.9 and maxTilt ≤ 45°; maxTilt ≤ 90°; median upright progress; median steps to goal first → final):');
  const median = (xs) => { const s = xs.filter((x) => x !== null).sort((a, b) => a - b); return s.length ? s[Math.floor(s.length / 2)] : null; };
  for (const creature of creatures) for (const profile of profiles) {
    const mine = rows.filter((r) => r.creature === creature && r.profile === profile);
    const goal = mine.filter((r) => r.goal);
    const walk = goal.filter((r) => r.upright >= 0.9 && r.maxTilt <= 45);
    const noFlip = goal.filter((r) => r.maxTilt <= 90);
    console.log(`  ${creature.padEnd(9)} ${profile.padEnd(8)} goal ${goal.length}/${mine.length}, walks ${walk.length}/${mine.length}, no flip ${noFlip.length}/${mine.length}, upright progress ${(median(mine.map((r) => r.uprightProgress)) * 100).toFixed(0)}%, `
      + `steps to goal ${median(goal.map((r) => r.stepsToGoalFirst)) ?? '—'} → ${median(goal.map((r) => r.stepsToGoalFinal)) ?? '—'}`);
  }
}
