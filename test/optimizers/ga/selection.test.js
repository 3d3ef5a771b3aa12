// Parent selection: roulette (the report's), linear ranking and tournaments.
import { describe, it, expect } from 'vitest';
import { rouletteWeights } from '../../../lib/optimizers/ga/roulette.js';
import { rankWeights, rankSelect, tournamentSelect, RANK_PRESSURE, SELECTIONS } from '../../../lib/optimizers/ga/selection.js';
import { createRandom } from '../../../lib/support/random.js';
import { createGeneticAlgorithm } from '../../../lib/optimizers/ga/genetic-algorithm.js';
import { genesFor } from '../../../lib/controllers/open-loop/genes.js';

// A population after the goal: nineteen near 99,990, one that fell.
const late = [...Array.from({ length: 19 }, (_, i) => 99990 + i * 0.4), -5000];
const bestOf = (s) => s.indexOf(Math.max(...s));

describe('selection', () => {
  it('roulette barely prefers the best once scores differ in the fifth digit: the search stalls', () => {
    const n = late.length;
    expect(rouletteWeights(late)[bestOf(late)] * n).toBeLessThan(1.06);
  });

  it('rank selection gives the best RANK_PRESSURE × an average share, whatever the scale', () => {
    const n = late.length;
    const w = rankWeights(late);
    expect(w.reduce((a, b) => a + b)).toBeCloseTo(1, 12);
    expect(w[bestOf(late)] * n).toBeCloseTo(RANK_PRESSURE, 12);
    expect(w[late.length - 1] * n).toBeCloseTo(2 - RANK_PRESSURE, 12); // the fallen one, ranked last
    // only the order matters
    expect(rankWeights(late.map((s) => s * 1000 - 7))).toEqual(w);
  });

  it('tournaments of 3 pick the best about 1 − (1 − 1/n)³ of the time', () => {
    const r = createRandom(11);
    const picks = tournamentSelect(late, 20000, r);
    const share = picks.filter((i) => i === bestOf(late)).length / picks.length;
    const expected = 1 - (1 - 1 / late.length) ** 3;
    expect(Math.abs(share - expected)).toBeLessThan(4 * Math.sqrt(expected * (1 - expected) / picks.length));
  });

  it('is reproducible from the random source, and picks valid indices', () => {
    for (const select of Object.values(SELECTIONS)) {
      const a = select(late, 50, createRandom(5));
      expect(select(late, 50, createRandom(5))).toEqual(a);
      expect(a.every((i) => Number.isInteger(i) && i >= 0 && i < late.length)).toBe(true);
    }
    expect(rankSelect([3], 4, createRandom(1))).toEqual([0, 0, 0, 0]);
  });

  it('the GA uses the scheme it is given, and refuses an unknown one', () => {
    const run = (selection) => {
      const g = createGeneticAlgorithm({ genes: genesFor(2), populationSize: 10, selection, seed: 4 });
      const first = g.ask();
      g.tell(first.map((c) => c[0]));
      return g.ask();
    };
    expect(run('rank')).not.toEqual(run('roulette'));
    expect(run('tournament')).not.toEqual(run('rank'));
    expect(() => run('random')).toThrow(expect.objectContaining({ path: 'selection', message: expect.stringMatching(/^expected one of "roulette", "rank", "tournament"/) }));
  });
});
