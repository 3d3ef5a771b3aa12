// Parallel evaluation: evaluations/s of real evolutions (population 20) on
// the inline evaluator and on the worker pool with 1, 2, 4 and 8 workers
// (those the machine has cores for), each as a ratio against inline
// measured in the same round, and against the machine's parallel ceiling
// (ceiling.js) measured in the same round too. Rounds are interleaved and
// the ratios are medians over rounds: the machines this runs on are noisy,
// and a ratio within one round compares like with like. Generation 0 is left
// out of the rates: it includes the workers' start-up, which bench/startup.js
// measures end to end.
import { availableParallelism } from 'node:os';
import { evolve, loadPreset, loadEngine, createPoolEvaluator, resolveConfig } from '../lib/index.js';
import { simulationOptions } from '../lib/run/config.js';
import { startCeiling } from './ceiling.js';

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const steadyRate = (run) => {
  const gs = run.reports.slice(1);
  return gs.reduce((n, g) => n + g.evaluations, 0) / gs.reduce((s, g) => s + g.seconds, 0);
};

/**
 * @param {{ generations?: number, rounds?: number, presets?: string[] }} [options]
 * @returns {Promise<Record<string, { ceiling: Record<number, number>, vsInline: Record<number, number>, ofCeiling: Record<number, number> }>>}
 */
export async function runScaling({ generations = 40, rounds = 5, presets = ['human', 'snake'] } = {}) {
  const cores = availableParallelism();
  const counts = [1, 2, 4, 8].filter((w) => w <= Math.max(cores, 2));
  const skipped = [1, 2, 4, 8].filter((w) => !counts.includes(w));
  const engine = await loadEngine('box2d-wasm');
  const summary = {};
  console.log(`\nworker-pool scaling, ${generations} generations of population 20, ${cores} cores, median of ${rounds} interleaved rounds`);
  console.log('(rates exclude generation 0, which starts the workers; ceiling: k threads of bare simulation at once vs one alone)');
  if (skipped.length) console.log(`(pools of ${skipped.join(' and ')} not run: this machine has ${cores} cores, and more workers than cores add no speed)`);
  console.log('preset   evaluator    evals/s   vs inline   ceiling   of ceiling');
  for (const name of presets) {
    const model = loadPreset(name);
    const config = { seed: 1, generations };
    const simulation = simulationOptions(resolveConfig(config));
    const ceilingThreads = counts.filter((w) => w > 1);
    const one = await startCeiling(name, 1);
    const many = Object.fromEntries(await Promise.all(ceilingThreads.map(async (k) => [k, await startCeiling(name, k)])));
    const rate = { inline: [], ...Object.fromEntries(counts.map((w) => [w, []])) };
    const vsInline = Object.fromEntries(counts.map((w) => [w, []]));
    const ceiling = Object.fromEntries(ceilingThreads.map((k) => [k, []]));
    const ofCeiling = Object.fromEntries(ceilingThreads.map((k) => [k, []]));
    try {
      for (let round = 0; round < rounds; round++) {
        const alone = await one.measure();
        const c = {};
        for (const k of ceilingThreads) c[k] = (await many[k].measure()) / alone;
        const inline = steadyRate(await evolve({ model, workers: 1, config }));
        rate.inline.push(inline);
        for (const w of counts) {
          // An explicit pool, so that one worker means a pool of one, not inline.
          const evaluator = createPoolEvaluator({ engine, model, simulation, workers: w });
          let r;
          try {
            r = steadyRate(await evolve({ model, engine, evaluator, config }));
          } finally {
            await evaluator.close();
          }
          rate[w].push(r);
          vsInline[w].push(r / inline);
          if (w > 1) { ceiling[w].push(c[w]); ofCeiling[w].push(r / inline / c[w]); }
        }
      }
    } finally {
      await one.close();
      await Promise.all(Object.values(many).map((m) => m.close()));
    }
    console.log(`${name.padEnd(8)} inline     ${median(rate.inline).toFixed(0).padStart(9)}       1.00×`);
    for (const w of counts) {
      const goal = w === 1 ? '  (goal: overhead <= 3 %)' : w === 2 ? '  (goal >= 0.95 of the ceiling)' : '';
      const tail = w > 1 ? `   ${median(ceiling[w]).toFixed(2).padStart(5)}×   ${median(ofCeiling[w]).toFixed(2).padStart(8)}` : ' '.repeat(22);
      console.log(`${name.padEnd(8)} pool ${String(w).padEnd(5)} ${median(rate[w]).toFixed(0).padStart(9)}      ${median(vsInline[w]).toFixed(2).padStart(5)}×${tail}${goal}`);
    }
    summary[name] = {
      ceiling: Object.fromEntries(ceilingThreads.map((k) => [k, median(ceiling[k])])),
      vsInline: Object.fromEntries(counts.map((w) => [w, median(vsInline[w])])),
      ofCeiling: Object.fromEntries(ceilingThreads.map((k) => [k, median(ofCeiling[k])])),
    };
  }
  return summary;
}

if (import.meta.url === `file://${process.argv[1]}`) await runScaling();
