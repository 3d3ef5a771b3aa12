// evolve() on worker threads as a user runs it: faults mid-run, shutdown,
// and signals, with real processes.
import { describe, it, expect } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { evolve } from '../../lib/node/evolve.js';
import { loadPreset } from '../../lib/node/presets.js';

const FAULTY = fileURLToPath(new URL('../fixtures/faulty-adapter.js', import.meta.url));
const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const noTimes = (gs) => gs.map(({ seconds, ...g }) => g);

describe('evolve on worker threads', () => {
  it('loses no generation when a worker is killed mid-run: results equal the inline run', async () => {
    const model = loadPreset('human');
    const config = { seed: 4, generations: 6 };
    const inline = await evolve({ model, workers: 1, config });
    const token = mkdtempSync(join(tmpdir(), 'skelevo-crash-'));
    process.env.FAULTY_CRASH_ONCE = token;
    process.env.FAULTY_CRASH_AFTER = '30'; // some way into the run
    try {
      const pooled = await evolve({ model, engine: FAULTY, workers: 2, config });
      expect(existsSync(join(token, 'crashed'))).toBe(true);
      expect(noTimes(pooled.reports)).toEqual(noTimes(inline.reports));
      expect(pooled.elite).toEqual(inline.elite);
    } finally {
      delete process.env.FAULTY_CRASH_ONCE;
      delete process.env.FAULTY_CRASH_AFTER;
    }
  });

  it('leaves no thread running once evolve() resolves: the process ends by itself', () => {
    const r = spawnSync(process.execPath, [fileURLToPath(new URL('../fixtures/evolve-and-return.js', import.meta.url))],
      { encoding: 'utf8', timeout: 60_000 });
    expect(r.signal).toBeNull(); // not killed by the timeout
    expect(r.status).toBe(0);
    expect(r.stdout.trim()).toBe('done 3');
  });

  it.each([1, 2])('stops on SIGTERM with %i worker(s): exits non-zero promptly and leaves the last completed generation intact', async (workers) => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-sigterm-'));
    const child = spawn(process.execPath, [BIN, 'evolve', '--preset', 'human', '--generations', '100000', '--workers', String(workers), '--out', 'run'],
      { cwd: dir, stdio: ['ignore', 'pipe', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d) => { err += d; });
    const lines = () => (existsSync(join(dir, 'run', 'generations.jsonl'))
      ? readFileSync(join(dir, 'run', 'generations.jsonl'), 'utf8').split('\n').filter(Boolean) : []);
    for (let i = 0; i < 600 && lines().length < 3; i++) await new Promise((r) => setTimeout(r, 50));
    expect(lines().length).toBeGreaterThanOrEqual(3);
    const t0 = Date.now();
    child.kill('SIGTERM');
    const code = await new Promise((resolve) => child.on('exit', (c) => resolve(c)));
    expect(Date.now() - t0).toBeLessThan(10_000);
    expect(code).toBe(130);
    expect(err).toMatch(/stopped after \d+ completed generations/);
    const done = lines().map((l) => JSON.parse(l)); // every line is whole
    expect(done.map((g) => g.generation)).toEqual(done.map((_, i) => i));
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(elite.fitness.total).toBe(done.at(-1).elite);
  });
});
