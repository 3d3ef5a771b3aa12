#!/usr/bin/env node
// npm run bench:selection: how much each selection scheme prefers the best,
// on the populations real runs end with. After the goal, the report's
// fitness gives scores that differ in the fifth digit (99,990 against
// 99,997), with a fallen individual thousands below; roulette weights are
// shifted by the worst score, so among the individuals at the goal the best
// is picked no more often than the worst: the search cannot tell a quicker
// finish from a slower one. For each final population this prints the
// expected offspring of the best individual per population's worth of picks
// (1 = no preference), and how much more often the best individual at the
// goal is picked than the worst one at the goal, under roulette, rank and
// tournament selection.
import { parseArgs } from 'node:util';
import { evolveGenerations, loadPreset, loadEngine, rouletteWeights, rankWeights, TOURNAMENT_SIZE } from '../lib/internals.js';

const { values } = parseArgs({ options: {
  presets: { type: 'string', default: 'human,spider,snake,mudfish' },
  seeds: { type: 'string', default: '1,2,3' },
  generations: { type: 'string', default: '300' },
  fitness: { type: 'string', default: 'report' },
} });
const engine = await loadEngine('box2d-wasm');

console.log(`each run's final population (${values.fitness} fitness, ${values.generations} generations):`);
console.log('  offspring of the best per n picks (1 = no preference), and at the goal: picks of the best over picks of the worst (1 = cannot tell them apart)');
console.log('creature  seed  at goal  best score, worst at goal      roulette        rank          tournament');
for (const preset of values.presets.split(',')) {
  for (const seed of values.seeds.split(',').map(Number)) {
    let last;
    for await (const step of evolveGenerations({ model: loadPreset(preset), engine, workers: 1, config: { seed, generations: Number(values.generations), fitness: values.fitness } })) last = step;
    const population = last.state.population;
    const scores = population.map((i) => i.score);
    const n = scores.length;
    const best = scores.indexOf(Math.max(...scores));
    const atGoal = population.map((ind, i) => (ind.details?.goalReached ? i : -1)).filter((i) => i >= 0);
    const worstAtGoal = atGoal.length ? atGoal.reduce((w, i) => (scores[i] < scores[w] ? i : w)) : -1;
    const roulette = rouletteWeights(scores);
    const rank = rankWeights(scores);
    // a tournament winner: P(the best of the k drawn is i) over the order
    const order = [...scores.keys()].sort((a, b) => scores[a] - scores[b]);
    const tour = new Array(n);
    order.forEach((i, r) => { tour[i] = ((r + 1) / n) ** TOURNAMENT_SIZE - (r / n) ** TOURNAMENT_SIZE; });
    const cell = (w) => `${(w[best] * n).toFixed(2).padStart(5)}  ${worstAtGoal >= 0 && worstAtGoal !== best ? `${(w[best] / w[worstAtGoal]).toFixed(4).padStart(7)}` : '      —'}`;
    console.log(`${preset.padEnd(9)} ${String(seed).padStart(4)}  ${String(atGoal.length).padStart(7)}  ${scores[best].toFixed(1)}, ${worstAtGoal >= 0 ? scores[worstAtGoal].toFixed(1) : '—'}`.padEnd(52)
      + `${cell(roulette)}   ${cell(rank)}   ${cell(tour)}`);
  }
}
