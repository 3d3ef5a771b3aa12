#!/usr/bin/env node
// npm run bench:terrain: do the creatures cross terrain, and do gaits bred on
// several tracks carry over to unseen ones? Three sections:
//   goal        presets × terrain kinds × seeds: each an evolution on the
//               track with that seed (GA seed = terrain seed); goal reached,
//               gait metrics, the first generation at the goal.
//   generalise  per preset, elites bred on hills with --terrain-samples K
//               against elites bred on one track, each tested on unseen hill
//               seeds (replay --terrain-seed): how many reach the goal.
//   tasks       jump (flat ground) and climb (stairs): the task done or not.
// Runs are independent, so they go in parallel (--jobs, default one per core).
// Usage: node bench/terrain.js [--sections goal,generalise,tasks] [--presets human,mudfish]
//   [--kinds hills,stairs,gaps,stumps,course] [--seeds 1-10] [--optimizer cmaes] [--evaluations 6000]
//   [--stop-at-goal] [--fitness report] [--samples 4] [--unseen 20] [--breed-seeds 1-5] [--jobs N] [--json]
// The optimizer defaults to CMA-ES at 6,000 evaluations, the best of issue 14 (docs/optimizers.md);
// --optimizer ga runs the report's GA (--generations, --population).
// SKELEVO_BENCH_ELITES=DIR also writes every elite there (for docs/terrain.md's GIFs).
import { parseArgs } from 'node:util';
import { availableParallelism } from 'node:os';
import { Piscina } from 'piscina';
import { listPresets } from '../lib/index.js';
import { seedRange } from './support.js';

const { values } = parseArgs({
  options: {
    sections: { type: 'string', default: 'goal,generalise,tasks' },
    presets: { type: 'string' },
    kinds: { type: 'string', default: 'hills,stairs,gaps,stumps,course' },
    seeds: { type: 'string', default: '1-10' },
    optimizer: { type: 'string', default: 'cmaes' },
    evaluations: { type: 'string', default: '6000' },
    'stop-at-goal': { type: 'boolean', default: false },
    generations: { type: 'string', default: '300' },
    population: { type: 'string', default: '20' },
    fitness: { type: 'string', default: 'report' },
    samples: { type: 'string', default: '4' },
    unseen: { type: 'string', default: '20' },
    'breed-seeds': { type: 'string', default: '1-5' },
    jobs: { type: 'string', default: String(availableParallelism()) },
    json: { type: 'boolean', default: false },
  },
});
const sections = values.sections.split(',');
const creatures = values.presets ? values.presets.split(',') : listPresets();
const kinds = values.kinds.split(',');
const seeds = seedRange(values.seeds);
const breedSeeds = seedRange(values['breed-seeds']);
// unseen hill seeds: far from every seed a run breeds on
const unseen = Array.from({ length: Number(values.unseen) }, (_, i) => 1001 + i);
const base = values.optimizer === 'ga'
  ? { generations: Number(values.generations), populationSize: Number(values.population), fitness: values.fitness }
  : { optimizer: values.optimizer, evaluations: Number(values.evaluations), fitness: values.fitness };
if (values['stop-at-goal']) base.stopAtGoal = true;
const budget = values.optimizer === 'ga' ? `the GA, ${base.generations} generations × ${base.populationSize}` : `${values.optimizer}, ${base.evaluations} evaluations`;
const pool = new Piscina({ filename: new URL('./terrain/run-one.js', import.meta.url).href, minThreads: Number(values.jobs), maxThreads: Number(values.jobs), idleTimeout: Infinity });

const jobs = [];
const add = (section, label, job) => jobs.push({ section, label, ...job, run: pool.run(job) });
if (sections.includes('goal')) {
  for (const creature of creatures) for (const kind of kinds) for (const seed of seeds) {
    add('goal', {}, { creature, kind, terrainSeed: seed, config: { ...base, seed }, unseen: [] });
  }
}
if (sections.includes('generalise')) {
  for (const creature of creatures) for (const samples of [1, Number(values.samples)]) for (const seed of breedSeeds) {
    add('generalise', { samples }, { creature, kind: 'hills', terrainSeed: seed, config: { ...base, seed, terrainSamples: samples }, unseen });
  }
}
if (sections.includes('tasks')) {
  for (const creature of creatures) for (const [task, kind] of [['jump', 'flat'], ['climb', 'stairs']]) for (const seed of breedSeeds) {
    add('tasks', { task }, { creature, kind, terrainSeed: seed, config: { ...base, seed, task }, unseen: [] });
  }
}
const rows = [];
for (const j of jobs) {
  rows.push({ section: j.section, creature: j.creature, kind: j.kind, seed: j.config.seed, ...j.label, ...(await j.run) });
  // each run as it ends, so that a long benchmark stopped early keeps what it measured
  process.stderr.write(`${JSON.stringify(rows.at(-1))}\n`);
}
await pool.destroy();

