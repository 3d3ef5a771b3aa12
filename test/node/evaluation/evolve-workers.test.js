// evolve() on worker threads as a user runs it: faults mid-run, shutdown,
// signals and the choice of evaluator, with real processes.
import { describe, it, expect, afterEach } from 'vitest';
import { itLong } from '../../support/requirements.js';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { evolve } from '../../../lib/node/runs/evolve.js';
import { runEvolution } from '../../../lib/node/runs/run.js';
import { prepareRun } from '../../../lib/node/runs/prepare.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { maxWorkers } from '../../../lib/node/evaluation/worker-count.js';
import { createEngine } from '../../../adapters/box2d-wasm.js';
import { runSkelevo } from '../../support/cli.js';

const FAULTY = fileURLToPath(new URL('../../fixtures/faulty-adapter.js', import.meta.url));
const BIN = fileURLToPath(new URL('../../../bin/skelevo.js', import.meta.url));
const noTimes = (gs) => gs.map(({ seconds, ...g }) => g);
afterEach(() => {
  for (const k of Object.keys(process.env)) if (k.startsWith('FAULTY_')) delete process.env[k];
});

/** A run's files as the determinism test compares them: generations.jsonl without `seconds`, elite.json. */
async function runFiles(workers, engine) {
  const outDir = mkdtempSync(join(tmpdir(), `skelevo-faults-${workers}-`));
  await runEvolution({ run: await prepareRun({ model: loadPreset('spider'), engine, config: { seed: 5, generations: 8 }, outDir }), workers });
  const generations = readFileSync(join(outDir, 'generations.jsonl'), 'utf8').trim().split('\n')
    .map((line) => { const { seconds, ...rest } = JSON.parse(line); return JSON.stringify(rest); }).join('\n');
  return { generations, elite: readFileSync(join(outDir, 'elite.json'), 'utf8') };
}

describe('evolve on worker threads', () => {
  itLong('loses no generation when a worker is killed mid-run: results equal the inline run', async () => {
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

  it('gives byte-identical files on the main thread and on workers when the engine throws or the physics explodes', async () => {
    process.env.FAULTY_ONE_IN = '9'; // some individuals of every generation throw, others explode
    const engine = await loadEngine(FAULTY);
    const inline = await runFiles(1, engine);
    const pooled = await runFiles(2, engine);
    const failures = inline.generations.split('\n').flatMap((l) => JSON.parse(l).failed ?? []).map((f) => f.error);
    expect(new Set(failures)).toEqual(new Set(['engine-error: faulty adapter: the engine crashed', 'physics-explosion']));
    expect(pooled.generations).toBe(inline.generations);
    expect(pooled.elite).toBe(inline.elite);
  });

  it('evaluates inline an engine given as an object, as docs/library.md shows, on any number of cores', async () => {
    const model = loadPreset('mudfish');
    const config = { seed: 2, generations: 3 };
    const run = await evolve({ model, engine: await createEngine(), config });
    const named = await evolve({ model, engine: 'box2d-wasm', workers: 1, config });
    expect(noTimes(run.reports)).toEqual(noTimes(named.reports));
  });

  it('says what to pass when workers are asked for with an engine object', async () => {
    await expect(evolve({ model: loadPreset('mudfish'), engine: await createEngine(), workers: 2, config: { generations: 1 } }))
      .rejects.toThrow(expect.objectContaining({
        name: 'ConfigError', path: 'engine',
        message: 'worker threads load the engine themselves, so they need its name or module path: pass engine: "box2d-wasm" '
          + '(or a path, or the result of loadEngine(name or path)) instead of an engine object, or workers: 1 to evaluate inline',
      }));
  });

  it(`refuses more worker threads than the machine allows (${maxWorkers()}), from the library and the command line`, async () => {
    await expect(evolve({ model: loadPreset('mudfish'), workers: 999, config: { generations: 1 } }))
      .rejects.toThrow(expect.objectContaining({ name: 'ConfigError', path: 'workers', message: expect.stringMatching(/^expected at most \d+ worker threads on this machine/) }));
    const r = await runSkelevo(['evolve', '--workers', '999'], mkdtempSync(join(tmpdir(), 'skelevo-999-')));
    expect(r.status).toBe(2);
    // one line, naming the option, the cap and why
    expect(r.stderr).toMatch(new RegExp(`^skelevo: --workers: expected at most ${maxWorkers()} worker threads on this machine \\(the larger of 8 and its \\d+ cores: .*\\), found 999\n$`));
  });

  it('starts no more workers than a generation has individuals', async () => {
    const log = join(mkdtempSync(join(tmpdir(), 'skelevo-starts-')), 'evaluations.log');
    process.env.FAULTY_LOG = log;
    const run = await evolve({ model: loadPreset('mudfish'), engine: FAULTY, workers: 8, config: { populationSize: 3, generations: 2 } });
    expect(run.reports).toHaveLength(2);
    expect(readFileSync(log, 'utf8').split('\n').filter((l) => l === 'start')).toHaveLength(3);
  });

  it('leaves no thread running once evolve() resolves: the process ends by itself', () => {
    const r = spawnSync(process.execPath, [fileURLToPath(new URL('../../fixtures/evolve-and-return.js', import.meta.url))],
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
