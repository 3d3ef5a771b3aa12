#!/usr/bin/env node
// Does every preset reach its goal? Runs seeds 1–5 of each preset for up to
// 300 generations of population 20 (the acceptance bar: at least 4 of
// 5 seeds per preset put the head across the goal line) and prints a table.
// Usage: node bench/presets.js [--presets a,b] [--seeds 1,2,3] [--generations N] [--markdown]
import { parseArgs } from 'node:util';
import { evolve, listPresets, loadPreset, loadEngine } from '../lib/index.js';

const { values } = parseArgs({
  options: {
    presets: { type: 'string' },
    seeds: { type: 'string', default: '1,2,3,4,5' },
    generations: { type: 'string', default: '300' },
    markdown: { type: 'boolean', default: false },
  },
});
const presets = values.presets ? values.presets.split(',') : listPresets();
const seeds = values.seeds.split(',').map(Number);
const generations = Number(values.generations);
const engine = await loadEngine();

const rows = [];
// one line per run as it ends, under a header: a full table takes minutes
if (!values.markdown) {
  console.log(`${presets.length} presets × seeds ${seeds.join(',')}, up to ${generations} generations each, stopping at the goal`);
  console.log(['preset', 'seed', 'goalGeneration', 'elite', 'evaluations', 'seconds'].join('\t'));
}
for (const name of presets) {
  const model = loadPreset(name);
  for (const seed of seeds) {
    const t0 = performance.now();
    const run = await evolve({ model, engine, config: { seed, generations, stopAtGoal: true } });
    const evaluations = run.reports.reduce((n, g) => n + g.evaluations, 0);
    rows.push({
      preset: name, seed, goalGeneration: run.firstGoalGeneration ?? '—',
      elite: run.elite.fitness.total.toFixed(1), evaluations,
      seconds: ((performance.now() - t0) / 1000).toFixed(1),
    });
    if (!values.markdown) console.log(Object.values(rows.at(-1)).join('\t'));
  }
}

const summary = presets.map((p) => {
  const mine = rows.filter((r) => r.preset === p);
  return `${p}: ${mine.filter((r) => r.goalGeneration !== '—').length}/${mine.length} seeds reached the goal`;
});
if (values.markdown) {
  console.log('| preset | seed | first generation at goal | final elite fitness | evaluations | seconds |');
  console.log('|---|---|---|---|---|---|');
  for (const r of rows) console.log(`| ${Object.values(r).join(' | ')} |`);
  console.log();
}
console.log(summary.join('\n'));
