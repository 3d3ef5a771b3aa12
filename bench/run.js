#!/usr/bin/env node
// npm run bench: throughput of evaluation on each preset, and the cost of
// the adapter + simulation loop against a bare box2d-wasm loop doing the
// same work, measured in the same run, interleaved, as a ratio (the machines
// this runs on are noisy; absolute numbers are printed for context only).
// Then parallel evaluation, whole runs, rendering, engines and the queue,
// and at the end one table of the goals, each a ratio against a baseline
// measured in this run.
import { parseArgs } from 'node:util';
import { availableParallelism, loadavg } from 'node:os';
import { listPresets, loadPreset, loadEngine, simulate, randomChromosome, createRandom, DEFAULT_CONFIG } from '../lib/index.js';
import { loadBox2D, bareEvaluate } from './bare-box2d.js';
import { runScaling } from './scaling.js';
import { runStartupBench } from './startup.js';
import { runRenderBench } from './render.js';
import { runAdapterBench } from './adapters.js';
import { runQueueBench } from './queue.js';
import { runBarrierBench } from './barrier.js';

const { values } = parseArgs({ options: {
  rounds: { type: 'string', default: '5' },
  individuals: { type: 'string', default: '40' },
  only: { type: 'string' }, // comma-separated: overhead, scaling, barrier, startup, render, engines, queue
} });
const ROUNDS = Number(values.rounds);
const N = Number(values.individuals);
const only = values.only ? new Set(values.only.split(',')) : null;
const wanted = (part) => !only || only.has(part);

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const opts = { motorStrength: DEFAULT_CONFIG.motorStrength, maxSteps: DEFAULT_CONFIG.maxSteps };
const goals = [];
const goal = (what, value, target, unit = '×') => goals.push({ what, value, target, unit });

// The load average says whether other work shared the machine: the lead
// re-runs these on a quiet one.
console.log(`npm run bench: node ${process.version}, ${availableParallelism()} cores, load average at start ${loadavg().map((l) => l.toFixed(2)).join(' ')}`);

if (wanted('overhead')) {
  const engine = await loadEngine();
  const b2 = await loadBox2D();
  console.log(`\nadapter overhead: ${engine.name} ${engine.version} (${engine.build}); ${N} random individuals per preset, median of ${ROUNDS} interleaved rounds`);
  console.log('preset   joints  evals/s  steps/s   bare steps/s  simulate / bare');
  let worst = Infinity;
  for (const name of listPresets()) {
    const model = loadPreset(name);
    const r = createRandom(2024);
    const chromosomes = Array.from({ length: N }, () => randomChromosome(model.joints.length, r));
    // The bare loop runs each individual for exactly as many steps as the
    // adapter run took, so both do the same physics.
    const results = chromosomes.map((c) => simulate(engine, model, c, opts));
    const steps = results.map((res) => res.steps);
    // Same physics, or the comparison means nothing: the bare loop must end
    // with the head exactly where the adapter run left it.
    const same = chromosomes.every((c, i) => {
      const bare = bareEvaluate(b2, model, c, steps[i], opts);
      return bare.x - bare.x0 === results[i].finalDistance;
    });
    if (!same) console.log(`${name}: WARNING the bare loop's physics differ from the adapter's; the ratio below is not comparable`);
    const totalSteps = steps.reduce((a, b) => a + b, 0);
    const ratios = [];
    const adapterTimes = [];
    const bareTimes = [];
    for (let round = -1; round < ROUNDS; round++) { // round -1 warms the JIT up and is not counted
      let t = performance.now();
      for (const c of chromosomes) simulate(engine, model, c, opts);
      const adapterMs = performance.now() - t;
      t = performance.now();
      chromosomes.forEach((c, i) => bareEvaluate(b2, model, c, steps[i], opts));
      const bareMs = performance.now() - t;
      if (round >= 0) { adapterTimes.push(adapterMs); bareTimes.push(bareMs); ratios.push(bareMs / adapterMs); }
    }
    const a = median(adapterTimes) / 1000;
    const b = median(bareTimes) / 1000;
    const ratio = median(ratios);
    worst = Math.min(worst, ratio);
    console.log(`${name.padEnd(8)} ${String(model.joints.length).padStart(6)} ${(N / a).toFixed(0).padStart(8)} ${(totalSteps / a).toFixed(0).padStart(8)} ${(totalSteps / b).toFixed(0).padStart(14)}  ${ratio.toFixed(3).padStart(8)}×  (goal >= 0.93×)`);
  }
  goal('per core: simulate / bare box2d-wasm loop, worst preset', worst, 0.93);
}

if (wanted('scaling')) {
  const s = await runScaling();
  for (const name of Object.keys(s)) {
    goal(`${name}: pool of 1 / inline`, s[name].vsInline[1], 0.97);
    goal(`${name}: pool of 2 / inline, as a share of the ceiling (${s[name].ceiling[2].toFixed(2)}×)`, s[name].ofCeiling[2], 0.95, '');
  }
}
if (wanted('barrier')) await runBarrierBench();
if (wanted('startup')) {
  const r = await runStartupBench();
  goal('40-generation human run: --workers auto vs 1, start-up included', r.short, 1);
  goal(`300-generation human run: auto vs 1 as a share of the ceiling (${r.ceiling.toFixed(2)}×)`, r.longOfCeiling, 0.9, '');
}
if (wanted('render')) {
  const r = await runRenderBench();
  goal(`600-frame GIF: 2 threads vs 1${r.identical ? ', byte-identical' : ', BYTES DIFFER'}`, r.identical ? r.twoThreads : 0, 1.5);
}
if (wanted('engines')) await runAdapterBench();
if (wanted('queue')) await runQueueBench();

if (goals.length) {
  console.log(`\ngoals (issue 17), each a ratio against a baseline measured in this run; load average now ${loadavg().map((l) => l.toFixed(2)).join(' ')}`);
  for (const g of goals) {
    const ok = g.value >= g.target;
    console.log(`  ${ok ? 'met ' : 'NOT '}  ${g.what.padEnd(86)} ${g.value.toFixed(2).padStart(6)}${g.unit}  (goal >= ${g.target.toFixed(2)}${g.unit})`);
  }
}
