import { describe, it, expect } from 'vitest';
import { computeFitness, failedFitness, DEFAULT_FITNESS_WEIGHTS } from '../../lib/fitness/report.js';

describe('fitness', () => {
  it('scores a head that reaches the goal line 100,000 for distance', () => {
    const f = computeFitness({ maxDistance: 10, finalDistance: 10, headTouched: false, steps: 0 }, 10);
    expect(f).toEqual({ total: 100000, distance: 100000, backtrack: 0, headContact: 0, time: 0 });
    // zero terms are +0, which survives JSON unchanged
    expect(Object.is(f.backtrack, 0) && Object.is(f.time, 0)).toBe(true);
  });

  it('scales distance linearly and caps it at the goal', () => {
    expect(computeFitness({ maxDistance: 2.5, finalDistance: 2.5, headTouched: false, steps: 0 }, 10).distance).toBe(25000);
    expect(computeFitness({ maxDistance: 10.3, finalDistance: 10.3, headTouched: false, steps: 0 }, 10).distance).toBe(100000);
  });

  it('subtracts 0.25 × how far the head ended behind its maximum, on the same scale', () => {
    const f = computeFitness({ maxDistance: 4, finalDistance: 2, headTouched: false, steps: 0 }, 10);
    expect(f.backtrack).toBe(-0.25 * 2 * 10000);
    expect(f.total).toBe(40000 - 5000);
  });

  it('subtracts 5,000 once for head contact and 0.01 per step', () => {
    const f = computeFitness({ maxDistance: 1, finalDistance: 1, headTouched: true, steps: 300 }, 10);
    expect(f.headContact).toBe(-5000);
    expect(f.time).toBe(-3);
    expect(f.total).toBe(10000 - 5000 - 3);
  });

  it('adds its terms up to the total', () => {
    const f = computeFitness({ maxDistance: 3.3, finalDistance: 1.1, headTouched: true, steps: 777 }, 7);
    expect(f.total).toBe(f.distance + f.backtrack + f.headContact + f.time);
  });

  it('takes configurable weights', () => {
    const f = computeFitness({ maxDistance: 5, finalDistance: 5, headTouched: true, steps: 100 }, 10,
      { ...DEFAULT_FITNESS_WEIGHTS, goal: 10, headContact: 1, time: 0 });
    expect(f.total).toBe(5 - 1);
  });

  it('gives failed evaluations a finite fitness below a creature that backtracks a whole goal length and hits its head', () => {
    const failed = failedFitness(1200);
    const bad = computeFitness({ maxDistance: 0, finalDistance: -10, headTouched: true, steps: 1200 }, 10);
    expect(Number.isFinite(failed.total)).toBe(true);
    expect(failed.total).toBeLessThan(bad.total);
  });
});
