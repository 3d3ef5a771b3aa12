// A generation's line of champions.jsonl (lib/run/champions.js): its best
// few, best first, failures left out, with its scores' spread; and the bound
// that thins a long run's lines, a function of the generation alone.
import { describe, it, expect } from 'vitest';
import { championsLine, keepsChampions, championStride, championsLineProblem } from '../../lib/run/champions.js';

const result = (total, failed) => ({ fitness: { total }, ...(failed ? { failed } : {}) });

describe('champions lines', () => {
  it('keeps the best few, best first (a tie to the earlier), without the failed, and the spread of the rest', () => {
    const chromosomes = [[0], [1], [2], [3], [4], [5], [6]];
    const results = [result(3), result(9, 'exploded'), result(7), result(1), result(7), result(-2), result(5)];
    const line = championsLine(4, chromosomes, results, { top: 3 });
    expect(line.champions).toEqual([{ index: 2, fitness: 7, chromosome: [2] }, { index: 4, fitness: 7, chromosome: [4] }, { index: 6, fitness: 5, chromosome: [6] }]);
    expect(line.spread).toEqual({ evaluated: 7, failed: 1, fitness: { p0: -2, p10: -2, p25: 1, p50: 3, p75: 7, p90: 7, p100: 7 } });
    expect(championsLineProblem(JSON.parse(JSON.stringify(line)))).toBeNull();
    expect(championsLine(0, [[0]], [result(1, 'timeout: 1 s')])).toBeNull();
  });

  it('writes every generation up to its bound, then an even share: about every·(1 + log2(G/every)/2) lines', () => {
    const every = 8;
    const kept = [];
    for (let g = 0; g < 64; g++) if (keepsChampions(g, every)) kept.push(g);
    expect(kept.slice(0, 9)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    expect(kept.filter((g) => g >= 8 && g < 16)).toEqual([8, 10, 12, 14]);
    expect(kept.filter((g) => g >= 32)).toEqual([32, 40, 48, 56]);
    expect(kept.length).toBe(8 + 3 * (every / 2));
    expect([championStride(7, every), championStride(8, every), championStride(63, every)]).toEqual([1, 2, 8]);
  });

  it('names what is wrong with a line', () => {
    expect(championsLineProblem({ generation: -1 })).toMatch(/^has no generation/);
    expect(championsLineProblem({ generation: 0, champions: [{ index: 0, fitness: 1, chromosome: [null] }], spread: { fitness: { p50: 1 } } })).toMatch(/^champions\[0\]/);
    expect(championsLineProblem({ generation: 0, champions: [{ index: 0, fitness: 1, chromosome: [1] }] })).toMatch(/^spread/);
  });
});
