#!/usr/bin/env node
// npm run bench: throughput of evaluation on each preset, and the overhead
// of the adapter + simulation loop against a bare box2d-wasm loop doing the
// same work, measured in the same run, interleaved, as a ratio (the machines
// this runs on are noisy; absolute numbers are printed for context only).
import { parseArgs } from 'node:util';
import { listPresets, loadPreset, loadEngine, simulate, randomChromosome, createRandom, DEFAULT_CONFIG } from '../lib/index.js';
import { loadBox2D, bareEvaluate } from './bare-box2d.js';
import { runScaling } from './scaling.js';
import { runRenderBench } from './render.js';
import { runAdapterBench } from './adapters.js';
import { runQueueBench } from './queue.js';

const { values } = parseArgs({ options: {
  rounds: { type: 'string', default: '5' },
  individuals: { type: 'string', default: '40' },
} });
const ROUNDS = Number(values.rounds);
const N = Number(values.individuals);

const engine = await loadEngine();
const b2 = await loadBox2D();
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const opts = { motorStrength: DEFAULT_CONFIG.motorStrength, maxSteps: DEFAULT_CONFIG.maxSteps };

console.log(`adapter overhead: ${engine.name} ${engine.version} (${engine.build}); ${N} random individuals per preset, median of ${ROUNDS} interleaved rounds`);
console.log('preset   joints  evals/s  steps/s   bare steps/s  overhead (adapter / bare − 1)');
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
  if (!same) console.log(`${name}: WARNING the bare loop's physics differ from the adapter's; overhead below is not comparable`);
  const totalSteps = steps.reduce((a, b) => a + b, 0);
  const adapterTimes = [];
  const bareTimes = [];
  for (let round = -1; round < ROUNDS; round++) { // round -1 warms the JIT up and is not counted
    let t = performance.now();
    for (const c of chromosomes) simulate(engine, model, c, opts);
    const adapterMs = performance.now() - t;
    t = performance.now();
    chromosomes.forEach((c, i) => bareEvaluate(b2, model, c, steps[i], opts));
    const bareMs = performance.now() - t;
    if (round >= 0) { adapterTimes.push(adapterMs); bareTimes.push(bareMs); }
  }
  const a = median(adapterTimes) / 1000;
  const b = median(bareTimes) / 1000;
  console.log(`${name.padEnd(8)} ${String(model.joints.length).padStart(6)} ${(N / a).toFixed(0).padStart(8)} ${(totalSteps / a).toFixed(0).padStart(8)} ${(totalSteps / b).toFixed(0).padStart(14)}  ${((a / b - 1) * 100).toFixed(1).padStart(6)} %  (goal <= 10 %)`);
}

await runScaling();
await runRenderBench();
await runAdapterBench();
await runQueueBench();
