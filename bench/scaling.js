// Parallel evaluation: evaluations/s of real evolutions (population 20) on
// the inline evaluator and on the worker pool with 1, 2 and
// availableParallelism() workers, measured in one run and printed as ratios
// against inline. Generation 0 is left out of the rates: it includes the
// workers' start-up (loading the WASM), which a long run pays once.
//
// For context it also measures the machine's own parallel ceiling: the same
// simulation loop on one thread alone versus on two threads at once, with no
// pool in between. No evaluator can beat that ratio.
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import { evolve, loadPreset, loadEngine, createPoolEvaluator, resolveConfig } from '../lib/index.js';
import { simulationOptions } from '../lib/config.js';

const steadyRate = (run) => {
  const gs = run.reports.slice(1);
  return gs.reduce((n, g) => n + g.evaluations, 0) / gs.reduce((s, g) => s + g.seconds, 0);
};

const CEILING_WORKER = `
  const { parentPort, workerData } = require('node:worker_threads');
  import(workerData.lib).then(async (m) => {
    const model = m.loadPreset('snake');
    const engine = await m.loadEngine('box2d-wasm');
    const r = m.createRandom(workerData.seed);
    const cs = Array.from({ length: 400 }, () => m.randomChromosome(model.joints.length, r));
    for (const c of cs.slice(0, 50)) m.simulate(engine, model, c); // warm up
    parentPort.postMessage('ready');
    parentPort.once('message', () => {
      const t = performance.now();
      let steps = 0;
      for (const c of cs) steps += m.simulate(engine, model, c).steps;
      parentPort.postMessage({ ms: performance.now() - t, steps });
    });
  });`;

async function ceiling(threads) {
  const lib = new URL('../lib/index.js', import.meta.url).href;
  const ws = Array.from({ length: threads }, (_, seed) => new Worker(CEILING_WORKER, { eval: true, workerData: { lib, seed } }));
  await Promise.all(ws.map((w) => new Promise((r) => w.once('message', r))));
  const t = performance.now();
  const done = Promise.all(ws.map((w) => new Promise((r) => w.once('message', r))));
  for (const w of ws) w.postMessage('go');
  const results = await done;
  const ms = performance.now() - t;
  await Promise.all(ws.map((w) => w.terminate()));
  return results.reduce((n, r) => n + r.steps, 0) / ms;
}

export async function runScaling({ generations = 40 } = {}) {
  const cores = availableParallelism();
  const one = await ceiling(1);
  const two = await ceiling(2);
  console.log(`\nparallel ceiling of this machine (${cores} cores): two threads at once do ${(two / one).toFixed(2)}× the simulation work of one`);
  console.log(`\nworker-pool scaling, ${generations} generations of population 20 (rates exclude generation 0, which starts the workers)`);
  console.log('preset   evaluator      evals/s   vs inline');
  const counts = [...new Set([1, 2, cores])];
  const engine = await loadEngine('box2d-wasm');
  for (const name of ['human', 'snake']) {
    const model = loadPreset(name);
    const config = { seed: 1, generations };
    // Interleaved, three times each, best of three: the machines are noisy.
    const rates = { inline: [], ...Object.fromEntries(counts.map((w) => [`pool ${w}`, []])) };
    for (let round = 0; round < 3; round++) {
      rates.inline.push(steadyRate(await evolve({ model, workers: 1, config })));
      for (const w of counts) {
        // An explicit pool, so that one worker means a pool of one, not inline.
        const evaluator = createPoolEvaluator({ engine, model, simulation: simulationOptions(resolveConfig(config)), workers: w });
        try {
          rates[`pool ${w}`].push(steadyRate(await evolve({ model, engine, evaluator, config })));
        } finally {
          await evaluator.close();
        }
      }
    }
    const inline = Math.max(...rates.inline);
    for (const [k, v] of Object.entries(rates)) {
      const best = Math.max(...v);
      const goal = k === 'pool 1' ? '  (goal: overhead <= 5 %)' : k === 'pool 2' ? '  (goal >= 1.8×)' : '';
      console.log(`${name.padEnd(8)} ${k.padEnd(12)} ${best.toFixed(0).padStart(9)}   ${(best / inline).toFixed(2)}×${goal}`);
    }
  }
  const t = performance.now();
  const run = await evolve({ model: loadPreset('mudfish'), config: { seed: 1, generations: 547 } });
  console.log(`\nfull mudfish run, 547 generations × 20 on ${cores} workers: ${((performance.now() - t) / 1000).toFixed(1)} s `
    + `(goal < 20 s; ${run.reports.reduce((n, g) => n + g.evaluations, 0)} evaluations)`);
}