if (values.json) {
  console.log(JSON.stringify(rows));
  process.exit(0);
}
const f = (x, d) => (x === null || x === undefined ? '—' : x.toFixed(d));
console.log(`terrain: ${budget}${base.stopAtGoal ? ' (stopping at the goal)' : ''}, ${base.fitness} profile, box2d-wasm`);
const goalRows = rows.filter((r) => r.section === 'goal');
if (goalRows.length) {
  console.log(`\ngoal: presets × kinds × seeds ${values.seeds}`);
  console.log('creature  kind     seed  goal  first gen  upright  maxTilt  speed    CoT');
  for (const r of goalRows) {
    console.log(`${r.creature.padEnd(9)} ${r.kind.padEnd(8)} ${String(r.seed).padStart(4)}  ${r.goal ? 'yes ' : 'no  '} ${String(r.firstGoalGeneration ?? '—').padStart(9)} ${f(r.upright, 2).padStart(8)} ${f(r.maxTilt, 0).padStart(7)}° ${f(r.speed, 2).padStart(6)} ${f(r.costOfTransport, 2).padStart(6)}`);
  }
  console.log('\nsummary: seeds at the goal (of them, upright ≥ 0.9 and maxTilt ≤ 45°: a natural gait)');
  for (const creature of creatures) {
    console.log(`  ${creature.padEnd(9)} ${kinds.map((kind) => {
      const mine = goalRows.filter((r) => r.creature === creature && r.kind === kind);
      const at = mine.filter((r) => r.goal);
      return `${kind} ${at.length}/${mine.length} (${at.filter((r) => r.upright >= 0.9 && r.maxTilt <= 45).length})`;
    }).join('  ')}`);
  }
}
const gen = rows.filter((r) => r.section === 'generalise');
if (gen.length) {
  console.log(`\ngeneralise: bred on hills (seeds ${values['breed-seeds']}), tested on ${unseen.length} unseen hill seeds (${unseen[0]}–${unseen.at(-1)})`);
  console.log('creature  bred on              seed  own track  unseen at goal');
  for (const r of gen) {
    console.log(`${r.creature.padEnd(9)} ${(r.samples === 1 ? 'one track' : `${r.samples} samples`).padEnd(20)} ${String(r.seed).padStart(4)}  ${(r.goal ? 'yes' : 'no').padStart(9)}  ${r.unseen}/${r.unseenCount}`);
  }
  console.log('summary: share of unseen seeds at the goal, over all elites');
  for (const creature of creatures) for (const samples of [1, Number(values.samples)]) {
    const mine = gen.filter((r) => r.creature === creature && r.samples === samples);
    const hit = mine.reduce((a, r) => a + r.unseen, 0);
    const all = mine.reduce((a, r) => a + r.unseenCount, 0);
    console.log(`  ${creature.padEnd(9)} ${(samples === 1 ? 'one track' : `--terrain-samples ${samples}`).padEnd(22)} ${hit}/${all} (${f((100 * hit) / all, 0)}%)`);
  }
}
const taskRows = rows.filter((r) => r.section === 'tasks');
if (taskRows.length) {
  console.log(`\ntasks: jump on flat ground, climb on stairs (seeds ${values['breed-seeds']})`);
  console.log('creature  task   seed  done  first gen  task term (of its weight)');
  for (const r of taskRows) {
    const term = r.task === 'jump' ? r.fitness.jump : r.fitness.climb;
    console.log(`${r.creature.padEnd(9)} ${r.task.padEnd(6)} ${String(r.seed).padStart(4)}  ${r.goal ? 'yes ' : 'no  '} ${String(r.firstGoalGeneration ?? '—').padStart(9)}  ${f(term / 100000, 3)}`);
  }
}
console.log(`\n(${rows.reduce((a, r) => a + r.seconds, 0).toFixed(0)} s of evolution over ${rows.length} runs)`);
