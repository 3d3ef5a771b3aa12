// The two engines side by side, in one run: physics steps/s and
// evaluations/s on each preset as a ratio planck / box2d-wasm; one full
// evolution on each (human, seed 1) with the generation it first reached
// the goal; and how each preset's box2d-wasm elite scores when replayed on
// planck (it differs: see docs/adapters.md).
import { listPresets, loadPreset, loadEngine, simulate, randomChromosome, createRandom, evolve, createEliteDocument, replayElite } from '../lib/internals.js';

export async function runAdapterBench({ individuals = 30, rounds = 3 } = {}) {
  const engines = { 'box2d-wasm': await loadEngine('box2d-wasm'), planck: await loadEngine('planck') };
  console.log(`\nengines: box2d-wasm ${engines['box2d-wasm'].version} vs planck ${engines.planck.version}; ${individuals} random individuals per preset, best of ${rounds} interleaved rounds`);
  console.log('preset   engine        evals/s   steps/s   planck / box2d-wasm');
  for (const name of listPresets()) {
    const model = loadPreset(name);
    const r = createRandom(77);
    const cs = Array.from({ length: individuals }, () => randomChromosome(model.joints.length, r));
    const best = {};
    for (let round = 0; round < rounds; round++) {
      for (const [k, engine] of Object.entries(engines)) {
        const t = performance.now();
        let steps = 0;
        for (const c of cs) steps += simulate(engine, model, c).steps;
        const s = (performance.now() - t) / 1000;
        if (!best[k] || s < best[k].s) best[k] = { s, steps };
      }
    }
    for (const [k, { s, steps }] of Object.entries(best)) {
      const ratio = k === 'planck' ? `${((steps / s) / (best['box2d-wasm'].steps / best['box2d-wasm'].s)).toFixed(2)}× (steps/s)` : '';
      console.log(`${name.padEnd(8)} ${k.padEnd(12)} ${(individuals / s).toFixed(0).padStart(8)} ${(steps / s).toFixed(0).padStart(9)}   ${ratio}`);
    }
  }

  console.log('\nfull evolution, human preset, seed 1, 300 generations × 20 (inline):');
  for (const [k, engine] of Object.entries(engines)) {
    const t = performance.now();
    const run = await evolve({ model: loadPreset('human'), engine, workers: 1, config: { seed: 1, generations: 300, stopAtGoal: true } });
    console.log(`  ${k.padEnd(12)} goal first reached in generation ${run.firstGoalGeneration ?? '— (not within 300)'}, elite ${run.elite.fitness.total.toFixed(1)}, ${((performance.now() - t) / 1000).toFixed(1)} s`);
  }

  console.log('\neach preset\'s box2d-wasm elite (seed 1, first to reach the goal) replayed on planck:');
  console.log('preset   box2d-wasm fitness   planck fitness   planck: goal / head contact / steps');
  for (const name of listPresets()) {
    const model = loadPreset(name);
    const engine = engines['box2d-wasm'];
    const run = await evolve({ model, engine, workers: 1, config: { seed: 1, generations: 300, stopAtGoal: true } });
    const doc = createEliteDocument({ model, elite: run.elite, config: run.config, engine });
    const other = replayElite(doc, engines.planck);
    const o = other.result;
    console.log(`${name.padEnd(8)} ${doc.fitness.total.toFixed(1).padStart(18)} ${o.fitness.total.toFixed(1).padStart(16)}   ${o.goalReached ? 'yes' : 'no'} / ${o.headTouched ? 'yes' : 'no'} / ${o.steps} (box2d-wasm: ${doc.steps})`);
  }
}
