// The command line on terrain, as a user runs it: --terrain, --terrain-seed,
// --task and --terrain-samples on evolve, replay on an unseen seed, and one
// line with exit code 2 for what cannot be.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readFileSync, existsSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runSkelevo } from '../support/cli.js';

const FIXTURES = fileURLToPath(new URL('../../fixtures/', import.meta.url));

const skelevo = async (args, cwd) => {
  const r = await runSkelevo(args, cwd);
  return { code: r.status, out: r.stdout, err: r.stderr };
};
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-cli-terrain-'));

describe('skelevo on terrain', () => {
  it('evolves on the terrain and task it is given; replay reproduces it, and --terrain-seed replays on an unseen track', async () => {
    const dir = tmp();
    const r = await skelevo(['evolve', '--preset', 'mudfish', '--terrain', 'hills', '--terrain-seed', '5', '--task', 'obstacles', '--terrain-samples', '2',
      '--generations', '2', '--population', '8', '--out', 'run', '--workers', '1', '--quiet'], dir);
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/^ {2}obstacleContact/m);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(elite.skeleton.world.terrain).toEqual({ kind: 'hills', seed: 5 });
    expect(elite.config).toMatchObject({ task: 'obstacles', terrainSamples: 2 });

    const same = await skelevo(['replay', 'run/elite.json', '--json'], dir);
    expect(same.code).toBe(0);
    expect(JSON.parse(same.out)).toMatchObject({ terrain: { kind: 'hills', seed: 5 }, unseen: false, matches: true, task: 'obstacles', fitness: elite.fitness });

    const unseen = await skelevo(['replay', 'run/elite.json', '--terrain-seed', '777', '--json'], dir);
    expect(unseen.code).toBe(0);
    const j = JSON.parse(unseen.out);
    expect(j).toMatchObject({ terrain: { kind: 'hills', seed: 777 }, unseen: true, matches: null });
    expect(typeof j.goalReached).toBe('boolean');
    const text = await skelevo(['replay', 'run/elite.json', '--terrain-seed', '777'], dir);
    expect(text.out).toMatch(/^mudfish on hills seed 777 \(unseen\): \d+ steps, goal (not )?reached/);
  });

  it('gives one line and exit code 2 for terrain that cannot be, and writes nothing', async () => {
    const dir = tmp();
    const one = async (args, message) => {
      const r = await skelevo(['evolve', ...args, '--out', 'run'], dir);
      expect([r.code, r.err.trim()]).toEqual([2, message]);
      expect(existsSync(join(dir, 'run'))).toBe(false);
    };
    await one(['--terrain', 'lava'], 'skelevo: --terrain: expected one of flat, hills, stairs, gaps, stumps, course, polyline, found "lava"');
    await one(['--terrain-seed', '3'], 'skelevo: --terrain-seed: flat ground has no seed (seeded kinds: hills, stairs, gaps, stumps, course)');
    await one(['--task', 'climb'], 'skelevo: --task: the climb task needs ground that rises between the creature and its goal line, and flat ground does not (try the terrain "stairs")');
    await one(['--terrain-samples', '4'], 'skelevo: --terrain-samples: expected 1: flat ground has no seed, so every sample would be the same ground (terrainSamples is for seeded kinds: hills, stairs, gaps, stumps, course)');
    const doc = JSON.parse(readFileSync(join(FIXTURES, 'human.json'), 'utf8'));
    doc.world = { terrain: { kind: 'hills', start: -0.5, amplitude: 1 } };
    writeFileSync(join(dir, 'inside.json'), JSON.stringify(doc));
    const r = await skelevo(['evolve', '--skeleton', 'inside.json', '--out', 'run'], dir);
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/^skelevo: inside\.json: world\.terrain\.start: the creature would start inside the hills \(seed 1\): bone "[\w-]+" reaches y = [\d.-]+ at x = [\d.-]+, where the ground is at y = [\d.-]+; begin the terrain ahead of the creature's front \(leave "start" out for 0\.5 body lengths ahead\)\n$/);
    expect(existsSync(join(dir, 'run'))).toBe(false);
  });
});
