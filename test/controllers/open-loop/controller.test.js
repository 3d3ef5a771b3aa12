import { describe, it, expect } from 'vitest';
import { createController, LIMIT_TOLERANCE } from '../../../lib/controllers/open-loop/controller.js';

// One joint's genes: [maxRotation, minRotation, rotationSpeed, activeTime, restTime, stuckTime, activeStart]
const genes = (o = {}) => [o.max ?? 1, o.min ?? -1, o.speed ?? 2, o.active ?? 3, o.rest ?? 2, o.stuck ?? 5, o.start ?? 1];

/** Runs n steps with the joint moving freely (angle 0, speed 1) and returns the commanded speeds. */
function run(chromosome, n, angle = () => 0, speed = () => 1) {
  const c = createController(chromosome);
  return Array.from({ length: n }, (_, i) => c.update(0, angle(i), speed(i)));
}

describe('joint controller', () => {
  it('drives at +rotationSpeed for activeTime steps, rests at 0 for restTime steps, and repeats', () => {
    expect(run(genes({ active: 3, rest: 2, speed: 2 }), 10)).toEqual([2, 2, 2, 0, 0, 2, 2, 2, 0, 0]);
  });

  it('starts in the rest phase when activeStart is 0', () => {
    expect(run(genes({ active: 2, rest: 3, start: 0 }), 8)).toEqual([0, 0, 0, 2, 2, 0, 0, 0]);
  });

  it('is always active when restTime is 0, and always resting when activeTime is 0', () => {
    expect(run(genes({ active: 0, rest: 0, start: 0 }), 4)).toEqual([2, 2, 2, 2]);
    expect(run(genes({ active: 5, rest: 0, start: 0 }), 8)).toEqual(new Array(8).fill(2));
    expect(run(genes({ active: 0, rest: 4, start: 1 }), 12)).toEqual(new Array(12).fill(0));
  });

  it('flips direction when the joint reaches its upper limit, and back at its lower limit', () => {
    const angles = [0, 0.5, 1 - LIMIT_TOLERANCE / 2, 0.5, 0, -0.5, -1, -0.5];
    const out = run(genes({ rest: 0, max: 1, min: -1 }), angles.length, (i) => angles[i]);
    expect(out).toEqual([2, 2, -2, -2, -2, -2, 2, 2]);
  });

  it('flips direction after more than stuckTime active, motionless steps', () => {
    // stuckTime 2: the third consecutive motionless step flips
    const out = run(genes({ rest: 0, stuck: 2 }), 7, () => 0, () => 0);
    expect(out).toEqual([2, 2, -2, -2, -2, 2, 2]);
  });

  it('resets the stuck count when the joint moves again', () => {
    const speeds = [0, 0, 1, 0, 0, 0];
    const out = run(genes({ rest: 0, stuck: 2 }), speeds.length, () => 0, (i) => speeds[i]);
    expect(out).toEqual([2, 2, 2, 2, 2, -2]);
  });

  it('keeps direction across a rest phase', () => {
    const angles = [0, 1, 1, 1, 1, 1, 0.9];
    // active 2, rest 2: flips at step 1 (upper limit), rests at steps 2 and 3, resumes downwards
    const out = run(genes({ active: 2, rest: 2, max: 1 }), angles.length, (i) => angles[i]);
    expect(out).toEqual([2, -2, 0, 0, -2, -2, 0]);
  });

  it('exposes each joint’s limits from its genes, and handles joints independently', () => {
    const c = createController([...genes({ max: 0.5, min: -0.25 }), ...genes({ max: 2, min: -3, speed: 4, rest: 0 })]);
    expect(c.jointCount).toBe(2);
    expect([...c.upper]).toEqual([0.5, 2]);
    expect([...c.lower]).toEqual([-0.25, -3]);
    expect(c.update(0, 0, 1)).toBe(2);
    expect(c.update(1, 0, 1)).toBe(4);
  });
});
