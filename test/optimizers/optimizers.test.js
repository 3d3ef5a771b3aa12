// The registry on its own, blind to the problem (as evosax's and pycma's
// strategies are): every entry builds from a plain gene table, a population
// size, a random source and, for an archive, a descriptor function; and it
// declares what a run's limits and files need to know of it, so that nothing
// outside names it. How a run builds each for a creature is
// test/run/optimizer.test.js.
import { describe, it, expect } from 'vitest';
import { OPTIMIZERS, OPTIMIZER_NAMES, optimizerOfState } from '../../lib/optimizers/index.js';
import { validateGenes } from '../../lib/genome/chromosome.js';
import { createRandom } from '../../lib/support/random.js';
import { symmetricEigen } from '../../lib/node/engines/eigen.js';

const gene = (name, kind, min, max) => ({ name, min, max, kind, unit: '', description: '' });
// no creature's genes: three made-up ones of each kind
const GENES = [gene('a', 'real', -2, 2), gene('b', 'integer', 0, 9), gene('c', 'boolean', 0, 1), gene('d', 'real', 0, 100)];
const SETTINGS = {
  ga: { populationSize: 12, elites: 1 },
  cmaes: {},
  'map-elites': { descriptor: { names: ['first', 'last'], ranges: [[-2, 2], [0, 100]], bins: [4, 4] }, initialEvaluations: 12 },
};
const build = (name, seed = 1) => OPTIMIZERS[name].create({
  genes: GENES, random: createRandom(seed), settings: SETTINGS[name], populationSize: 12, eigen: symmetricEigen,
  describe: (c) => [c[0], c[3]], qdOffset: -10,
});
const score = (c) => -((c[0] - 1) ** 2) - ((c[3] - 30) / 50) ** 2 - (c[1] - 4) ** 2 / 20;

describe.each(OPTIMIZER_NAMES)('optimizer %s, blind to the problem', (name) => {
  const entry = OPTIMIZERS[name];

  it('declares its settings, its state and its sizes as data and functions of them', () => {
    expect(entry.name).toBe(name);
    expect(typeof entry.label).toBe('string');
    expect(entry.settingsKey === null ? entry.topLevelSettings : entry.resolveSettings).toBeTruthy();
    expect(typeof entry.archive).toBe('boolean');
    const largest = entry.largestPopulation(SETTINGS[name], GENES.length, 12);
    expect(largest.size).toBeGreaterThanOrEqual(2);
    const held = entry.stateSize({ settings: SETTINGS[name], genes: GENES.length, largest: largest.size, evaluations: 1000 });
    expect(held.numbers + held.individuals).toBeGreaterThan(0);
    if (entry.archive) expect(held.cells).toBe(16);
  });

  it('asks for valid values of any gene table, and its saved state names it and counts what it was told', () => {
    const opt = build(name);
    let told = 0;
    for (let g = 0; g < 4; g++) {
      const cs = opt.ask();
      for (const c of cs) validateGenes(c, GENES);
      opt.tell(cs.map(score), cs.map((c) => ({ fitness: { total: score(c) } })));
      told += cs.length;
    }
    const state = JSON.parse(JSON.stringify(opt.getState()));
    expect(optimizerOfState(state)).toBe(name);
    expect(entry.evaluationsOf(state, SETTINGS[name])).toBe(told);
    expect(opt.evaluations).toBe(told);
    expect(build(name, 5).ask()).toEqual(build(name, 5).ask());
  });
});

describe('the registry', () => {
  it("takes a state that names no optimizer for the GA's (the report's format, before there were others)", () => {
    expect(OPTIMIZER_NAMES.filter((n) => OPTIMIZERS[n].stateTag === null)).toEqual(['ga']);
    expect(optimizerOfState({})).toBe('ga');
    expect(optimizerOfState({ optimizer: 'cmaes' })).toBe('cmaes');
  });

  it('grows only CMA-ES past its first population, and bounds only its genes', () => {
    expect(OPTIMIZERS.cmaes.largestPopulation({ populationSize: 10, restarts: 2, populationGrowth: 2 }, 21, 20))
      .toEqual({ size: 40, path: 'cmaes.populationSize', grown: "CMA-ES's largest population, 10 × 2^2 after its restarts" });
    expect(OPTIMIZERS.ga.largestPopulation({}, 21, 20)).toEqual({ size: 20, path: 'populationSize' });
    expect(OPTIMIZER_NAMES.filter((n) => OPTIMIZERS[n].maxGenes)).toEqual(['cmaes']);
  });

  it("grows CMA-ES's population only as far as the run can reach: each earlier λ costs a generation at least", () => {
    const s = { populationSize: 20, restarts: 9, populationGrowth: 2 };
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20).size).toBe(10_240);
    // 20 + 40 + … + 2,560 = 5,100 < 6,000 evaluations: the 5,120 generation can start; 10,240 needs 10,220 spent first
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20, { evaluations: 6000 }))
      .toEqual({ size: 5120, path: 'evaluations', grown: "CMA-ES's largest population within 6000 evaluations, 20 × 2^8 after 8 of its 9 restarts" });
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20, { evaluations: 5100 }).size).toBe(2560);
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20, { evaluations: 5101 }).size).toBe(5120);
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20, { evaluations: 1e9 }).size).toBe(10_240);
    // three generations: two restarts at most
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20, { generations: 3 }))
      .toEqual({ size: 80, path: 'generations', grown: "CMA-ES's largest population within 3 generations, 20 × 2^2 after 2 of its 9 restarts" });
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20, { generations: 1 }).size).toBe(20);
    expect(OPTIMIZERS.cmaes.largestPopulation(s, 30, 20, { generations: 10 }).size).toBe(10_240);
  });

  it('refuses a GA state whose population is not the size it is asked to continue', () => {
    const opt = build('ga');
    opt.tell(opt.ask().map(score));
    const state = opt.getState();
    expect(() => OPTIMIZERS.ga.create({ genes: GENES, random: createRandom(1), settings: { populationSize: 13 }, state }))
      .toThrow(expect.objectContaining({ path: 'state.population', message: "expected the run's population of 13, found 12" }));
  });
});
