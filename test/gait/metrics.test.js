// Gait metrics on hand-made records whose answers are known.
import { describe, it, expect } from 'vitest';
import { gaitMetrics, upright, maxTilt, speed, stepsToGoal, costOfTransport, dutyFactors, period } from '../../lib/gait/metrics.js';
import { createRandom } from '../../lib/support/random.js';

const DT = 1 / 60;

/** A record of N steps with everything still, to override field by field. */
function record(N, over = {}) {
  return {
    timeStep: DT, steps: N, bones: ['torso', 'leg'], joints: 1, goal: 5, mass: 2, gravity: 10,
    headX: new Float64Array(N + 1), headY: new Float64Array(N + 1).fill(1), torsoAngle: new Float64Array(N + 1),
    contacts: new Uint8Array(N * 2), jointAngles: new Float64Array(N), work: 0, ...over,
  };
}
const wrapped = (a) => Math.atan2(Math.sin(a), Math.cos(a));

describe('gait metrics', () => {
  it('upright: the share of steps whose head is at least 60% of its starting height', () => {
    const r = record(10);
    r.headY[0] = 1;
    // steps 1..10: four below 0.6, one exactly at 0.6 (counts), five above
    [0.9, 0.59, 0.6, 0.2, 1.1, 0.7, 0.1, 0.5, 0.8, 0.95].forEach((y, i) => { r.headY[i + 1] = y; });
    expect(upright(r)).toBe(6 / 10);
  });

  it('maxTilt: the torso angle unwrapped, so a cartwheel reads 360° and a rock 30°', () => {
    const turns = Array.from({ length: 121 }, (_, k) => wrapped((2 * Math.PI * k) / 120));
    expect(maxTilt(turns)).toBeCloseTo(360, 9);
    const twice = Array.from({ length: 241 }, (_, k) => wrapped(0.3 - (4 * Math.PI * k) / 240));
    expect(maxTilt(twice)).toBeCloseTo(720, 9);
    const rock = Array.from({ length: 200 }, (_, k) => 1.5 + (Math.PI / 6) * Math.sin(k / 10));
    expect(maxTilt(rock)).toBeCloseTo(30, 1);
    expect(maxTilt([2, 2, 2])).toBe(0);
  });

  it('speed and steps to goal: head progress per simulated second, and the step it crossed the goal', () => {
    const r = record(120, { goal: 1.5 });
    for (let k = 0; k <= 120; k++) r.headX[k] = 3 + 0.02 * k; // 1.2 m/s from x = 3
    expect(speed(r)).toBeCloseTo(1.2, 12);
    expect(stepsToGoal(r)).toBe(75); // 0.02 × 75 = 1.5
    r.goal = 10;
    expect(stepsToGoal(r)).toBeNull();
  });

  it('cost of transport: motor work over weight × distance, null without progress', () => {
    const r = record(60, { mass: 4, gravity: 9.81, work: 78.48 });
    r.headX[60] = 2; // 2 m
    expect(costOfTransport(r)).toBeCloseTo(78.48 / (4 * 9.81 * 2), 12); // 1
    r.headX[60] = -1;
    expect(costOfTransport(r)).toBeNull();
    r.headX[60] = 2;
    r.gravity = 0;
    expect(costOfTransport(r)).toBeNull();
  });

  it('duty factors: per bone that touches the ground, the share of steps it does', () => {
    const r = record(4, { bones: ['torso', 'left', 'right'] });
    r.contacts = Uint8Array.from([0, 1, 0, /* */ 0, 1, 1, /* */ 0, 0, 1, /* */ 0, 1, 1]);
    expect(dutyFactors(r)).toEqual({ left: 0.75, right: 0.75 });
  });

  it('period: the lag of the joints’ autocorrelation peak, for sines and square waves, with noise', () => {
    const random = createRandom(7);
    const N = 1200;
    const sine = new Float64Array(N * 2);
    const square = new Float64Array(N);
    for (let k = 0; k < N; k++) {
      const t = k * DT;
      sine[k * 2] = Math.sin((2 * Math.PI * t) / 0.5) + 0.2 * (random.next() - 0.5);
      sine[k * 2 + 1] = 0.3 * Math.sin((2 * Math.PI * t) / 0.5 + 1.3);
      square[k] = Math.floor(t / 0.4) % 2 ? 1 : -1; // period 0.8 s
    }
    expect(period(sine, 2, DT)).toBeCloseTo(0.5, 1);
    expect(Math.abs(period(sine, 2, DT) - 0.5)).toBeLessThanOrEqual(DT);
    expect(Math.abs(period(square, 1, DT) - 0.8)).toBeLessThanOrEqual(DT);
  });

  it('period: none for still joints, noise, or a motion that never repeats', () => {
    const random = createRandom(3);
    const N = 1200;
    expect(period(new Float64Array(N), 1, DT)).toBeNull();
    expect(period(Float64Array.from({ length: N }, () => random.next()), 1, DT)).toBeNull();
    // a joint that winds up once (a tumble) and stays
    expect(period(Float64Array.from({ length: N }, (_, k) => Math.min(1, k / 600)), 1, DT)).toBeNull();
  });

  it('puts them together', () => {
    const r = record(60, { goal: 0.5 });
    for (let k = 0; k <= 60; k++) r.headX[k] = k / 60;
    r.contacts[1] = 1;
    const g = gaitMetrics(r);
    expect(g).toMatchObject({ upright: 1, maxTilt: 0, speed: 1, stepsToGoal: 30, costOfTransport: 0, dutyFactors: { leg: 1 / 60 }, period: null });
  });
});
