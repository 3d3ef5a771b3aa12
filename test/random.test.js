import { describe, it, expect } from 'vitest';
import { createRandom, fromState } from '../lib/support/random.js';

describe('random source', () => {
  it('gives the same stream for the same seed and different streams for nearby seeds', () => {
    const a = createRandom(42), b = createRandom(42), c = createRandom(43);
    const sa = Array.from({ length: 100 }, () => a.next());
    expect(Array.from({ length: 100 }, () => b.next())).toEqual(sa);
    expect(Array.from({ length: 100 }, () => c.next())).not.toEqual(sa);
  });

  // Known answers from a C implementation written from the generators'
  // published definitions (test/fixtures/sfc32-reference.c), not from this
  // code's own output: seeded runs and checkpoints depend on every bit.
  const words = (r, n) => Array.from({ length: n }, () => r.next() * 2 ** 32);

  it('is sfc32: from the state (1, 2, 3, counter 4) it gives the reference outputs', () => {
    expect(words(fromState([1, 2, 3, 4]), 8)).toEqual([7, 34, 56623200, 188882296, 3431242869, 399395954, 785775158, 3843710725]);
  });

  it('expands a seed with a Weyl sequence and MurmurHash3 fmix32, then discards 12 outputs', () => {
    const r = createRandom(1);
    const expanded = fromState([2527132011, 314344336, 2535364964, 2041432039]);
    words(expanded, 12);
    const reference = [1828152527, 3394835397, 2967886022, 2251045104];
    expect(words(expanded, 4)).toEqual(reference);
    expect(words(r, 4)).toEqual(reference);
    expect(words(r, 100)).toEqual(words(expanded, 100));
  });

  it('stays in [0, 1) and is roughly uniform', () => {
    const r = createRandom(5);
    const bins = new Array(10).fill(0);
    for (let i = 0; i < 100000; i++) {
      const x = r.next();
      expect(x >= 0 && x < 1).toBe(true);
      bins[Math.floor(x * 10)] += 1;
    }
    for (const n of bins) expect(Math.abs(n - 10000)).toBeLessThan(500);
  });

  it('continues exactly from a saved state', () => {
    const r = createRandom(9);
    for (let i = 0; i < 17; i++) r.next();
    const copy = fromState(r.getState());
    expect(Array.from({ length: 50 }, () => copy.next())).toEqual(Array.from({ length: 50 }, () => r.next()));
  });

  it('draws integers in [0, n)', () => {
    const r = createRandom(3);
    const seen = new Set();
    for (let i = 0; i < 1000; i++) seen.add(r.int(4));
    expect([...seen].sort()).toEqual([0, 1, 2, 3]);
  });

  it('rejects seeds that are not 32-bit unsigned integers', () => {
    expect(() => createRandom(-1)).toThrow(/seed must be an integer/);
    expect(() => createRandom(1.5)).toThrow(/seed must be an integer/);
    expect(() => createRandom(2 ** 32)).toThrow(/seed must be an integer/);
    expect(() => fromState([1, 2, 3])).toThrow(/four unsigned/);
  });
});
