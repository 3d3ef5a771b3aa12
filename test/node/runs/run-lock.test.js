// One writer per run directory: a second writer of a run is refused in one
// line naming the first, and a lock is broken only when its holder is
// provably gone. Two writers on one process in the same process race here;
// two processes race in run-lock.long.test.js.
import { describe, it, expect, beforeAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, existsSync, cpSync, readdirSync } from 'node:fs';
import { tmpdir, hostname } from 'node:os';
import { join } from 'node:path';
import { lockRun, runLockHolder, LOCK_FILE } from '../../../lib/node/runs/run-lock.js';
import { runEvolution } from '../../../lib/node/runs/run.js';
import { prepareRun } from '../../../lib/node/runs/prepare.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { SkelevoError } from '../../../lib/support/errors.js';

const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-lock-'));
/** A pid that ran here and has ended. */
const deadPid = () => spawnSync(process.execPath, ['-e', 'process.stdout.write(String(process.pid))'], { encoding: 'utf8' }).stdout;
const ownStart = () => { const s = readFileSync('/proc/self/stat', 'utf8'); return s.slice(s.lastIndexOf(')') + 2).split(' ')[19]; };
const boot = () => readFileSync('/proc/sys/kernel/random/boot_id', 'utf8').trim();
const plant = (dir, holder) => writeFileSync(join(dir, LOCK_FILE), JSON.stringify({ host: hostname(), since: 0, purpose: 'evolve', started: null, boot: null, ...holder }));

describe('the lock of a run directory', () => {
  it('refuses a second writer while the first holds it, naming the first, and lets one in once it is released', () => {
    const dir = tmp();
    const first = lockRun(dir, 'evolve');
    let error;
    try { lockRun(dir, 'resume'); } catch (e) { error = e; }
    expect(error).toBeInstanceOf(SkelevoError);
    expect(String(error)).toMatch(new RegExp(`^${dir}: is being written by another run: this process has held it since \\d{4}-\\d\\d-\\d\\dT[\\d:.]+Z \\(evolve\\); one run directory has one writer at a time$`));
    expect(runLockHolder(dir)).toMatchObject({ pid: process.pid, self: true, purpose: 'evolve' });
    first.release();
    first.release(); // once is enough, twice is no error
    expect(existsSync(join(dir, LOCK_FILE))).toBe(false);
    lockRun(dir, 'resume').release();
    // what a lock leaves behind is its file only while it is held
    expect(readdirSync(dir)).toEqual([]);
  });

  it.runIf(existsSync('/proc/self/stat'))('breaks a lock whose holder is provably gone: a pid that has ended, a pid reused by another process, an earlier boot', () => {
    for (const holder of [{ pid: Number(deadPid()) }, { pid: process.pid, started: `${Number(ownStart()) + 1}`, boot: boot() }, { pid: process.pid, started: ownStart(), boot: 'another-boot' }]) {
      const dir = tmp();
      plant(dir, holder);
      expect(runLockHolder(dir), JSON.stringify(holder)).toBe(null);
      const mine = lockRun(dir, 'evolve');
      expect(JSON.parse(readFileSync(join(dir, LOCK_FILE), 'utf8'))).toMatchObject({ pid: process.pid, purpose: 'evolve' });
      mine.release();
    }
  });

  it('never breaks a lock of a live process, of another host, or one it cannot read', () => {
    const cases = [
      [{ pid: 1, started: null }, /is being written by another run: process 1 has held it since 1970-01-01T00:00:00\.000Z \(evolve\)/],
      [{ pid: Number(deadPid()), host: 'elsewhere.example' }, /is being written by another run: process \d+ on host elsewhere\.example has held it since/],
      ['{"pid": ', /is being written by another run: its lock file \.skelevo-lock cannot be read as one skelevo writes \(if no run is going there, delete that file\)/],
    ];
    for (const [holder, message] of cases) {
      const dir = tmp();
      if (typeof holder === 'string') writeFileSync(join(dir, LOCK_FILE), holder); else plant(dir, holder);
      const before = readFileSync(join(dir, LOCK_FILE), 'utf8');
      expect(() => lockRun(dir, 'evolve')).toThrow(message);
      expect(readFileSync(join(dir, LOCK_FILE), 'utf8')).toBe(before);
    }
  });

  describe('held by every writer of a run', () => {
    let engine;
    let stopped;
    const config = { seed: 3, generations: 3, populationSize: 4, maxSteps: 60 };
    beforeAll(async () => {
      engine = await loadEngine('box2d-wasm');
      stopped = join(tmp(), 'run');
      await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine, config, outDir: stopped }), workers: 1 });
    });

    it('races two resumes of one run 50 times: the second is always refused, and generations.jsonl is never interleaved', async () => {
      for (let race = 0; race < 50; race++) {
        const dir = join(tmp(), 'run');
        cpSync(stopped, dir, { recursive: true });
        const resume = async () => runEvolution({ run: await prepareRun({ resume: true, outDir: dir, config: { generations: 6 } }), workers: 1 });
        const outcomes = await Promise.allSettled([resume(), resume()]);
        const refused = outcomes.filter((o) => o.status === 'rejected');
        expect(refused, `race ${race}`).toHaveLength(1);
        expect(refused[0].reason).toBeInstanceOf(SkelevoError);
        expect(String(refused[0].reason)).toMatch(/is being written by another run: this process has held it since .* \(resume\)|changed after it was checked for resume \(another writer was at work\)/);
        const lines = readFileSync(join(dir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l).generation);
        expect(lines, `race ${race}`).toEqual([0, 1, 2, 3, 4, 5]);
        expect(existsSync(join(dir, LOCK_FILE))).toBe(false);
      }
    }, 120_000);

    it('releases it on every way out: a run that ends, one that is stopped, one that fails', async () => {
      const dir = join(tmp(), 'run');
      const stop = new AbortController();
      const run = runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine, config: { ...config, generations: 1000 }, outDir: dir }), workers: 1, signal: stop.signal, onGeneration: (s) => { expect(runLockHolder(dir)).toMatchObject({ self: true, purpose: 'evolve' }); if (s.report.generation === 1) stop.abort(); } });
      expect((await run).stopped).toBe(true);
      expect(existsSync(join(dir, LOCK_FILE))).toBe(false);
      // a run that fails at its first generation
      const failing = join(tmp(), 'run');
      await expect(runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine, config, outDir: failing }), workers: 1, onGeneration: () => { throw new Error('listener failed'); } })).rejects.toThrow('listener failed');
      expect(existsSync(join(failing, LOCK_FILE))).toBe(false);
    });
  });
});
