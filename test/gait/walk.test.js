// The walk verdict (lib/gait/walk.js) on motions whose answer is known: a torso
// gliding at a set speed with a leg swinging every 0.8 s, its height, tilt
// and head contact chosen per test, so that each field's value is known in
// closed form and each bar can be crossed on purpose.
import { describe, it, expect } from 'vitest';
import { walkVerdict, WALK_BARS } from '../../lib/gait/walk.js';
import { ConfigError } from '../../lib/support/errors.js';

const torso = { kind: 'box', id: 'torso', parent: -1, halfLength: 0.5, halfWidth: 0.1 };
const leg = { kind: 'box', id: 'leg', parent: 0, halfLength: 0.3, halfWidth: 0.06 };
const head = { kind: 'circle', id: 'head', parent: 0, radius: 0.15 };
const G = 10;

/**
 * A trajectory at 60 Hz: the torso at height(t) moving at `speed`, turned by
 * tilt(t), a leg swinging every 0.8 s, the head level with the torso's centre
 * 0.5 m ahead of it (headY(t) when given), touching the ground where contact(t).
 */
function motion({
  seconds = 20, speed = 1, height = () => 0.8, tilt = () => 0, headY = height, contact = () => false, radius = 0.15,
} = {}) {
  const dt = 1 / 60;
  const frames = Math.round(seconds / dt) + 1;
  const poses = [];
  const headContact = new Uint8Array(frames);
  for (let f = 0; f < frames; f++) {
    const t = f * dt;
    const x = speed * t;
    const y = height(t);
    const a = -Math.PI / 2 + 0.6 * Math.sin((2 * Math.PI * t) / 0.8);
    poses.push(x, y, tilt(t), x + Math.cos(a) * 0.3, y + Math.sin(a) * 0.3, a, x + 0.5, headY(t), 0);
    headContact[f] = contact(t) ? 1 : 0;
  }
  return {
    timeStep: dt, every: 1, bodies: [torso, leg, { ...head, radius }], goalX: 1e6, startX: 0.5, frameCount: frames,
    steps: Int32Array.from({ length: frames }, (_, f) => f), poses: Float64Array.from(poses), headContact, terrain: null,
  };
}

const judge = (t, seconds = 20) => walkVerdict(t, { seconds, gravity: G });

describe('walkVerdict: a steady walk', () => {
  it('is natural: survives the whole time, Froude v²/(g h), no tilt, no bob, the head at its height, a seamless loop', () => {
    const w = judge(motion({ speed: 1 }));
    expect(w.survived).toBe(20);
    expect(w.froude).toBeCloseTo((1 * 1) / (G * 0.8), 12);
    expect(w.tiltRms).toBe(0);
    expect(w.headBob).toBe(0);
    expect(w.headLow).toBe(1);
    expect(w.loopSeam).toBeLessThan(1e-9);
    expect(w.headRidesLow).toBe(false);
    expect(w.natural).toBe(true);
  });

  it('is not natural too slow (Froude under 0.03: shuffling) or too fast (over 0.6: running)', () => {
    const slow = judge(motion({ speed: 0.3 }));
    expect(slow.froude).toBeCloseTo(0.09 / 8, 12);
    expect(slow.natural).toBe(false);
    const fast = judge(motion({ speed: 2.5 }));
    expect(fast.froude).toBeCloseTo(6.25 / 8, 12);
    expect(fast.natural).toBe(false);
    // just inside the bars
    expect(judge(motion({ speed: Math.sqrt(0.031 * G * 0.8) })).natural).toBe(true);
    expect(judge(motion({ speed: Math.sqrt(0.59 * G * 0.8) })).natural).toBe(true);
  });

  it('signs the Froude number: walking backwards is negative, and not natural', () => {
    const w = judge(motion({ speed: -1 }));
    expect(w.froude).toBeCloseTo(-1 / 8, 12);
    expect(w.natural).toBe(false);
  });
});

