// The machine's parallel ceiling: the simulation loop on one thread alone
// versus on k threads at once, each doing the same amount of work, with no
// pool, no generations and no messages in between. No evaluator can beat
// that ratio: it is what the cores (and their shared caches, memory bus and
// hypervisor) give. Measured per creature, since bigger creatures load the
// memory system more.
import { Worker } from 'node:worker_threads';

const WORKER = `
  const { parentPort, workerData } = require('node:worker_threads');
  import(workerData.lib).then(async (m) => {
    const model = m.loadPreset(workerData.preset);
    const engine = await m.loadEngine('box2d-wasm');
    // the same individuals on every thread: equal work, so none waits for another
    const r = m.createRandom(workerData.seed);
    const cs = Array.from({ length: workerData.evaluations }, () => m.randomChromosome(model.joints.length, r));
    for (const c of cs.slice(0, 30)) m.simulate(engine, model, c); // warm the JIT up
    parentPort.postMessage('ready');
    parentPort.on('message', () => {
      const t = performance.now();
      let steps = 0;
      for (const c of cs) steps += m.simulate(engine, model, c).steps;
      parentPort.postMessage({ ms: performance.now() - t, steps });
    });
  });`;

/**
 * Threads that stay up between measurements, so that each round measures
 * only simulation.
 * @param {string} preset
 * @param {number} threads
 * @param {number} [evaluations]  per thread and round
 */
export async function startCeiling(preset, threads, evaluations = 200) {
  const lib = new URL('../lib/index.js', import.meta.url).href;
  const ws = Array.from({ length: threads }, () => new Worker(WORKER, { eval: true, workerData: { lib, preset, seed: 1, evaluations } }));
  await Promise.all(ws.map((w) => new Promise((r) => w.once('message', r))));
  return {
    /** steps/s of all threads together, running at once */
    async measure() {
      const t = performance.now();
      const done = Promise.all(ws.map((w) => new Promise((r) => w.once('message', r))));
      for (const w of ws) w.postMessage('go');
      const results = await done;
      return results.reduce((n, r) => n + r.steps, 0) / (performance.now() - t);
    },
    close: () => Promise.all(ws.map((w) => w.terminate())),
  };
}

// `node bench/ceiling.js`: the ceiling for 2, 4 and 8 threads where the
// machine has the cores, on two creatures, median of five rounds.
if (import.meta.url === `file://${process.argv[1]}`) {
  const { availableParallelism } = await import('node:os');
  const cores = availableParallelism();
  const ks = [2, 4, 8].filter((k) => k <= Math.max(2, cores));
  console.log(`parallel ceiling, ${cores} cores: k threads of bare simulation at once vs one alone, median of 5 rounds`);
  for (const preset of ['human', 'snake']) {
    const one = await startCeiling(preset, 1);
    const many = await Promise.all(ks.map((k) => startCeiling(preset, k)));
    const ratios = ks.map(() => []);
    for (let round = 0; round < 5; round++) {
      const alone = await one.measure();
      for (let i = 0; i < ks.length; i++) ratios[i].push((await many[i].measure()) / alone);
    }
    await one.close();
    await Promise.all(many.map((m) => m.close()));
    const median = (xs) => [...xs].sort((a, b) => a - b)[2];
    console.log(`  ${preset.padEnd(6)} ${ks.map((k, i) => `${k} threads ${median(ratios[i]).toFixed(2)}×`).join('   ')}`);
  }
}
