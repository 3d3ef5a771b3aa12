import { describe, it, expect } from 'vitest';
import { createGeneticAlgorithm } from '../lib/genetic-algorithm.js';
import { createRandom } from '../lib/random.js';
import { validateChromosome } from '../lib/chromosome.js';

const ga = (o = {}) => createGeneticAlgorithm({
  jointCount: 3, populationSize: 20, mutationRate: 0.35, elites: 1, crossoverRate: 1, random: createRandom(1), ...o,
});
// A stand-in fitness with a known optimum: the sum of the genes.
const score = (c) => c.reduce((a, b) => a + b, 0);

describe('genetic algorithm (ask/tell)', () => {
  it('asks for a whole random population first, then for population − elites children', () => {
    const g = ga();
    const first = g.ask();
    expect(first).toHaveLength(20);
    first.forEach((c) => validateChromosome(c, 3));
    g.tell(first.map(score));
    const second = g.ask();
    expect(second).toHaveLength(19);
    second.forEach((c) => validateChromosome(c, 3));
  });

  it('carries the best individual of the whole run over unchanged', () => {
    const g = ga();
    let bestSoFar = -Infinity;
    for (let gen = 0; gen < 30; gen++) {
      const cs = g.ask();
      const { elite } = g.tell(cs.map(score));
      bestSoFar = Math.max(bestSoFar, ...cs.map(score));
      expect(elite.fitness).toBe(bestSoFar);
      expect(score(elite.chromosome)).toBe(elite.fitness);
    }
  });

  it('improves a simple fitness over generations', () => {
    const g = ga();
    let first;
    let last;
    for (let gen = 0; gen < 40; gen++) {
      const cs = g.ask();
      const fs = cs.map(score);
      const mean = fs.reduce((a, b) => a + b) / fs.length;
      if (gen === 0) first = mean;
      last = mean;
      g.tell(fs);
    }
    expect(last).toBeGreaterThan(first);
  });

  it('is reproducible: the same seed asks for the same chromosomes', () => {
    const run = () => {
      const g = ga({ random: createRandom(77) });
      const out = [];
      for (let gen = 0; gen < 5; gen++) { const cs = g.ask(); out.push(cs); g.tell(cs.map(score)); }
      return out;
    };
    expect(run()).toEqual(run());
  });

  it('keeps several elites when asked to', () => {
    const g = ga({ elites: 3 });
    const cs = g.ask();
    g.tell(cs.map(score));
    expect(g.elites.map((e) => e.fitness)).toEqual(cs.map(score).sort((a, b) => b - a).slice(0, 3));
    expect(g.ask()).toHaveLength(17);
  });

  it('refuses misuse: tell without ask, ask twice, wrong number of fitnesses, elites ≥ population', () => {
    const g = ga();
    expect(() => g.tell([1])).toThrow(/without ask/);
    g.ask();
    expect(() => g.ask()).toThrow(/twice/);
    expect(() => g.tell([1, 2])).toThrow(/expected 20 fitnesses/);
    expect(() => ga({ elites: 20 })).toThrow(/smaller than population/);
  });
});
