#!/usr/bin/env node
// npm run bench:selection: how much each selection scheme prefers the best,
// on the populations real runs end with. After the goal, the report's
// fitness gives scores that differ in the fifth digit (99,990 against
// 99,997), with a fallen individual thousands below; roulette weights are
// shifted by the worst score, so the best gets barely more than an average
// share: the search stalls. For each final population this prints the
// expected offspring of the best individual per population's worth of picks
// (1 = no preference) under roulette, rank and tournament selection.
import { parseArgs } from 'node:util';
import { evolveGenerations, loadPreset, loadEngine, rouletteWeights, rankWeights, TOURNAMENT_SIZE } from '../lib/index.js';

const { values } = parseArgs({ options: {
  presets: { type: 'string', default: 'human,spider,snake,mudfish' },
  seeds: { type: 'string', default: '1,2,3' },
  generations: { type: 'string', default: '300' },
  fitness: { type: 'string', default: 'report' },
} });
const engine = await loadEngine('box2d-wasm');

/** P(the best of n is a tournament's winner) = 1 − (1 − 1/n)^k, ties aside. */
const tournamentBest = (n, k) => 1 - (1 - 1 / n) ** k;

console.log(`expected offspring of the best individual per ${'n'} picks, in each run's final population (${values.fitness} fitness, ${values.generations} generations)`);
console.log('creature  seed  goal  scores (best, median, worst)              roulette   rank   tournament');
for (const preset of values.presets.split(',')) {
  for (const seed of values.seeds.split(',').map(Number)) {
    let last;
    for await (const step of evolveGenerations({ model: loadPreset(preset), engine, workers: 1, config: { seed, generations: Number(values.generations), fitness: values.fitness } })) last = step;
    const scores = last.state.population.map((i) => i.score);
    const n = scores.length;
    const best = scores.indexOf(Math.max(...scores));
    const sorted = [...scores].sort((a, b) => b - a);
    const spread = `${sorted[0].toFixed(1)}, ${sorted[Math.floor(n / 2)].toFixed(1)}, ${sorted[n - 1].toFixed(1)}`;
    console.log(`${preset.padEnd(9)} ${String(seed).padStart(4)}  ${last.elite.goalReached ? 'yes ' : 'no  '}  ${spread.padEnd(40)}  ${(rouletteWeights(scores)[best] * n).toFixed(2).padStart(8)}  ${(rankWeights(scores)[best] * n).toFixed(2).padStart(5)}  ${(tournamentBest(n, TOURNAMENT_SIZE) * n).toFixed(2).padStart(10)}`);
  }
}
