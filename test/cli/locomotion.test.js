// The locomotion profile as a user runs it: evolve --fitness locomotion with
// --seconds and --froude, the walk verdict in the summary, in elite.json and
// in replay (text and --json), and one-line errors for its settings.
import { describe, it, expect } from 'vitest';
import { itLong } from '../support/requirements.js';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runSkelevo } from '../support/cli.js';

const skelevo = async (args, cwd) => {
  const r = await runSkelevo(args, cwd);
  return { code: r.status, out: r.stdout, err: r.stderr };
};

describe('skelevo CLI: the locomotion profile', () => {
  it('evolves for --seconds at a --froude target, records both, and replays with its walk verdict', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-loco-cli-'));
    const run = await skelevo(['evolve', '--preset', 'mudfish', '--fitness', 'locomotion', '--seconds', '4', '--froude', '0.3', '--optimizer', 'cmaes',
      '--controller', 'cpg', '--evaluations', '40', '--workers', '1', '--out', 'run', '--quiet'], dir);
    expect(run.err).toBe('');
    expect(run.code).toBe(0);
    expect(run.out).toMatch(/^mudfish: elite fitness -?[\d.]+ from generation \d+, (walks|does not walk) naturally/);
    // under locomotion nothing ends at the goal distance: the walk is the run's own, and the line there a marker
    expect(run.out).toMatch(/\nwalk over 4 s: (natural|not natural)( \(a (?!none)\w+\)| \(no gait\))?\n/);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(elite.config).toMatchObject({ fitness: 'locomotion', locomotion: { seconds: 4, froude: 0.3 }, maxSteps: 240, motorStrength: 1 });
    expect(Object.keys(elite.fitness)).toEqual(['total', 'alive', 'speed', 'tilt', 'form', 'effort', 'head']);
    expect(elite.walk.seconds).toBe(4);

    const text = await skelevo(['replay', 'run/elite.json'], dir);
    expect(text.code).toBe(0);
    expect(text.out).toMatch(/walk over 4 s: (natural|not natural)( \(a (?!none)\w+\)| \(no gait\))?\n  survived +[\d.]+ s/);
    expect(text.out).toMatch(/^mudfish: \d+ steps, head (touched the ground|kept off the ground), marker (passed|not passed), max distance/);
    expect(text.out).not.toMatch(/goal/);
    const json = JSON.parse((await skelevo(['replay', 'run/elite.json', '--json'], dir)).out);
    expect(json.walk).toEqual(elite.walk);
  });

  itLong('judges an elite of another profile over 20 s with its goal out of reach', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-loco-cli-'));
    expect((await skelevo(['evolve', '--preset', 'mudfish', '--generations', '2', '--population', '4', '--workers', '1', '--out', 'run', '--quiet'], dir)).code).toBe(0);
    const j = JSON.parse((await skelevo(['replay', 'run/elite.json', '--json'], dir)).out);
    expect(j.walk.seconds).toBe(20);
    expect(j.walk.survived).toBeLessThanOrEqual(20);
  });

  it('refuses its settings in one line that names the flag', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-loco-cli-'));
    const bad = await skelevo(['evolve', '--preset', 'mudfish', '--fitness', 'locomotion', '--seconds', '0.1', '--out', 'x'], dir);
    expect(bad.code).toBe(2);
    expect(bad.err).toBe('skelevo: --seconds: expected a number in [0.5, 3600], found 0.1\n');
    const other = await skelevo(['evolve', '--preset', 'mudfish', '--fitness', 'natural', '--froude', '0.3', '--out', 'x'], dir);
    expect(other.code).toBe(2);
    expect(other.err).toMatch(/^skelevo: --froude: settings of a fitness profile this run does not use \(its profile is "natural"\)\n$/);
    const steps = await skelevo(['evolve', '--preset', 'mudfish', '--fitness', 'locomotion', '--steps', '100', '--out', 'x'], dir);
    expect(steps.code).toBe(2);
    expect(steps.err).toMatch(/^skelevo: --steps: the locomotion profile's evaluations last locomotion\.seconds/);
    const speeds = await skelevo(['evolve', '--preset', 'mudfish', '--fitness', 'locomotion', '--froude', '0.1,-1', '--out', 'x'], dir);
    expect(speeds.code).toBe(2);
    expect(speeds.err).toBe('skelevo: --froude: expected 1 to 8 numbers in (0, 10], found [0.1,-1]\n');
  });

  it('takes several speeds, comma-separated, asked for in turn', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-loco-cli-'));
    const run = await skelevo(['evolve', '--preset', 'human', '--fitness', 'locomotion', '--froude', '0.1,1', '--controller', 'simbicon', '--optimizer', 'cmaes',
      '--evaluations', '20', '--seconds', '2', '--workers', '1', '--out', 'run', '--quiet'], dir);
    expect(run.code).toBe(0);
    expect(JSON.parse(readFileSync(join(dir, 'run', 'config.json'), 'utf8')).config.locomotion).toEqual({ seconds: 2, froude: [0.1, 1] });
  });
});
