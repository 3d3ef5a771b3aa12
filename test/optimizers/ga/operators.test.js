import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { mutateUniform } from '../../../lib/optimizers/ga/mutation.js';
import { twoPointCrossover } from '../../../lib/optimizers/ga/crossover.js';
import { rouletteWeights, rouletteSelect } from '../../../lib/optimizers/ga/roulette.js';
import { randomChromosome, validateChromosome } from '../../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../../lib/support/random.js';
import { genesFor } from '../../../lib/controllers/open-loop/genes.js';

const seedArb = fc.integer({ min: 0, max: 0xffffffff });

describe('mutateUniform', () => {
  it('keeps every gene in range, for any chromosome, rate and seed', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 12 }), fc.double({ min: 0, max: 1, noNaN: true }), seedArb, (joints, rate, seed) => {
      const r = createRandom(seed);
      const child = mutateUniform(randomChromosome(joints, r), rate, r, genesFor(joints));
      validateChromosome(child, joints);
    }));
  });

  it('changes nothing at rate 0 and does not modify its parent', () => {
    const r = createRandom(1);
    const p = randomChromosome(4, r);
    const before = p.slice();
    expect(mutateUniform(p, 0, r, genesFor(4))).toEqual(p);
    mutateUniform(p, 1, r, genesFor(4));
    expect(p).toEqual(before);
  });

  it('resamples about rate × genes of them', () => {
    const r = createRandom(2);
    const p = randomChromosome(100, r);
    const c = mutateUniform(p, 0.35, r, genesFor(100));
    const changed = c.filter((v, i) => v !== p[i]).length;
    // Integer and boolean genes can be resampled to the same value, so fewer
    // than 35% appear changed; 700 genes × 0.35 = 245 resampled.
    expect(changed).toBeGreaterThan(150);
    expect(changed).toBeLessThan(260);
  });
});

describe('twoPointCrossover', () => {
  it('gives children whose every gene comes from one parent at the same position, in complementary pairs', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 10 }), seedArb, (joints, seed) => {
      const r = createRandom(seed);
      const a = randomChromosome(joints, r), b = randomChromosome(joints, r);
      const [c1, c2] = twoPointCrossover(a, b, r);
      expect(c1.length).toBe(a.length);
      for (let i = 0; i < a.length; i++) {
        expect([a[i], b[i]]).toContain(c1[i]);
        // where child one took parent one's gene, child two took parent two's
        expect(c1[i] === a[i] ? c2[i] === b[i] : c2[i] === a[i]).toBe(true);
      }
    }));
  });

  it('swaps one contiguous segment', () => {
    const r = createRandom(11);
    const a = new Array(50).fill(0), b = new Array(50).fill(1);
    for (let k = 0; k < 50; k++) {
      const [c1] = twoPointCrossover(a, b, r);
      const s = c1.join('');
      expect(s).toMatch(/^0*1*0*$/);
    }
  });

  it('refuses parents of different lengths', () => {
    expect(() => twoPointCrossover([1, 2], [1], createRandom(1))).toThrow(/differ in length/);
  });
});

describe('roulette selection', () => {
  it('weights by how much better than the worst each is, with a 1% floor for the worst', () => {
    const w = rouletteWeights([-5000, 0, 5000]);
    // shifted: 0, 5000, 10000, plus a floor of 100 each
    expect(w[0]).toBeCloseTo(100 / 15300, 12);
    expect(w[1]).toBeCloseTo(5100 / 15300, 12);
    expect(w[2]).toBeCloseTo(10100 / 15300, 12);
  });

  it('is uniform when every fitness is equal', () => {
    expect(rouletteWeights([3, 3, 3, 3])).toEqual([0.25, 0.25, 0.25, 0.25]);
  });

  it('picks each individual in proportion to its weight (fixed seed, 3-sigma tolerance)', () => {
    const fitness = [-5000, 1000, 20000, 60000, 99000];
    const w = rouletteWeights(fitness);
    const n = 200000;
    const counts = new Array(fitness.length).fill(0);
    for (const i of rouletteSelect(fitness, n, createRandom(123))) counts[i] += 1;
    counts.forEach((c, i) => {
      const sigma = Math.sqrt(n * w[i] * (1 - w[i]));
      expect(Math.abs(c - n * w[i])).toBeLessThan(3 * sigma + 1);
    });
    // the fittest is chosen most, the worst least but not never
    expect(counts[4]).toBe(Math.max(...counts));
    expect(counts[0]).toBeGreaterThan(0);
  });

  it('rejects non-finite fitness and empty populations', () => {
    expect(() => rouletteWeights([1, NaN])).toThrow(/not finite/);
    expect(() => rouletteWeights([])).toThrow(/at least one/);
  });
});
