// The feet (lib/gait/feet.js) on motions whose answer is known: a torso gliding
// forward on legs whose feet come down on a schedule, each leg a bone whose
// tip is its foot, so that every duty factor, footfall phase and pass is set
// by the test and each gait's bars can be crossed on purpose.
import { describe, it, expect } from 'vitest';
import { readFeet, GAIT_BARS } from '../../lib/gait/feet.js';

const DT = 1 / 60;
const H = 0.8;
const G = 10;

/**
 * A trajectory at 60 Hz of `seconds`: a torso at `speed`, and a leg per entry of `legs`, each
 * { down(t), x(t), girdle } (its foot on the ground when down(t); its foot's x; default x: under the
 * torso), with contacts recorded; `touch(t, b)` adds a contact of bone b off its sole (a knee).
 */
function motion({ seconds = 10, speed = 1, legs, touch = () => null, head = () => false }) {
  const frames = Math.round(seconds / DT) + 1;
  const nb = 1 + legs.length + 1;
  const bones = nb - 1;
  const poses = new Float64Array(frames * nb * 3);
  const contacts = new Float32Array(frames * bones * 2).fill(NaN);
  const headContact = new Uint8Array(frames);
  for (let f = 0; f < frames; f++) {
    const t = f * DT;
    const x = speed * t;
    poses.set([x, 1, 0], f * nb * 3);
    legs.forEach((l, k) => {
      const b = k + 1;
      // a bone hanging straight down from the hip: its tip (along +1) is the foot, at its centre's x
      poses.set([l.x ? l.x(t) : x, 0.4, -Math.PI / 2], (f * nb + b) * 3);
      if (l.down(t)) contacts.set([1, 1], (f * bones + b) * 2);
      const off = touch(t, b);
      if (off !== null) contacts.set([off, Number.isNaN(contacts[(f * bones + b) * 2 + 1]) ? off : 1], (f * bones + b) * 2);
    });
    poses.set([x + 0.3, 1.2, 0], (f * nb + nb - 1) * 3);
    headContact[f] = head(t) ? 1 : 0;
  }
  return {
    timeStep: DT, every: 1, frameCount: frames, steps: Int32Array.from({ length: frames }, (_, f) => f), poses, headContact,
    bodies: [{ kind: 'box', id: 'torso', parent: -1, halfLength: 0.3, halfWidth: 0.1 },
      ...legs.map((_, k) => ({ kind: 'box', id: `leg${k}`, parent: 0, halfLength: 0.4, halfWidth: 0.05 })),
      { kind: 'circle', id: 'head', parent: 0, radius: 0.1 }],
    goalX: 1e6, startX: 0, terrain: null, contacts,
    legs: legs.map((l, k) => ({ id: `leg${k}`, bones: [k + 1], girdle: l.girdle ?? 0, soles: [{ bone: k + 1, from: 0.8, to: 1 }], footPoint: 0.9, hipHeight: H })),
  };
}

/** Down for `duty` of every `period` s, from `phase` of it. */
const schedule = (period, duty, phase = 0) => (t) => ((t / period + 1 - phase) % 1) < duty;
/**
 * A foot that sweeps back under the body while down and swings forward while up, around the torso's x,
 * as a walking leg's foot does (so that two such feet half a stride apart pass each other twice a stride).
 */
const stepping = (period, duty, phase, speed, reach = 0.3) => (t) => {
  const p = (t / period + 1 - phase) % 1;
  const s = p < duty ? 1 - (2 * p) / duty : -1 + (2 * (p - duty)) / (1 - duty);
  return speed * t + reach * s;
};
const feetOf = (t, froude = 0.2) => readFeet(t, { from: 120, end: t.frameCount - 1, gravity: G, froude });

