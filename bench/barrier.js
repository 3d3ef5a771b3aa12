// What the generation barrier allows on machines bigger than this one. The
// GA needs every fitness of a generation before it breeds the next, and an
// evaluation cannot be split, so W workers finish a generation no sooner
// than its longest evaluation, however many there are. This records the
// evaluation lengths (steps, plus the world's set-up) of real runs, then
// replays each generation on W workers taking individuals one at a time, as
// the pool does, with no overhead and no sharing of cores: the best speed-up
// the barrier allows, on a machine with W free cores.
import { evolve, loadPreset, loadEngine, resolveConfig } from '../lib/index.js';
import { simulationOptions } from '../lib/run/config.js';
import { simulate } from '../lib/simulation/simulate.js';

/**
 * A world's set-up and tear-down, in steps' worth of time: one-step
 * evaluations against 201-step ones of the same creature, held still so
 * that it runs all its steps.
 */
function setupSteps(engine, model) {
  const still = Array.from({ length: model.joints.length }, () => [1, -1, 2, 0, 10, 5, 0]).flat();
  const timeOf = (maxSteps) => {
    const o = { ...simulationOptions(resolveConfig({})), maxSteps };
    let best = Infinity;
    for (let round = 0; round < 5; round++) { // the least of five: the JIT warm, the machine's noise aside
      const t = performance.now();
      for (let i = 0; i < 50; i++) simulate(engine, model, still, o);
      best = Math.min(best, (performance.now() - t) / 50);
    }
    return best;
  };
  timeOf(201); // the JIT warm first
  const one = timeOf(1);
  const step = (timeOf(201) - one) / 200;
  return Math.max(0, Math.round(one / step - 1));
}

function makespan(costs, W, order = costs.map((_, i) => i)) {
  const free = new Array(W).fill(0);
  for (const i of order) {
    const c = costs[i];
    let k = 0;
    for (let j = 1; j < W; j++) if (free[j] < free[k]) k = j;
    free[k] += c;
  }
  return Math.max(...free);
}

/**
 * @param {{ presets?: string[], populations?: number[], generations?: number, workers?: number[] }} [options]
 */
export async function runBarrierBench({ presets = ['human', 'snake'], populations = [20, 100], generations = 60, workers = [2, 4, 8, 16, 32, 64] } = {}) {
  const engine = await loadEngine('box2d-wasm');
  const ordering = [];
  console.log(`\nthe generation barrier: best speed-up of W workers on W free cores, replaying the evaluation lengths of real runs (seed 1, ${generations} generations)`);
  console.log(`preset   population  ${workers.map((w) => `${w} workers`.padStart(11)).join('')}   longest / generation`);
  for (const P of populations) {
    for (const name of presets) {
      const model = loadPreset(name);
      const setup = setupSteps(engine, model);
      const config = { seed: 1, generations, populationSize: P };
      const sim = simulationOptions(resolveConfig(config));
      const gens = [];
      const predicted = [];
      let previous = [];
      const evaluator = {
        async evaluate(cs) {
          const rs = cs.map((c) => simulate(engine, model, c, sim));
          gens.push(rs.map((r) => r.steps + setup));
          predicted.push(cs.map((c) => parentsLength(c, previous)));
          previous = cs.map((c, i) => ({ c, cost: rs[i].steps + setup }));
          return rs;
        },
        async close() {},
      };
      await evolve({ model, engine, evaluator, config });
      const later = gens.slice(1);
      const total = later.reduce((n, g) => n + g.reduce((a, b) => a + b, 0), 0);
      const cells = workers.filter((w) => w <= P).map((W) => `${(total / later.reduce((n, g) => n + makespan(g, W), 0)).toFixed(1)}×`.padStart(11));
      const share = later.reduce((n, g) => n + Math.max(...g) / g.reduce((a, b) => a + b, 0), 0) / later.length;
      console.log(`${name.padEnd(8)} ${String(P).padStart(10)}  ${cells.join('').padEnd(11 * workers.length)}   ${(share * 100).toFixed(0).padStart(5)} %   (set-up = ${setup} steps)`);
      if (P === populations[0]) ordering.push({ name, later, predicted: predicted.slice(1) });
    }
  }
  console.log('(a worker beyond the population has no individual to take; beyond the point where the longest evaluation takes as long as the rest shared out, more add little)');

  // Longest first, by the parents' lengths? A child's parents are the two
  // individuals of the previous generation it shares the most exact genes
  // with (crossover copies genes, mutation redraws some).
  console.log(`\nordering a generation longest-first on 2 workers, population ${populations[0]}: speed-up over taking individuals in order`);
  for (const { name, later, predicted } of ordering) {
    let inOrder = 0;
    let byParents = 0;
    let byTruth = 0;
    const xs = [];
    const ys = [];
    later.forEach((g, k) => {
      const p = predicted[k];
      const idx = g.map((_, i) => i);
      inOrder += makespan(g, 2);
      byParents += makespan(g, 2, [...idx].sort((a, b) => p[b] - p[a]));
      byTruth += makespan(g, 2, [...idx].sort((a, b) => g[b] - g[a]));
      g.forEach((c, i) => { xs.push(p[i]); ys.push(c); });
    });
    console.log(`  ${name.padEnd(8)} by the parents' lengths ${(inOrder / byParents).toFixed(3)}×, by the true lengths (unknowable) ${(inOrder / byTruth).toFixed(3)}×; correlation of a child's length with its parents' ${correlation(xs, ys).toFixed(2)}`);
  }
}

/** The longer evaluation length of the two previous individuals `c` shares the most exact genes with. */
function parentsLength(c, previous) {
  if (!previous.length) return 0;
  const scored = previous.map((p) => {
    let same = 0;
    for (let g = 0; g < c.length; g++) if (c[g] === p.c[g]) same += 1;
    return { same, cost: p.cost };
  }).sort((a, b) => b.same - a.same);
  return Math.max(scored[0].cost, scored[1]?.cost ?? 0);
}

function correlation(xs, ys) {
  const mean = (a) => a.reduce((n, v) => n + v, 0) / a.length;
  const mx = mean(xs);
  const my = mean(ys);
  let sxy = 0;
  let sxx = 0;
  let syy = 0;
  for (let i = 0; i < xs.length; i++) { sxy += (xs[i] - mx) * (ys[i] - my); sxx += (xs[i] - mx) ** 2; syy += (ys[i] - my) ** 2; }
  return sxy / Math.sqrt(sxx * syy);
}

if (import.meta.url === `file://${process.argv[1]}`) await runBarrierBench();
