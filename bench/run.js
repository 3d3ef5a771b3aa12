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
import { listPresets, loadPreset, loadEngine, simulate, randomChromosome, createRandom, DEFAULT_CONFIG } from '../lib/internals.js';
import { loadBox2D, bareEvaluate } from './bare-box2d.js';
import { runScaling } from './scaling.js';
import { runStartupBench } from './startup.js';
import { runRenderBench } from './render.js';
import { runAdapterBench } from './adapters.js';
import { runQueueBench } from './queue.js';
import { runBarrierBench } from './barrier.js';

const { values } = parseArgs({ options: {
  rounds: { type: 'string', default: '15' }, // of the overhead part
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
  // CPU time, not wall time: on a machine whose cores other work shares,
  // wall-clock ratios swing 0.5-1.5x with the neighbours, while the CPU time
  // a piece of work takes moves far less. process.cpuUsage() counts every
  // thread of this process, so the GC's helper threads bill each side for
  // its own garbage (Node 20 has no per-thread clock; process.threadCpuUsage
  // came in 23.9). What the neighbours still change (shared caches, the
  // other hyperthread) they change for both sides alike if the two run
  // close together: each individual runs on both sides back to back, which
  // side goes first alternating. A round is every individual, repeated to
  // at least MIN_ROUND_MS of CPU per side so that garbage collections
  // average out; the ratio is the median over rounds, printed with the
  // middle half of the rounds as its spread.
  const MIN_ROUND_MS = 100;
  const WARM_MS = 500; // the JIT's tiers settle well within this (the first preset read 2-3% low with less)
  const cpuMs = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
  const quantile = (xs, q) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(q * xs.length))];
  const load = () => loadavg().map((l) => l.toFixed(2)).join(' ');
  console.log(`\nadapter overhead: ${engine.name} ${engine.version} (${engine.build}); ${N} random individuals per preset, each run by both sides back to back; CPU time, median of ${ROUNDS} rounds of >= ${MIN_ROUND_MS} ms per side; load average ${load()}`);
  console.log('preset   joints  evals/s  steps/s   bare steps/s  simulate / bare (CPU)  middle half     wall');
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
    const adapterSide = (i) => simulate(engine, model, chromosomes[i], opts);
    const bareSide = (i) => bareEvaluate(b2, model, chromosomes[i], steps[i], opts);
    let fastest = Infinity;
    const warmStart = cpuMs();
    for (let pass = 0; pass < 3 || cpuMs() - warmStart < WARM_MS; pass++) {
      for (const side of [adapterSide, bareSide]) {
        const t = cpuMs();
        for (let i = 0; i < N; i++) side(i);
        fastest = Math.min(fastest, cpuMs() - t);
      }
    }
    const repeats = Math.max(1, Math.ceil(MIN_ROUND_MS / Math.max(fastest, 0.1)));
    const ratios = [], wallRatios = [], adapterMs = [], bareMs = [];
    for (let round = 0; round < ROUNDS; round++) {
      let a = 0, b = 0, aWall = 0, bWall = 0;
      for (let k = 0; k < repeats; k++) {
        for (let i = 0; i < N; i++) {
          const adapterFirst = (i + k + round) % 2 === 0;
          const w0 = performance.now(), c0 = cpuMs();
          if (adapterFirst) adapterSide(i); else bareSide(i);
          const w1 = performance.now(), c1 = cpuMs();
          if (adapterFirst) bareSide(i); else adapterSide(i);
          const w2 = performance.now(), c2 = cpuMs();
          if (adapterFirst) { a += c1 - c0; b += c2 - c1; aWall += w1 - w0; bWall += w2 - w1; } else { b += c1 - c0; a += c2 - c1; bWall += w1 - w0; aWall += w2 - w1; }
        }
      }
      ratios.push(b / a);
      wallRatios.push(bWall / aWall);
      adapterMs.push(a / repeats);
      bareMs.push(b / repeats);
    }
    const a = quantile(adapterMs, 0.5) / 1000;
    const b = quantile(bareMs, 0.5) / 1000;
    const ratio = quantile(ratios, 0.5);
    worst = Math.min(worst, ratio);
    const spread = `${quantile(ratios, 0.25).toFixed(3)}-${quantile(ratios, 0.75).toFixed(3)}`;
    console.log(`${name.padEnd(8)} ${String(model.joints.length).padStart(6)} ${(N / a).toFixed(0).padStart(8)} ${(totalSteps / a).toFixed(0).padStart(8)} ${(totalSteps / b).toFixed(0).padStart(14)}  ${ratio.toFixed(3).padStart(20)}×  ${spread.padStart(11)}  ${quantile(wallRatios, 0.5).toFixed(3).padStart(6)}×  (goal >= 0.93×)`);
  }
  console.log(`load average after: ${load()}`);
  goal('per core: simulate / bare box2d-wasm loop (CPU time), worst preset', worst, 0.93);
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
