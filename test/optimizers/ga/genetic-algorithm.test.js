import { describe, it, expect } from 'vitest';
import { createGeneticAlgorithm } from '../../../lib/optimizers/ga/genetic-algorithm.js';
import { createRandom } from '../../../lib/support/random.js';
import { validateChromosome, randomChromosome } from '../../../lib/controllers/open-loop/chromosome.js';
import { GA_DEFAULTS } from '../../../lib/optimizers/ga/genetic-algorithm.js';
import { genesFor } from '../../../lib/controllers/open-loop/genes.js';

const ga = (o = {}) => createGeneticAlgorithm({
  genes: genesFor(3), populationSize: 20, mutationRate: 0.35, elites: 1, crossoverRate: 1, random: createRandom(1), ...o,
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
      expect(elite.score).toBe(bestSoFar);
      expect(score(elite.chromosome)).toBe(elite.score);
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
    expect(g.elites.map((e) => e.score)).toEqual(cs.map(score).sort((a, b) => b - a).slice(0, 3));
    expect(g.ask()).toHaveLength(17);
  });

  it('refuses misuse: tell without ask, ask twice, wrong number of fitnesses, elites ≥ population', () => {
    const g = ga();
    expect(() => g.tell([1])).toThrow(/without ask/);
    g.ask();
    expect(() => g.ask()).toThrow(/twice/);
    expect(() => g.tell([1, 2])).toThrow(/expected 20 scores/);
    expect(() => ga({ elites: 20 })).toThrow(/fewer elites than the population/);
  });

  it("defaults every option to the report's GA: population 20, mutation 0.35, one elite, every pair crossed", () => {
    expect(GA_DEFAULTS).toEqual({ populationSize: 20, mutationRate: 0.35, elites: 1, crossoverRate: 1, selection: 'roulette', seed: 1 });
    const g = createGeneticAlgorithm({ genes: genesFor(3) });
    const first = g.ask();
    expect(first).toHaveLength(20);
    g.tell(first.map(score));
    const children = g.ask();
    expect(children).toHaveLength(19);
    // mutation and crossover are on: children are not all copies of parents
    const parents = new Set(first.map((c) => JSON.stringify(c)));
    expect(children.filter((c) => !parents.has(JSON.stringify(c))).length).toBeGreaterThan(15);
    // an option left undefined takes its default
    expect(createGeneticAlgorithm({ genes: genesFor(3), mutationRate: undefined }).ask()).toEqual(createGeneticAlgorithm({ genes: genesFor(3) }).ask());
  });

  it('refuses unknown and bad options, naming them', () => {
    expect(() => createGeneticAlgorithm({ genes: genesFor(3), mutationrate: 0.2 })).toThrow(/unknown option \(known: genes, populationSize/);
    expect(() => createGeneticAlgorithm({ genes: genesFor(3), mutationRate: 2 })).toThrow(expect.objectContaining({ path: 'mutationRate' }));
    expect(() => createGeneticAlgorithm({})).toThrow(expect.objectContaining({ path: 'genes', message: 'required option is missing' }));
    // blind to creatures: a joint count is the public entry's (lib/run/report-ga.js), not the GA's
    expect(() => createGeneticAlgorithm({ jointCount: 3 })).toThrow(/unknown option/);
  });

  it('breeds from the carried elite: after tell(), a dominant elite parents most children', () => {
    // Without mutation or crossover every child is a copy of one parent. The
    // state holds an elite E found earlier, and a last generation that does
    // not contain it. Once the next generation is told, E must be back in
    // the breeding population: scoring far above everyone, it parents most
    // of the children after that.
    const random = createRandom(3);
    const E = randomChromosome(3, random);
    const others = Array.from({ length: 10 }, () => ({ chromosome: randomChromosome(3, random), score: 0, generation: 1 }));
    const g = createGeneticAlgorithm({
      genes: genesFor(3), populationSize: 10, mutationRate: 0, crossoverRate: 0, random,
      state: { generation: 2, population: others, best: [{ chromosome: E, score: 1000, generation: 0 }], random: random.getState() },
    });
    const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
    const first = g.ask();
    expect(first.some((c) => same(c, E))).toBe(false); // bred from `others` only
    g.tell(first.map(() => 0));
    const children = g.ask();
    expect(children.filter((c) => same(c, E)).length).toBeGreaterThan(children.length * 0.7);
  });

  it('crosses parents: with crossover and no mutation, children mix two parents gene by gene', () => {
    const g = ga({ populationSize: 10, mutationRate: 0, crossoverRate: 1 });
    const first = g.ask();
    g.tell(first.map(score));
    const children = g.ask();
    const parents = first.map((c) => JSON.stringify(c));
    const mixed = children.filter((c) => !parents.includes(JSON.stringify(c)));
    expect(mixed.length).toBeGreaterThan(children.length / 2);
    // each gene of a child still comes from the parent generation at its position
    for (const c of children) c.forEach((v, i) => expect(first.some((p) => p[i] === v)).toBe(true));
  });
});
