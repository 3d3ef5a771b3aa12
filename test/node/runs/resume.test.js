// Resume's refusals and --force: what a user gets wrong, at once. The runs
// SIGKILLed and resumed to their uninterrupted result are in
// resume.long.test.js (npm run test:all).
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runSkelevo as skelevo } from '../../support/cli.js';

describe('checkpoint and resume', () => {
  it('refuses to resume a directory without a checkpoint, a damaged checkpoint, or on another engine', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-resume-bad-'));
    const none = await skelevo(['evolve', '--resume', 'nothing'], cwd);
    expect(none.status).toBe(2);
    expect(none.stderr).toMatch(/^skelevo: nothing: no checkpoint\.json: nothing to resume/);

    expect((await skelevo(['evolve', '--generations', '2', '--out', 'run', '--quiet', '--workers', '1'], cwd)).status).toBe(0);
    const other = await skelevo(['evolve', '--resume', 'run', '--engine', 'planck'], cwd);
    expect(other.status).toBe(2);
    expect(other.stderr).toMatch(/engine: the run used engine box2d-wasm .* not planck/);

    const file = join(cwd, 'run', 'checkpoint.json');
    const cp = JSON.parse(readFileSync(file, 'utf8'));
    delete cp.integrity; // as written before the integrity hash, which would refuse any edit first
    cp.version = 2;
    cp.state.random = [1, 2, 3];
    writeFileSync(file, JSON.stringify(cp));
    const torn = await skelevo(['evolve', '--resume', 'run'], cwd);
    expect(torn.status).toBe(2);
    expect(torn.stderr).toMatch(/checkpoint\.json: state\.random: expected at least 4 items, found an array of 3/);
  });

  it("gives runEvolution's elite as its type says: null only when a signal stops a new run before its first generation", async () => {
    const { runEvolution, prepareRun, loadPreset } = await import('../../../lib/index.js');
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-run-elite-'));
    const model = loadPreset('mudfish');
    const config = { generations: 1, populationSize: 6 };
    const stopped = await runEvolution({ run: await prepareRun({ model, outDir: join(cwd, 'stopped'), config }), workers: 1, signal: AbortSignal.abort() });
    expect(stopped.elite).toBeNull();
    const run = await runEvolution({ run: await prepareRun({ model, outDir: join(cwd, 'run'), config }), workers: 1 });
    expect(run.elite?.chromosome.length).toBeGreaterThan(0);
    // RunFiles' keys, and no others, outside MAP-Elites
    expect(Object.keys(run.files).sort()).toEqual(['champions', 'checkpoint', 'config', 'elite', 'elites', 'generations']);
    expect(run.files.elite).toBe(join(cwd, 'run', 'elite.json'));
    // a resume stopped before it runs a generation still has the checkpoint's elite
    const resumed = await runEvolution({ run: await prepareRun({ outDir: join(cwd, 'run'), resume: true, config: { generations: 2 } }), workers: 1, signal: AbortSignal.abort() });
    expect(resumed.reports).toEqual([]);
    expect(resumed.elite?.fitness.total).toBe(run.elite?.fitness.total);
    rmSync(cwd, { recursive: true, force: true });
  });

  it('--force moves an earlier run aside instead of destroying it', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-force-'));
    expect((await skelevo(['evolve', '--generations', '3', '--out', 'run', '--quiet', '--workers', '1'], cwd)).status).toBe(0);
    const before = readFileSync(join(cwd, 'run', 'elite.json'), 'utf8');
    const r = await skelevo(['evolve', '--generations', '1', '--seed', '9', '--out', 'run', '--quiet', '--force', '--workers', '1'], cwd);
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/moved the earlier run's files to run\/replaced-1/);
    expect(readFileSync(join(cwd, 'run', 'replaced-1', 'elite.json'), 'utf8')).toBe(before);
  });

  it('resumes a run made with a custom adapter module from the module the user names, never from the one the run recorded', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-resume-custom-'));
    const adapter = fileURLToPath(new URL('../../fixtures/renamed-adapter.js', import.meta.url));
    const args = ['--preset', 'mudfish', '--seed', '2', '--quiet', '--workers', '1'];
    expect((await skelevo(['evolve', ...args, '--generations', '6', '--engine', adapter, '--out', 'full'], cwd)).status).toBe(0);
    expect((await skelevo(['evolve', ...args, '--generations', '3', '--engine', adapter, '--out', 'part'], cwd)).status).toBe(0);
    // the recorded module is a hint in the message, not something resume imports
    const asked = await skelevo(['evolve', '--resume', 'part', '--generations', '6', '--quiet', '--workers', '1'], cwd);
    expect(asked.status).toBe(2);
    expect(asked.stderr).toMatch(/^skelevo: part\/checkpoint\.json: engine: the run used engine "renamed", which is not built in: give its adapter module \(--engine PATH\) \(the run recorded "file:.*renamed-adapter\.js"; skelevo never loads code named in a file\)\n$/);
    const r = await skelevo(['evolve', '--resume', 'part', '--generations', '6', '--quiet', '--workers', '1', '--engine', adapter], cwd);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(readFileSync(join(cwd, 'part', 'elite.json'), 'utf8')).toBe(readFileSync(join(cwd, 'full', 'elite.json'), 'utf8'));
    expect(JSON.parse(readFileSync(join(cwd, 'part', 'elite.json'), 'utf8')).engine.name).toBe('renamed');
    // with no module recorded, resume says what to pass rather than guessing
    const cp = JSON.parse(readFileSync(join(cwd, 'part', 'checkpoint.json'), 'utf8'));
    delete cp.engineModule;
    delete cp.integrity;
    cp.version = 2;
    writeFileSync(join(cwd, 'part', 'checkpoint.json'), JSON.stringify(cp));
    const lost = await skelevo(['evolve', '--resume', 'part', '--generations', '8', '--quiet', '--workers', '1'], cwd);
    expect(lost.status).toBe(2);
    expect(lost.stderr).toBe('skelevo: part/checkpoint.json: engine: the run used engine "renamed", which is not built in: give its adapter module (--engine PATH)\n');
  });
});
