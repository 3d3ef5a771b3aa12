// Two `skelevo evolve --resume` of one run, started at once as two
// processes, 50 times: one writes, the other is refused in one line, and the
// run's files are the uninterrupted run's, never an interleaving of two.
import { describe, it, expect } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, cpSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const BIN = fileURLToPath(new URL('../../../bin/skelevo.js', import.meta.url));
const RACES = 50;
const run = (args, cwd) => new Promise((resolve) => {
  const child = spawn(process.execPath, [BIN, ...args], { cwd, stdio: ['ignore', 'ignore', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (c) => { stderr += c; });
  child.on('exit', (status) => resolve({ status, stderr }));
});

describe('one writer per run directory, across processes', () => {
  it(`races two resumes of one run ${RACES} times: the second is always refused, and nothing is interleaved`, async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-lock-race-'));
    const flags = ['--preset', 'spider', '--seed', '4', '--population', '16', '--steps', '600', '--workers', '1', '--quiet'];
    expect(spawnSync(process.execPath, [BIN, 'evolve', ...flags, '--generations', '2', '--out', 'stopped'], { cwd }).status).toBe(0);
    expect(spawnSync(process.execPath, [BIN, 'evolve', ...flags, '--generations', '8', '--out', 'whole'], { cwd }).status).toBe(0);
    const whole = readFileSync(join(cwd, 'whole', 'elite.json'), 'utf8');
    const generations = (dir) => readFileSync(join(cwd, dir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l).generation);
    for (let race = 0; race < RACES; race++) {
      const dir = `race-${race}`;
      cpSync(join(cwd, 'stopped'), join(cwd, dir), { recursive: true });
      const args = ['evolve', '--resume', dir, '--generations', '8', '--workers', '1', '--quiet'];
      const both = await Promise.all([run(args, cwd), run(args, cwd)]);
      const [won, lost] = both[0].status === 0 ? both : [both[1], both[0]];
      expect([won.status, lost.status], `race ${race}: ${lost.stderr}`).toEqual([0, 2]);
      expect(lost.stderr, `race ${race}`).toMatch(new RegExp(`^skelevo: ${dir}: (is being written by another run: process \\d+ has held it since \\S+ \\(resume\\); one run directory has one writer at a time`
        + '|changed after it was checked for resume \\(another writer was at work\\): resume it again)\\n$'));
      expect(generations(dir), `race ${race}`).toEqual([0, 1, 2, 3, 4, 5, 6, 7]);
      expect(readFileSync(join(cwd, dir, 'elite.json'), 'utf8'), `race ${race}`).toBe(whole);
      expect(existsSync(join(cwd, dir, '.skelevo-lock'))).toBe(false);
    }
  }, 600_000);

  it('races two new runs into one directory 20 times: one writes it whole, the other is refused and removes nothing of it', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-lock-race-new-'));
    const flags = ['--preset', 'spider', '--seed', '4', '--population', '16', '--steps', '600', '--workers', '1', '--quiet', '--generations', '4'];
    for (let race = 0; race < 20; race++) {
      const dir = `new-${race}`;
      const both = await Promise.all([run(['evolve', ...flags, '--out', dir], cwd), run(['evolve', ...flags, '--out', dir], cwd)]);
      const [won, lost] = both[0].status === 0 ? both : [both[1], both[0]];
      expect([won.status, lost.status], `race ${race}: ${lost.stderr}`).toEqual([0, 2]);
      expect(lost.stderr, `race ${race}`).toMatch(new RegExp(`^skelevo: ${dir}: (is being written by another run|already holds a run)`));
      expect(readFileSync(join(cwd, dir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l).generation), `race ${race}`).toEqual([0, 1, 2, 3]);
    }
  }, 600_000);
});
