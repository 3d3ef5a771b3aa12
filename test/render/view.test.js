import { describe, it, expect } from 'vitest';
import { planFrames, createCamera } from '../../lib/render/view.js';
import { DEFAULT_STYLE } from '../../lib/render/style.js';

const trajectory = (steps) => ({
  timeStep: 1 / 60, every: 1, frameCount: steps.length, steps: Int32Array.from(steps),
  bodies: [{ kind: 'box', id: 'torso', parent: -1, halfLength: 0.5, halfWidth: 0.1 }, { kind: 'circle', id: 'head', parent: 0, radius: 0.2 }],
  poses: new Float64Array(steps.length * 6).map((_, i) => (i % 3 === 1 ? 1 : 0)),
  headContact: new Uint8Array(steps.length), goalX: 10, startX: 0,
});

describe('frame planning', () => {
  it('gives one frame per 1/fps of simulated time, plus the held end', () => {
    const t = trajectory(Array.from({ length: 121 }, (_, i) => i)); // 2 s at 60 Hz
    const p = planFrames(t, { width: 640, height: 360, fps: 30, holdEnd: 0.5, style: DEFAULT_STYLE });
    expect(p.frameCount).toBe(61 + 15);
    expect(p.recordedFrame(0)).toBe(0);
    expect(p.recordedFrame(1)).toBe(2);
    expect(p.recordedFrame(60)).toBe(120);
    expect(p.recordedFrame(75)).toBe(120); // held
  });

  it('maps to the latest recorded pose not after the frame time when poses are sparse', () => {
    const t = trajectory([0, 10, 20, 25]);
    const p = planFrames(t, { width: 100, height: 100, fps: 60, style: DEFAULT_STYLE });
    expect(Array.from({ length: p.frameCount }, (_, i) => p.recordedFrame(i))).toEqual(
      [0, ...new Array(9).fill(0), ...new Array(10).fill(1), ...new Array(5).fill(2), 3]);
  });

  it('scales the view so the creature and its surroundings fit', () => {
    const t = trajectory([0]);
    const p = planFrames(t, { width: 640, height: 360, fps: 30, style: DEFAULT_STYLE });
    // 1.5 m tall (box centre 1 m up, half length 0.5): 2.2 × that is shown
    expect(p.scale).toBeCloseTo(360 / 3.3, 9);
    const tiny = trajectory([0]);
    tiny.poses = new Float64Array(6).fill(0).map((_, i) => (i % 3 === 1 ? 0.1 : 0));
    tiny.bodies[0].halfLength = 0.05;
    tiny.bodies[1].radius = 0.05;
    expect(planFrames(tiny, { width: 640, height: 360, fps: 30, style: DEFAULT_STYLE }).scale).toBeCloseTo(360 / 3, 9); // the 3 m minimum
    expect(p.groundY).toBeCloseTo(360 * 0.78, 9);
  });
});

describe('camera', () => {
  it('starts on the creature and closes the gap smoothly, never overshooting', () => {
    const cam = createCamera(1, 30, 0.4);
    expect(cam.next([0, 0, 0], 0)).toBe(0);
    const xs = Array.from({ length: 60 }, () => cam.next([10, 0, 0], 0));
    for (let i = 1; i < xs.length; i++) expect(xs[i]).toBeGreaterThan(xs[i - 1]);
    expect(xs.at(-1)).toBeLessThan(10);
    expect(xs.at(-1)).toBeGreaterThan(9.9);
  });
});
