// "Goal" in the CLI's words means what the run's task and profile make it: a
// jump's goal is its height, reached or not, in evolve's summary and in
// replay alike (it said "goal first reached" of a jump at half the goal level).
// Under locomotion the line is a marker: test/cli/locomotion.test.js.
import { describe, it, expect } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runSkelevo as skelevo } from '../support/cli.js';

describe('skelevo CLI: goal words of a jump', () => {
  it("says the jump height was reached, or not, in evolve's summary and replay, never 'goal'", async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-goal-words-'));
    const run = await skelevo(['evolve', '--preset', 'mudfish', '--task', 'jump', '--generations', '3', '--population', '6', '--workers', '1', '--out', 'run', '--quiet'], dir);
    expect([run.status, run.stderr]).toEqual([0, '']);
    expect(run.stdout).toMatch(/^mudfish: elite fitness [\d.]+ from generation \d+, jump height (first reached in generation \d+|not reached) \(3 generations, \d+ evaluations\)\n/);
    const replay = await skelevo(['replay', 'run/elite.json'], dir);
    expect(replay.status).toBe(0);
    expect(replay.stdout).toMatch(/^mudfish: \d+ steps, head (touched the ground|kept off the ground), jump height (not )?reached, max distance/);
    expect(replay.stdout.split('\n')[0]).not.toMatch(/goal/);
  });
});
