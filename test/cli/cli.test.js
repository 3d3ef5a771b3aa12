// The command line end to end, as a user runs it: real files in a temp
// directory, exit codes and what is printed. A run and its replay, one usage
// error and a closed pipe go through a real process; the other commands run
// in this one (runCli), which prints and exits alike at a fraction of the cost.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, existsSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runSkelevo, spawnSkelevo } from '../support/cli.js';

const answer = (r) => ({ code: r.status, out: r.stdout, err: r.stderr });
const spawned = (args, cwd) => answer(spawnSkelevo(args, cwd, { CI: 'true' }));
const skelevo = async (args, cwd) => answer(await runSkelevo(args, cwd));
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-cli-'));

describe('skelevo CLI', () => {
  it('evolve writes elite.json, elites.jsonl, generations.jsonl and config.json, and replay reproduces the elite exactly', () => {
    const dir = tmp();
    const r = spawned(['evolve', '--preset', 'mudfish', '--generations', '4', '--seed', '2', '--out', 'run'], dir);
    expect(r.err).not.toMatch(/at .*\.js:\d+/); // no stack trace
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/mudfish: elite fitness -?\d+\.\d+ from generation \d/);
    expect(readdirSync(join(dir, 'run')).sort()).toEqual(['.skelevo-run', 'champions.jsonl', 'checkpoint.json', 'config.json', 'elite.json', 'elites.jsonl', 'generations.jsonl']);

    const lines = readFileSync(join(dir, 'run', 'generations.jsonl'), 'utf8').trim().split('\n').map(JSON.parse);
    expect(lines.map((l) => l.generation)).toEqual([0, 1, 2, 3]);
    expect(Object.keys(lines[0]).sort()).toEqual(['best', 'elite', 'evaluations', 'gait', 'generation', 'goalReached', 'mean', 'seconds', 'spread', 'worst']);
    expect(Object.keys(lines[0].gait).sort()).toEqual(['costOfTransport', 'maxTilt', 'period', 'speed', 'stepsToGoal', 'upright']);
    // plain progress lines when not on a terminal, numbering generations as the files do
    expect(r.err).toMatch(/gen 3 \(4\/4\) elite/);
    expect([...r.err.matchAll(/^gen (\d+) /gm)].map((m) => Number(m[1]))).toEqual(lines.map((l) => l.generation));

    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(elite).toMatchObject({ version: 4, engine: { name: 'box2d-wasm' }, config: { seed: 2, controller: 'open-loop', populationSize: 20, generations: 4 } });
    // each fact once: the seed and the controller are the config's
    expect(elite).not.toHaveProperty('seed');
    expect(elite).not.toHaveProperty('controller');
    expect(elite.fitness.total).toBe(lines.at(-1).elite);
    expect(r.out).toContain(`from generation ${elite.generation}`);

    const replay = spawned(['replay', 'run/elite.json'], dir);
    expect(replay.code).toBe(0);
    expect(replay.out).toMatch(/fitness matches the recording exactly/);
    expect(replay.out).toContain(elite.fitness.total.toFixed(4));
    expect(replay.out).toMatch(/gait:\n {2}upright {5}\d\.\d{3}/);
    // the run directory stands for its elite, as in render and plot
    expect(spawned(['replay', 'run'], dir).out).toBe(replay.out);
  });

  it('replay --json prints the fitness terms and the gait block as one JSON object, for scripts', async () => {
    const dir = tmp();
    expect((await skelevo(['evolve', '--preset', 'spider', '--generations', '3', '--fitness', 'natural', '--out', 'run', '--workers', '1', '--quiet'], dir)).code).toBe(0);
    const r = await skelevo(['replay', 'run/elite.json', '--json'], dir);
    expect(r.code).toBe(0);
    expect(r.out.trim().split('\n')).toHaveLength(1);
    const j = JSON.parse(r.out);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(j.fitness).toEqual(elite.fitness);
    expect(Object.keys(j.fitness)).toEqual(['total', 'progress', 'survival', 'finish', 'tilt', 'energy']);
    expect(Object.keys(j.gait)).toEqual(['upright', 'maxTilt', 'speed', 'stepsToGoal', 'costOfTransport', 'dutyFactors', 'period']);
    expect(j.gait).toEqual(elite.gait); // the replay measures what the run recorded
    expect(j).toMatchObject({ creature: 'spider', matches: true, engine: 'box2d-wasm' });
  });

  it('replay exits 1 and says which term differs when the recording does not match', async () => {
    const dir = tmp();
    expect((await skelevo(['evolve', '--generations', '2', '--out', 'run', '--quiet'], dir)).code).toBe(0);
    const file = join(dir, 'run', 'elite.json');
    const elite = JSON.parse(readFileSync(file, 'utf8'));
    elite.fitness.time += 1;
    writeFileSync(file, JSON.stringify(elite));
    const r = await skelevo(['replay', file], dir);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/elite\.json: fitness differs from the recording: time recorded/);
  });

  it('refuses to write into an earlier run unless --force (or --resume)', async () => {
    const dir = tmp();
    expect((await skelevo(['evolve', '--generations', '1', '--out', 'run', '--quiet'], dir)).code).toBe(0);
    const before = readFileSync(join(dir, 'run', 'elite.json'), 'utf8');
    const r = await skelevo(['evolve', '--generations', '1', '--seed', '5', '--out', 'run', '--quiet'], dir);
    expect(r.code).toBe(2);
    expect(r.err).toBe('skelevo: run: already holds a run: pass --resume to continue it, --force to start over (its files move to replaced-N/), or choose another --out\n');
    expect(readFileSync(join(dir, 'run', 'elite.json'), 'utf8')).toBe(before);
    expect((await skelevo(['evolve', '--generations', '1', '--seed', '5', '--out', 'run', '--quiet', '--force'], dir)).code).toBe(0);
  });

  it('gives one line and exit code 2 for a bad skeleton, with no stack trace and no output files', async () => {
    const dir = tmp();
    writeFileSync(join(dir, 'worm.json'), JSON.stringify({
      name: 'worm', head: { radius: 0.1 }, goal: { distance: 5 },
      bones: [{ id: 'torso', from: [0, 1], to: [1, 1], width: 0.1 }, { id: 'tail', parent: 'shin', from: [0, 1], to: [-1, 1], width: 0.1 }],
    }));
    const r = await skelevo(['evolve', '--skeleton', 'worm.json', '--out', 'run'], dir);
    expect(r.code).toBe(2);
    expect(r.err).toBe('skelevo: worm.json: bones[1].parent: unknown bone "shin"\n');
    expect(existsSync(join(dir, 'run'))).toBe(false);
    const v = await skelevo(['validate', 'worm.json'], dir);
    expect(v.code).toBe(2);
    expect(v.err).toBe('skelevo: worm.json: bones[1].parent: unknown bone "shin"\n');
  });

  it('gives exit code 2 for usage errors: bad numbers, unknown options, missing files, unknown presets', async () => {
    const dir = tmp();
    const cases = [
      [['evolve', '--generations', 'ten'], /^skelevo: --generations: expected an integer, found "ten"\n/],
      [['evolve', '--mutation-rate', '1.5'], /expected a number in \[0, 1\]/],
      [['evolve', '--populaton', '5'], /^skelevo: --populaton: unknown option \(did you mean --population\?\)\n/],
      [['evolve', '--preset', 'dragon'], /unknown preset "dragon" \(presets: chain, human, mudfish, snake, spider, strider\)/],
      [['evolve', '--preset', 'mudfsh'], /unknown preset "mudfsh" \(did you mean "mudfish"\? presets: chain, human/],
      [['replay', 'missing.json'], /skelevo: missing\.json: no such file/],
      [['frobnicate'], /^skelevo: frobnicate: unknown command\n/],
      [['evolve', '--preset', 'snake', '--skeleton', 'x.json'], /^skelevo: --preset: cannot be combined with --skeleton\n/],
    ];
    // through the real binary once: the same line and exit code as in this process
    expect(spawned(['frobnicate'], dir)).toEqual({ code: 2, out: '', err: 'skelevo: frobnicate: unknown command\n' });
    for (const [args, message] of cases) {
      const r = await skelevo(args, dir);
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.err).toMatch(message);
      expect(r.err).not.toMatch(/at .*\.js:\d+/);
      // one line, whoever found the fault: the parser or the library
      expect(r.err.split('\n').filter(Boolean), args.join(' ')).toHaveLength(1);
    }
  });

  it('lists presets, validates files, and documents every option with its default', async () => {
    const presets = await skelevo(['presets']);
    expect(presets.code).toBe(0);
    expect(presets.out.trim().split('\n').map((l) => l.split(/\s+/)[0])).toEqual(['chain', 'human', 'mudfish', 'snake', 'spider', 'strider']);
    const ok = await skelevo(['validate', fileURLToPath(new URL('../../fixtures/human.json', import.meta.url))]);
    expect(ok.code).toBe(0);
    expect(ok.out).toMatch(/valid skeleton "human" \(12 bones, 11 joints, goal 8\.1 m\)/);
    const dir = tmp();
    writeFileSync(join(dir, 'worm.json'), JSON.stringify({
      name: 'worm', head: { radius: 0.1 }, goal: { distance: 5 },
      bones: [{ id: 'torso', from: [0, 1], to: [1, 1], width: 0.2 }, { id: 'tail', parent: 'torso', from: [0, 1], to: [-1, 1], width: 0.1 }],
    }));
    expect((await skelevo(['validate', 'worm.json'], dir)).out).toBe('worm.json: valid skeleton "worm" (2 bones, 1 joint, goal 5 m)\n');
    const help = await skelevo(['evolve', '--help']);
    expect(help.code).toBe(0);
    for (const [flag, def] of [['--generations', '300'], ['--mutation-rate', '0.35'], ['--elites', '1'], ['--seed', '1'], ['--steps', '1200']]) {
      // each flag's own entry, up to the next flag's
      const entry = help.out.split(/\n(?= {2}--)/).find((b) => b.trimStart().startsWith(`${flag} `));
      expect(entry).toMatch(new RegExp(`\\(default:\\s+${def.replace('.', '\\.')}\\)`));
    }
    // the population's default is each optimizer's own, said once for each: CMA-ES sizes its own
    const population = help.out.split(/\n(?= {2}--)/).find((b) => b.trimStart().startsWith('--population ')).replace(/\s+/g, ' ');
    expect(population).toMatch(/ga: the population, elites included \(default 20\); cmaes: λ of its first run \(default 4 \+ ⌊3 ln n⌋/);
    expect(population).toMatch(/map-elites: its batch of new individuals per generation \(default 20\)\)$/);
    expect((await skelevo(['--version'])).out.trim()).toMatch(/^\d+\.\d+\.\d+$/);
  });
});

describe('skelevo CLI into a pipe that closes early', () => {
  it('stops quietly with exit code 0 when its reader stops reading (`skelevo replay … | head -1`)', () => {
    const elite = fileURLToPath(new URL('../fixtures/elites/mudfish-natural.json', import.meta.url));
    const bin = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
    const r = spawnSync('bash', ['-c', `set -o pipefail; "${process.execPath}" "${bin}" replay "${elite}" | head -1`], { encoding: 'utf8' });
    expect(r.stdout).toMatch(/^mudfish: \d+ steps/);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
  });
});
