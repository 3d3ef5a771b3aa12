// Gait loops (lib/gait/loop.js): a motion with a known period is cut at that
// period with no seam; a motion that never repeats is refused; real elites
// (fixtures bred with the natural profile, replayed exactly on box2d-wasm)
// give a loop whose end pose matches its start within the tolerance, or a
// one-line refusal for a creature that falls.
import { describe, it, expect, beforeAll } from 'vitest';
import { fileURLToPath } from 'node:url';
import { findGaitLoop, poseError, jointAnglesOf, LOOP_DEFAULTS } from '../../lib/gait/loop.js';
import { NoGaitCycleError, ConfigError } from '../../lib/support/errors.js';
import { readEliteFile } from '../../lib/node/documents/elite-file.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { replayElite } from '../../lib/run/replay.js';

const fixture = (name) => fileURLToPath(new URL(`../fixtures/elites/${name}.json`, import.meta.url));

const torso = { kind: 'box', id: 'torso', parent: -1, halfLength: 0.5, halfWidth: 0.1 };
const leg = { kind: 'box', id: 'leg', parent: 0, halfLength: 0.3, halfWidth: 0.06 };
const head = { kind: 'circle', id: 'head', parent: 0, radius: 0.15 };

/**
 * A torso moving right at `speed` m/s with a leg swinging by angle(t), for
 * `seconds` at 60 Hz: a trajectory whose motion is known exactly.
 */
function walker(angle, { seconds = 8, speed = 0.5, height = () => 0.8 } = {}) {
  const dt = 1 / 60;
  const frames = Math.round(seconds / dt) + 1;
  const poses = [];
  for (let f = 0; f < frames; f++) {
    const t = f * dt;
    const x = speed * t;
    const a = -Math.PI / 2 + angle(t);
    const y = height(t);
    poses.push(x, y, 0, x + Math.cos(a) * 0.3, y + Math.sin(a) * 0.3, a, x + 0.5, y, 0);
  }
  return {
    timeStep: dt, every: 1, bodies: [torso, leg, head], goalX: 10, startX: 0.5, frameCount: frames,
    steps: Int32Array.from({ length: frames }, (_, f) => f), poses: Float64Array.from(poses), headContact: new Uint8Array(frames),
  };
}

describe('findGaitLoop on motions whose answer is known', () => {
  it('cuts a leg swinging every 0.8 s at exactly one period, with no seam error', () => {
    const t = walker((s) => 0.6 * Math.sin((2 * Math.PI * s) / 0.8));
    const loop = findGaitLoop(t);
    expect(loop.period).toBeCloseTo(0.8, 10);
    expect(loop.length).toBe(48);
    expect(loop.cycles).toBe(1);
    expect(loop.seamError).toBeLessThan(1e-9);
    expect(loop.startFrame).toBeGreaterThanOrEqual(60); // after the settling time
    // the camera moves with the torso: 0.5 m/s, 0.4 m a pass
    expect(loop.speed).toBeCloseTo(0.5, 10);
    expect(loop.progress).toBeCloseTo(0.4, 10);
  });

  it('finds the common period of two swings (0.6 s and 0.9 s repeat together every 1.8 s)', () => {
    const t = walker((s) => 0.4 * Math.sin((2 * Math.PI * s) / 0.6) + 0.3 * Math.sin((2 * Math.PI * s) / 0.9), { seconds: 10 });
    const loop = findGaitLoop(t);
    expect(loop.length * loop.cycles > 0).toBe(true);
    expect((loop.length / 108) % 1).toBe(0); // a whole number of 1.8 s cycles
    expect(loop.seamError).toBeLessThan(1e-9);
  });

  it('refuses a motion that never repeats (a swing that keeps speeding up), in one line that says why', () => {
    const t = walker((s) => 0.6 * Math.sin(2 * Math.PI * 0.2 * s * s));
    expect(() => findGaitLoop(t)).toThrow(NoGaitCycleError);
    expect(() => findGaitLoop(t)).toThrow(/^no gait cycle: the pose does not repeat/);
  });

  it('refuses a repeat whose seam is beyond the tolerance, naming the best seam error found', () => {
    // the swing repeats, but the body sinks 5 cm a second: no cut ends where it started
    const t = walker((s) => 0.6 * Math.sin((2 * Math.PI * s) / 0.8), { height: (s) => 0.8 - 0.05 * s });
    expect(() => findGaitLoop(t, { tolerance: 0.01 })).toThrow(/best seam error [\d.]+ m = [\d.]+% of the creature's size, tolerance 1\.0%/);
  });

  it('measures joint angles as child minus parent, unwrapped across ±π', () => {
    const t = walker((s) => 4 * s); // more than a turn
    const { angles, joints } = jointAnglesOf(t);
    expect(joints).toBe(1);
    const last = t.frameCount - 1;
    expect(angles[last]).toBeCloseTo(-Math.PI / 2 + 4 * last / 60, 9);
  });

  it('rejects bad options with a ConfigError naming the field', () => {
    const t = walker((s) => Math.sin(s));
    expect(() => findGaitLoop(t, { tolerance: 0 })).toThrow(ConfigError);
    expect(() => findGaitLoop(t, { maxCycles: 0.5 })).toThrow(expect.objectContaining({ path: 'maxCycles' }));
    expect(() => findGaitLoop(t, /** @type {any} */ ({ colour: 1 }))).toThrow(expect.objectContaining({ path: 'colour' }));
    expect(() => findGaitLoop({ ...t, every: 2 })).toThrow(expect.objectContaining({ path: 'trajectory.every' }));
  });
});

describe('findGaitLoop on replayed elites (box2d-wasm)', () => {
  let engine;
  const replay = (name) => replayElite(readEliteFile(fixture(name)), engine, { recordEvery: 1 });
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it('cuts the natural mudfish\'s walk into a loop whose seam error is under 1% of its size, the same loop every time', () => {
    const r = replay('mudfish-natural');
    expect(r.matches).toBe(true);
    const t = r.result.trajectory;
    const loop = findGaitLoop(t);
    expect(loop.relativeSeamError).toBeLessThan(0.01);
    expect(loop.relativeSeamError).toBeLessThanOrEqual(LOOP_DEFAULTS.tolerance);
    expect(poseError(t, loop.startFrame, loop.startFrame + loop.length)).toBe(loop.seamError);
    expect(loop.seamError).toBeLessThanOrEqual(loop.seamWindowError * Math.sqrt(3));
    // it walks: the loop moves forward, at least a body length a second
    expect(loop.speed).toBeGreaterThan(0.5);
    expect(findGaitLoop(replay('mudfish-natural').result.trajectory)).toEqual(loop);
  });

  it('refuses the natural human, which falls after 3 s: no cycle', () => {
    const t = replay('human-natural').result.trajectory;
    expect(() => findGaitLoop(t)).toThrow(NoGaitCycleError);
  });
});