describe('walkVerdict: the head and the torso', () => {
  it('measures head bob as the 95th − 5th percentile over the start height: 2·A·sin(0.45π)/h for a sine of amplitude A', () => {
    const bob = (A) => judge(motion({ headY: (t) => 0.8 + A * Math.sin((2 * Math.PI * t) / 0.8) }));
    const w = bob(0.12);
    expect(w.headBob).toBeCloseTo((2 * 0.12 * Math.sin(0.45 * Math.PI)) / 0.8, 2); // 48 samples a period, not a continuum
    expect(w.headLow).toBeCloseTo((0.8 - 0.12 * Math.sin(0.45 * Math.PI)) / 0.8, 2);
    expect(w.headBob).toBeGreaterThan(WALK_BARS.headBob);
    expect(w.natural).toBe(false);
    expect(bob(0.08).natural).toBe(true);
  });

  it('is not natural crouched: the head\'s 5th percentile under 75% of its start height, though it never falls', () => {
    const w = judge(motion({ headY: (t) => (t < 1 ? 0.8 - 0.25 * t : 0.55) }));
    expect(w.survived).toBe(20);
    expect(w.headLow).toBeCloseTo(0.55 / 0.8, 12);
    expect(w.headBob).toBeCloseTo(0, 12);
    expect(w.natural).toBe(false);
  });

  it('measures torso tilt as the RMS rotation from its start: θ/√2 degrees for a sway of amplitude θ', () => {
    const sway = (deg) => judge(motion({ tilt: (t) => ((deg * Math.PI) / 180) * Math.sin((2 * Math.PI * t) / 0.8) }));
    expect(sway(12).tiltRms).toBeCloseTo(12 / Math.SQRT2, 1);
    expect(sway(12).natural).toBe(true);
    expect(sway(24).tiltRms).toBeCloseTo(24 / Math.SQRT2, 1);
    expect(sway(24).natural).toBe(false);
  });
});

describe('walkVerdict: falls', () => {
  it('times the first fall: the head touching the ground', () => {
    const w = judge(motion({ contact: (t) => t >= 5 }));
    expect(w.survived).toBeCloseTo(5, 12);
    expect(w.natural).toBe(false);
  });

  it('times the first fall: the head below half its start height', () => {
    const w = judge(motion({ headY: (t) => (t < 7 ? 0.8 : 0.39) }));
    expect(w.survived).toBeCloseTo(7, 12);
    expect(w.natural).toBe(false);
  });

  it('times the first fall: the torso past 60° from its start (turning 10° a second, at 6 s)', () => {
    const w = judge(motion({ tilt: (t) => (10 * t * Math.PI) / 180 }));
    expect(w.survived).toBeGreaterThan(6);
    expect(w.survived).toBeLessThanOrEqual(6 + 1 / 60 + 1e-12);
    expect(w.natural).toBe(false);
  });

  it('counts a motion shorter than the time watched as not surviving it, and says so in survived', () => {
    const w = judge(motion({ seconds: 5 }), 20);
    expect(w.survived).toBeCloseTo(5, 12);
    expect(w.natural).toBe(false);
  });

  it('does not count head contact as a fall for a creature whose head rides within a radius of the ground', () => {
    // the head's centre 0.2 m up with a radius of 0.15: 5 cm of clearance, under one radius
    const w = judge(motion({ headY: () => 0.2, contact: () => true, speed: 0.5 }));
    expect(w.headRidesLow).toBe(true);
    expect(w.survived).toBe(20);
    expect(w.natural).toBe(true);
    // its torso can still fall
    expect(judge(motion({ headY: () => 0.2, tilt: (t) => (t > 3 ? 1.2 : 0) })).survived).toBeCloseTo(3 + 1 / 60, 9);
  });
});

describe('walkVerdict: its input', () => {
  it('needs a trajectory recorded every step', () => {
    expect(() => walkVerdict({ ...motion(), every: 2 }, { seconds: 20, gravity: G })).toThrow(ConfigError);
  });

  it('finds no loop in a motion that never repeats, and that is not natural', () => {
    const t = motion();
    // the leg swings ever faster
    const nb = 3;
    for (let f = 0; f < t.frameCount; f++) {
      const s = f / 60;
      const a = -Math.PI / 2 + 0.6 * Math.sin(2 * Math.PI * 0.2 * s * s);
      t.poses[(f * nb + 1) * 3] = t.poses[f * nb * 3] + Math.cos(a) * 0.3;
      t.poses[(f * nb + 1) * 3 + 1] = 0.8 + Math.sin(a) * 0.3;
      t.poses[(f * nb + 1) * 3 + 2] = a;
    }
    const w = judge(t);
    expect(w.loopSeam === null || w.loopSeam > WALK_BARS.loopSeam).toBe(true);
    expect(w.natural).toBe(false);
  });
});

