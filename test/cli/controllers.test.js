// The controller and robustness flags, as a user runs them: evolve with
// --controller and --perturb-train, replay --perturb with and without --json,
// and one-line errors for bad values.
import { describe, it, expect } from 'vitest';
import { unmet } from '../support/requirements.js';
import { mkdtempSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runSkelevo } from '../support/cli.js';

const skelevo = async (args, cwd) => {
  const r = await runSkelevo(args, cwd);
  return { code: r.status, out: r.stdout, err: r.stderr };
};

describe('skelevo CLI: controllers and robustness', () => {
  it('evolves with --controller cpg --perturb-train 2, and replay --perturb prints the share that reach the goal', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-ctrl-cli-'));
    const run = await skelevo(['evolve', '--preset', 'mudfish', '--controller', 'cpg', '--perturb-train', '2', '--generations', '2', '--population', '6',
      '--steps', '240', '--workers', '1', '--out', 'run', '--quiet'], dir);
    expect(run.err).not.toMatch(/at .*\.js:\d+/);
    expect(run.code).toBe(0);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(elite).not.toHaveProperty('controller'); // the config's, once
    expect(elite.config).toMatchObject({ controller: 'cpg', perturbTrain: 2 });

    const plain = await skelevo(['replay', 'run/elite.json', '--perturb-trials', '4'], dir);
    expect(plain.code).toBe(0);
    expect(plain.out).toMatch(/fitness matches the recording exactly\nrobustness: [0-4] of 4 disturbed replays reached the goal \(\d+%\), [0-4] walking upright \(seed 1\)\n/);

    const json = await skelevo(['replay', 'run/elite.json', '--perturb-trials', '4', '--perturb-seed', '9', '--json'], dir);
    expect(json.code).toBe(0);
    const j = JSON.parse(json.out);
    expect(j).toMatchObject({ controller: 'cpg', matches: true, robustness: { trials: 4, seed: 9 } });
    expect(j.robustness.reached).toBeGreaterThanOrEqual(0);
    expect(j.robustness.reached).toBeLessThanOrEqual(4);
    // one of those disturbed replays, rendered
    const gif = await skelevo(['render', 'run/elite.json', '--out', 'gif', '--perturb-trial', '2', '--perturb-seed', '9', '--width', '64', '--height', '36', '--fps', '5', '--threads', '1'], dir);
    if (unmet(['canvas'])) {
      // without node-canvas (never under CI): one line naming what is missing, and no file
      expect(gif.code).not.toBe(0);
      expect(gif.err).toMatch(/rendering needs node-canvas/);
      expect(existsSync(join(dir, 'gif', 'replay.gif'))).toBe(false);
    } else {
      expect(gif.code).toBe(0);
      expect(gif.out).toMatch(/^disturbed replay 2 \(seed 9\): pushed (forwards|backwards) at \d\.\d\d s, friction ×\d\.\d\d; goal (not )?reached\nwrote /);
      expect(existsSync(join(dir, 'gif', 'replay.gif'))).toBe(true);
    }
    // the same disturbances every time
    // the old name, kept as an alias for a release
    expect(JSON.parse((await skelevo(['replay', 'run/elite.json', '--perturb', '4', '--perturb-seed', '9', '--json'], dir)).out).robustness).toEqual(j.robustness);
  });

  it('refuses an unknown controller, a bad --perturb and a bad controller setting with one line and exit code 2', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-ctrl-cli-'));
    for (const args of [['evolve', '--controller', 'pid'], ['evolve', '--perturb-train', '-1'], ['replay', 'x.json', '--perturb', '0']]) {
      const r = await skelevo(args, dir);
      expect(r.code).toBe(2);
      expect(r.err.split('\n')[0]).toMatch(/^skelevo: --[\w-]+: /);
      expect(r.err).not.toMatch(/at .*\.js:\d+/);
    }
    writeFileSync(join(dir, 'c.json'), JSON.stringify({ controller: 'cpg', cpg: { servoGain: -1 } }));
    const r = await skelevo(['evolve', '--config', 'c.json', '--out', 'bad'], dir);
    expect(r.code).toBe(2);
    expect(r.err.trim().split('\n')).toHaveLength(1);
    expect(r.err).toMatch(/c\.json.*cpg\.servoGain/);
    expect(existsSync(join(dir, 'bad'))).toBe(false);
    // a setting sound on its own but not for this creature is still the file's, and the line stays short
    writeFileSync(join(dir, 'r.json'), JSON.stringify({ controller: 'cpg', cpg: { resetBone: 'x'.repeat(100000) } }));
    const wrong = await skelevo(['evolve', '--preset', 'human', '--config', 'r.json', '--out', 'bad'], dir);
    expect(wrong.code).toBe(2);
    expect(wrong.err.trim().split('\n')).toHaveLength(1);
    expect(wrong.err).toMatch(/^skelevo: r\.json: cpg\.resetBone: unknown bone "x+… \(bones: chest, abdomen, /);
    expect(wrong.err.length).toBeLessThan(400);
    expect(existsSync(join(dir, 'bad'))).toBe(false);
  });
});
