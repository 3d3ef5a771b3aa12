// replayPastTheGoal: the walk an elite would have gone on with, past its
// goal line, for cutting gait loops. Its start must be the recorded motion.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { replayElite, replayPastTheGoal } from '../../lib/run/replay.js';
import { loadEngine } from '../../lib/index.js';

const doc = JSON.parse(readFileSync(new URL('../fixtures/elites/mudfish-natural.json', import.meta.url), 'utf8'));

describe('replayPastTheGoal', () => {
  it('goes on past the goal with exactly the recorded motion up to it, and keeps the goal line where it was', async () => {
    const engine = await loadEngine();
    const r = replayElite(doc, engine, { recordEvery: 1 });
    expect(r.matches).toBe(true);
    expect(r.result.goalReached).toBe(true);
    const recorded = /** @type {any} */ (r.result.trajectory);
    const t = /** @type {any} */ (replayPastTheGoal(doc, engine, recorded));
    expect(t).not.toBe(null);
    expect(t.frameCount).toBeGreaterThan(recorded.frameCount);
    expect(Array.from(t.poses.subarray(0, recorded.poses.length))).toEqual(Array.from(recorded.poses));
    expect(Array.from(t.steps.subarray(0, recorded.frameCount))).toEqual(Array.from(recorded.steps));
    expect(t.goalX).toBe(recorded.goalX);
    // beyond the goal: the head goes on past the goal line
    const headX = t.poses[((t.frameCount - 1) * t.bodies.length + t.bodies.length - 1) * 3];
    expect(headX).toBeGreaterThan(recorded.goalX);
  });

  it('refuses a recording that is not the elite\'s own motion', async () => {
    const engine = await loadEngine();
    const recorded = /** @type {any} */ (replayElite(doc, engine, { recordEvery: 1 }).result.trajectory);
    const other = { ...recorded, poses: Float64Array.from(recorded.poses, (v, i) => (i === 3 ? v + 1e-9 : v)) };
    expect(replayPastTheGoal(doc, engine, other)).toBe(null);
  });
});