/**
 * A biped at 60 Hz whose two legs (bones hanging from the torso, each its own foot at its tip) step on a
 * schedule: down for `duty` of every `period` s, the second `second` of a stride after the first, each foot
 * sweeping back while down and forward while up, with the contacts and legs a recorded replay carries.
 */
function biped({ seconds = 20, speed = 1, period = 0.8, duty = 0.6, second = 0.5, hip = 0.5, other = () => false } = {}) {
  const dt = 1 / 60;
  const frames = Math.round(seconds / dt) + 1;
  const bodies = [torso, { ...leg, id: 'a', side: 'near' }, { ...leg, id: 'b', side: 'far' }, head];
  const nb = bodies.length;
  const poses = new Float64Array(frames * nb * 3);
  const contacts = new Float32Array(frames * (nb - 1) * 2).fill(NaN);
  for (let f = 0; f < frames; f++) {
    const t = f * dt;
    const x = speed * t;
    poses.set([x, 0.8, 0], f * nb * 3);
    [0, second].forEach((phase, k) => {
      const p = ((t / period + 1 - phase) % 1);
      const down = p < duty;
      const s = down ? 1 - (2 * p) / duty : -1 + (2 * (p - duty)) / (1 - duty);
      poses.set([x + 0.3 * s, 0.5, -Math.PI / 2], (f * nb + 1 + k) * 3);
      if (down) contacts.set([1, 1], (f * (nb - 1) + 1 + k) * 2);
    });
    if (other(t)) contacts.set([-1, -1], (f * (nb - 1)) * 2);
    poses.set([x + 0.5, 0.8, 0], (f * nb + 3) * 3);
  }
  return {
    timeStep: dt, every: 1, bodies, goalX: 1e6, startX: 0.5, frameCount: frames,
    steps: Int32Array.from({ length: frames }, (_, f) => f), poses, headContact: new Uint8Array(frames), terrain: null, contacts,
    legs: [1, 2].map((b, k) => ({ id: k ? 'b' : 'a', bones: [b], girdle: 0, soles: [{ bone: b, from: 0.8, to: 1 }], footPoint: 0.9, hipHeight: hip })),
  };
}

describe('walkVerdict: the feet of a creature with legs', () => {
  it('is natural walking: the gait a walk, its Froude number over the leg length, every foot measure in the verdict', () => {
    const w = judge(biped());
    expect(w.gait).toBe('walk');
    expect(w.froude).toBeCloseTo(1 / (G * 0.5), 12);
    expect(w.feet.map((f) => f.id)).toEqual(['a', 'b']);
    expect(w.feet[0].duty).toBeCloseTo(0.6, 1);
    expect(w.flight).toBe(0);
    expect(w.phase[1]).toBeCloseTo(0.5, 2);
    expect(w.passes).toBeCloseTo(2, 1);
    expect(w.strideLength).toBeCloseTo(0.8 / 0.5, 2);
    expect(w.strideFrequency).toBeCloseTo(1.25, 2);
    expect(w.otherContact).toBe(0);
    expect(w.natural).toBe(true);
  });

  it('is not natural hopping, skipping or with a knee down, however upright and steady', () => {
    for (const [o, gait] of [[{ second: 0.02 }, 'hop'], [{ second: 0.3 }, 'skip'], [{ other: (t) => t % 1 < 0.3 }, 'skip']]) {
      const w = judge(biped(o));
      expect(w.gait).toBe(gait);
      expect(w.tiltRms).toBe(0);
      expect(w.natural).toBe(false);
    }
  });

  it('takes a run as natural from the walk–run transition on, not below it', () => {
    // each foot down 35% of the stride: a flight between steps
    const at = (froude) => judge(biped({ duty: 0.35, speed: Math.sqrt(froude * G * 0.5), period: 0.6 }));
    expect(at(0.9).gait).toBe('run');
    expect(at(0.9).natural).toBe(true);
    expect(at(0.3).gait).toBe('run');
    expect(at(0.3).natural).toBe(false);
    // and a walk at any speed from the slowest
    expect(judge(biped({ speed: Math.sqrt(0.8 * G * 0.5) })).natural).toBe(true);
  });

  it('keeps the torso-height Froude number and its fastest bar for a trajectory that recorded no feet', () => {
    const w = judge(motion({ speed: 1 }));
    expect(w.gait).toBeUndefined();
    expect(w.froude).toBeCloseTo(1 / (G * 0.8), 12);
    expect(judge(motion({ speed: 2.5 })).natural).toBe(false);
  });
});