describe('readFeet: a biped walking', () => {
  const walk = (o = {}) => {
    const { period = 1, duty = 0.6, second = 0.5, speed = 1 } = o;
    return motion({ speed, legs: [{ down: schedule(period, duty), x: stepping(period, duty, 0, speed) }, { down: schedule(period, duty, second), x: stepping(period, duty, second, speed) }] });
  };

  it('is a walk: each foot down its duty, no flight, the second foot half a stride after the first, the feet passing twice a stride', () => {
    const f = feetOf(walk());
    expect(f.gait).toBe('walk');
    expect(f.feet.map((x) => x.id)).toEqual(['leg0', 'leg1']);
    for (const x of f.feet) expect(x.duty).toBeCloseTo(0.6, 1);
    expect(f.flight).toBe(0);
    expect(f.phase[0]).toBe(0);
    expect(f.phase[1]).toBeCloseTo(0.5, 2);
    expect(f.strideFrequency).toBeCloseTo(1, 2);
    expect(f.passes).toBeCloseTo(2, 1);
    // 1 m a stride over a leg of 0.8 m, against Alexander's 2.3 Fr^0.3
    expect(f.strideLength).toBeCloseTo(1 / H, 2);
    expect(f.strideLengthExpected).toBeCloseTo(2.3 * 0.2 ** 0.3, 12);
    expect(f.otherContact).toBe(0);
  });

  it('is a run when each foot is down under half the stride, with a flight between', () => {
    const f = feetOf(walk({ duty: 0.35, speed: 2 }), 0.9);
    expect(f.gait).toBe('run');
    expect(f.flight).toBeCloseTo(0.3, 1);
    for (const x of f.feet) expect(x.duty).toBeLessThan(GAIT_BARS.walkDuty);
  });

  it('is a hop when both feet come down together', () => {
    const f = feetOf(motion({ legs: [{ down: schedule(0.6, 0.5) }, { down: schedule(0.6, 0.5, 0.03) }] }));
    expect(f.phase[1]).toBeCloseTo(0.03, 1);
    expect(f.gait).toBe('hop');
  });

  it('is a skip when the second foot lands at a third of the stride (a gallop), and when the feet never pass', () => {
    expect(feetOf(walk({ second: 0.3 })).gait).toBe('skip');
    // alternating feet that never pass: the same leg leads in every frame
    const shuffle = motion({ legs: [{ down: schedule(1, 0.6), x: (t) => t + 0.2 }, { down: schedule(1, 0.6, 0.5), x: (t) => t - 0.2 }] });
    const f = feetOf(shuffle);
    expect(f.phase[1]).toBeCloseTo(0.5, 2);
    expect(f.passes).toBe(0);
    expect(f.gait).toBe('skip');
  });

  it('counts a flicker of a frame or two in a foot\'s contact (a heel rolling to the toe) as no lift at all', () => {
    const base = schedule(1, 0.6);
    const flicker = (t) => base(t) && Math.abs(((t + 0.2) % 1) - 0.5) > 0.9 * DT;
    const f = feetOf(motion({ legs: [{ down: flicker, x: stepping(1, 0.6, 0, 1) }, { down: schedule(1, 0.6, 0.5), x: stepping(1, 0.6, 0.5, 1) }] }));
    expect(f.strideFrequency).toBeCloseTo(1, 2);
    expect(f.gait).toBe('walk');
  });

  it('is no walk with a knee on the ground, and names what else touched', () => {
    const t = motion({
      legs: [{ down: schedule(1, 0.6), x: stepping(1, 0.6, 0, 1) }, { down: schedule(1, 0.6, 0.5), x: stepping(1, 0.6, 0.5, 1) }],
      touch: (time, b) => (b === 1 && (time % 1) < 0.2 ? -1 : null),
    });
    const f = feetOf(t);
    expect(f.otherContact).toBeCloseTo(0.2, 1);
    expect(f.otherBones).toEqual([{ id: 'leg0', share: expect.closeTo(0.2, 1) }]);
    expect(f.gait).not.toBe('walk');
  });

  it('is a crawl when something other than the feet bears on the ground most of the time', () => {
    const f = feetOf(motion({ legs: [{ down: schedule(1, 0.6) }, { down: schedule(1, 0.6, 0.5) }], head: () => true }));
    expect(f.otherContact).toBe(1);
    expect(f.otherBones).toEqual([{ id: 'head', share: 1 }]);
    expect(f.gait).toBe('crawl');
  });

  it('is none when a foot never lands twice (standing, or shuffling on the spot without steps)', () => {
    const f = feetOf(motion({ legs: [{ down: () => true }, { down: () => true }] }));
    expect(f.strides).toBe(0);
    expect(f.phase).toBe(null);
    expect(f.gait).toBe('none');
  });
});

describe('readFeet: four legs', () => {
  const quadruped = (lag) => motion({
    legs: [
      { down: schedule(1, 0.7, 0), girdle: 0 }, { down: schedule(1, 0.7, 0.5), girdle: 0 },
      { down: schedule(1, 0.7, lag), girdle: 1 }, { down: schedule(1, 0.7, lag + 0.5), girdle: 1 },
    ],
  });

  it("walks in a walk's footfall order: hind, fore, hind, fore, a quarter of a stride apart", () => {
    const f = feetOf(quadruped(0.25));
    expect(f.phase.map((p) => Math.round(p * 100) / 100)).toEqual([0, 0.5, 0.25, 0.75]);
    expect(f.passes).toBe(null);
    expect(f.gait).toBe('walk');
  });

  it('does not walk in a trot (diagonal pairs together) or a pace (each side together)', () => {
    expect(feetOf(quadruped(0.5)).gait).not.toBe('walk');
    expect(feetOf(quadruped(0)).gait).not.toBe('walk');
  });
});

describe('readFeet: no legs', () => {
  it('is a crawl for a creature without legs that moves, none for one that does not', () => {
    const t = motion({ legs: [] });
    expect(readFeet(t, { from: 120, end: t.frameCount - 1, gravity: G, froude: 0.1 }).gait).toBe('crawl');
    expect(readFeet(t, { from: 120, end: t.frameCount - 1, gravity: G, froude: 0 }).gait).toBe('none');
    expect(readFeet(t, { from: 120, end: t.frameCount - 1, gravity: G, froude: 0.1 }).feet).toEqual([]);
    expect(readFeet(t, { from: 120, end: t.frameCount - 1, gravity: G, froude: 0.1 }).flight).toBe(null);
  });
});
