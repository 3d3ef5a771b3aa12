import { describe, it, expect, beforeAll } from 'vitest';
import { simulate, motorTorques } from '../../lib/simulation/simulate.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { randomChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../lib/support/random.js';
import { trajectoryHash } from '../../lib/simulation/trajectory.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import * as exploding from '../fixtures/exploding-adapter.js';

const worm = (extra = {}) => validateSkeleton({
  name: 'worm',
  head: { radius: 0.05 },
  // lies flat: the small head stays clear of the ground while nothing moves
  bones: [
    { id: 'torso', from: [0, 0.11], to: [0.6, 0.11], width: 0.2 },
    { id: 'tail', parent: 'torso', from: [0, 0.11], to: [-0.5, 0.11], width: 0.2 },
  ],
  goal: { distance: 5 },
  ...extra,
});
// joint genes: max, min, speed, active, rest, stuck, activeStart
const resting = [1, -1, 2, 0, 10, 5, 0];

describe('simulate', () => {
  let engine;
  beforeAll(async () => { engine = await createEngine(); });

  it('runs to the step limit when nothing ends it, and measures no progress for a resting creature', () => {
    const r = simulate(engine, worm(), resting, { maxSteps: 240 });
    expect(r.steps).toBe(240);
    expect(r.headTouched).toBe(false);
    expect(r.goalReached).toBe(false);
    expect(Math.abs(r.maxDistance)).toBeLessThan(0.05);
    expect(r.fitness.time).toBeCloseTo(-2.4, 12);
  });

  it('ends the evaluation with the head-contact penalty when the head touches the ground', () => {
    // a torso that leans towards the ground, head first, with nothing to hold it up
    const model = validateSkeleton({
      name: 'faller', head: { radius: 0.1 },
      bones: [
        { id: 'torso', from: [0, 1.0], to: [0.5, 0.4], width: 0.1 },
        { id: 'tail', parent: 'torso', from: [0, 1.0], to: [-0.3, 1.0], width: 0.1 },
      ],
      goal: { distance: 5 },
    });
    const r = simulate(engine, model, resting, { maxSteps: 600 });
    expect(r.headTouched).toBe(true);
    expect(r.steps).toBeLessThan(100);
    expect(r.fitness.headContact).toBe(-5000);
  });

  it('ends the evaluation when the head crosses the goal line', () => {
    // gravity with a forward component slides the creature to its goal
    const model = worm({ world: { gravity: [6, -10], groundFriction: 0 }, goal: { distance: 0.5 } });
    const r = simulate(engine, model, resting, { maxSteps: 1200 });
    expect(r.goalReached).toBe(true);
    expect(r.steps).toBeLessThan(1200);
    expect(r.fitness.distance).toBe(100000);
  });

  it('records poses every k steps, always including the first and last', () => {
    const r = simulate(engine, worm(), resting, { maxSteps: 100, recordEvery: 30 });
    const t = r.trajectory;
    expect([...t.steps]).toEqual([0, 30, 60, 90, 100]);
    expect(t.bodies.map((b) => b.kind)).toEqual(['box', 'box', 'circle']);
    expect(t.poses.length).toBe(5 * 3 * 3);
    expect(t.goalX).toBeCloseTo(0.6 + 5, 12);
    // the torso's first recorded pose is where the skeleton put it
    expect([...t.poses.slice(0, 3)]).toEqual([expect.closeTo(0.3, 6), expect.closeTo(0.11, 6), expect.closeTo(0, 6)]);
  });

  it('is deterministic: the same chromosome gives a bit-identical trajectory, a different one does not', () => {
    const model = worm();
    const r = createRandom(4);
    const a = randomChromosome(1, r), b = randomChromosome(1, r);
    const h1 = trajectoryHash(simulate(engine, model, a, { maxSteps: 300, recordEvery: 1 }).trajectory);
    const h2 = trajectoryHash(simulate(engine, model, a, { maxSteps: 300, recordEvery: 1 }).trajectory);
    const h3 = trajectoryHash(simulate(engine, model, b, { maxSteps: 300, recordEvery: 1 }).trajectory);
    expect(h1).toBe(h2);
    expect(h3).not.toBe(h1);
  });

  it('marks a simulation whose bodies reach NaN as a physics explosion with the failed fitness', async () => {
    const bad = await exploding.createEngine();
    const r = simulate(bad, worm(), resting, { maxSteps: 200 });
    expect(r.failed).toBe('physics-explosion');
    expect(Number.isFinite(r.fitness.total)).toBe(true);
    expect(r.fitness.total).toBeLessThan(-5000);
  });

  it('treats a head moving faster than any creature (over 1 m in a step) as a physics explosion', () => {
    // the largest gravity the limits allow, sideways: past 1 m a step (60 m/s) in a few steps
    const model = worm({ world: { gravity: [1000, 0], groundFriction: 0 }, goal: { distance: 1000 } });
    const r = simulate(engine, model, resting, { maxSteps: 100 });
    expect(r.failed).toBe('physics-explosion');
    expect(r.steps).toBeLessThan(10);
  });

  it('scales motor torque with the creature’s mass and the driven bone’s length', () => {
    const m = worm();
    const [t] = motorTorques(m, 1);
    expect(t).toBeCloseTo(m.mass * 10 * 0.5, 12);
    expect(motorTorques(m, 4)[0]).toBeCloseTo(4 * t, 12);
  });
});
