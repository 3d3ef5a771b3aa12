// Checkpoint and resume for real: a run in a child process is SIGKILLed at
// random moments, several times, and resumed each time; its final files
// must equal, byte for byte (timings aside), those of a run never stopped.
import { describe, it, expect } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync, appendFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRandom } from '../../../lib/support/random.js';

const BIN = fileURLToPath(new URL('../../../bin/skelevo.js', import.meta.url));
const RUN = ['--preset', 'mudfish', '--generations', '60', '--seed', '5', '--quiet'];

const lines = (dir) => (existsSync(join(dir, 'generations.jsonl'))
  ? readFileSync(join(dir, 'generations.jsonl'), 'utf8').split('\n').filter(Boolean).length : 0);
const withoutTimes = (dir) => readFileSync(join(dir, 'generations.jsonl'), 'utf8').trim().split('\n')
  .map((l) => { const { seconds, ...g } = JSON.parse(l); return JSON.stringify(g); }).join('\n');

/** Starts `skelevo evolve args`, SIGKILLs it once the run has `atLines` generations (or it ends). */
async function runAndKill(args, cwd, dir, atLines) {
  const child = spawn(process.execPath, [BIN, 'evolve', ...args], { cwd, stdio: 'ignore' });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  let done = false;
  exited.then(() => { done = true; });
  while (!done && lines(dir) < atLines) await new Promise((r) => setTimeout(r, 2));
  child.kill('SIGKILL');
  return exited;
}

describe('checkpoint and resume', () => {
  it('gives the uninterrupted result after several SIGKILLs at random generations', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-resume-'));
    const full = spawnSync(process.execPath, [BIN, 'evolve', ...RUN, '--workers', '1', '--out', 'full'], { cwd, encoding: 'utf8' });
    expect(full.status).toBe(0);

    const dir = join(cwd, 'cut');
    const random = createRandom(20261213);
    const kills = [2 + random.int(15), 20 + random.int(15), 38 + random.int(15)];
    const killed = [];
    let r = await runAndKill([...RUN, '--workers', '1', '--out', 'cut'], cwd, dir, kills[0]);
    killed.push(r.signal);
    r = await runAndKill(['--resume', 'cut', '--quiet', '--workers', '2'], cwd, dir, kills[1]);
    killed.push(r.signal);
    // a kill can also tear the last line mid-write: simulate the worst case
    appendFileSync(join(dir, 'generations.jsonl'), '{"generation": 99, "be');
    appendFileSync(join(dir, 'elites.jsonl'), '{"generation": 99, "fi');
    r = await runAndKill(['--resume', 'cut', '--quiet', '--workers', '1'], cwd, dir, kills[2]);
    killed.push(r.signal);
    expect(killed.filter((s) => s === 'SIGKILL').length).toBeGreaterThanOrEqual(2); // the run was really killed

    const last = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'cut', '--quiet', '--workers', '2'], { cwd, encoding: 'utf8' });
    expect(last.stderr).not.toMatch(/Error|at .*\.js/);
    expect(last.status).toBe(0);
    expect(readFileSync(join(dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(cwd, 'full', 'elite.json'), 'utf8'));
    expect(withoutTimes(dir)).toBe(withoutTimes(join(cwd, 'full')));
    expect(lines(dir)).toBe(60);
    // every improved elite, once, as the uninterrupted run kept them (the evolution film's input)
    expect(readFileSync(join(dir, 'elites.jsonl'), 'utf8')).toBe(readFileSync(join(cwd, 'full', 'elites.jsonl'), 'utf8'));
    expect(readFileSync(join(dir, 'elites.jsonl'), 'utf8').split('\n').filter(Boolean).length).toBeGreaterThan(1);
  });

  // Every optimizer beyond the GA, through the same kills, with a budget of
  // evaluations instead of generations. MAP-Elites' archive.json must come
  // out byte for byte too.
  it.each([
    ['cmaes', ['--preset', 'mudfish', '--optimizer', 'cmaes', '--evaluations', '520', '--seed', '4', '--quiet']],
    ['map-elites', ['--preset', 'mudfish', '--optimizer', 'map-elites', '--evaluations', '700', '--seed', '4', '--quiet']],
    // a closed-loop controller's own gene table through the same kills
    ['cmaes', ['--preset', 'mudfish', '--optimizer', 'cmaes', '--controller', 'neural', '--steps', '300', '--evaluations', '400', '--seed', '4', '--quiet']],
  ])('resumes a %s run to its uninterrupted result after SIGKILLs', async (optimizer, args) => {
    // without node-canvas a MAP-Elites run says, in one line, that it skipped its pictures: that is all it may say
    const said = (stderr) => stderr.split('\n').filter((l) => l && !/^note: skipped archive\.png and gallery\.gif: rendering needs node-canvas/.test(l)).join('\n');
    const cwd = mkdtempSync(join(tmpdir(), `skelevo-resume-${optimizer}-`));
    const full = spawnSync(process.execPath, [BIN, 'evolve', ...args, '--workers', '1', '--out', 'full'], { cwd, encoding: 'utf8' });
    expect(said(full.stderr)).toBe('');
    expect(full.status).toBe(0);
    const total = lines(join(cwd, 'full'));
    const dir = join(cwd, 'cut');
    const killed = [];
    let r = await runAndKill([...args, '--workers', '1', '--out', 'cut'], cwd, dir, Math.floor(total / 3));
    killed.push(r.signal);
    r = await runAndKill(['--resume', 'cut', '--quiet', '--workers', '2'], cwd, dir, Math.floor((2 * total) / 3));
    killed.push(r.signal);
    expect(killed.filter((sig) => sig === 'SIGKILL').length).toBeGreaterThanOrEqual(1);
    const last = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'cut', '--quiet', '--workers', '1'], { cwd, encoding: 'utf8' });
    expect(said(last.stderr)).toBe('');
    expect(last.status).toBe(0);
    expect(readFileSync(join(dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(cwd, 'full', 'elite.json'), 'utf8'));
    expect(withoutTimes(dir)).toBe(withoutTimes(join(cwd, 'full')));
    expect(JSON.parse(readFileSync(join(dir, 'elite.json'), 'utf8')).config.optimizer).toBe(optimizer);
    if (optimizer === 'map-elites') {
      expect(readFileSync(join(dir, 'archive.json'), 'utf8')).toBe(readFileSync(join(cwd, 'full', 'archive.json'), 'utf8'));
    }
  });

  it('refuses to resume a directory without a checkpoint, a damaged checkpoint, or on another engine', () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-resume-bad-'));
    const none = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'nothing'], { cwd, encoding: 'utf8' });
    expect(none.status).toBe(2);
    expect(none.stderr).toMatch(/^skelevo: nothing: no checkpoint\.json: nothing to resume/);

    expect(spawnSync(process.execPath, [BIN, 'evolve', '--generations', '2', '--out', 'run', '--quiet', '--workers', '1'], { cwd }).status).toBe(0);
    const other = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'run', '--engine', 'planck'], { cwd, encoding: 'utf8' });
    expect(other.status).toBe(2);
    expect(other.stderr).toMatch(/engine: the run used engine box2d-wasm .* not planck/);

    const file = join(cwd, 'run', 'checkpoint.json');
    const cp = JSON.parse(readFileSync(file, 'utf8'));
    delete cp.integrity; // as written before the integrity hash, which would refuse any edit first
    cp.version = 2;
    cp.state.random = [1, 2, 3];
    writeFileSync(file, JSON.stringify(cp));
    const torn = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'run'], { cwd, encoding: 'utf8' });
    expect(torn.status).toBe(2);
    expect(torn.stderr).toMatch(/checkpoint\.json: state\.random: expected at least 4 items, found an array of 3/);
  });

  it('--force moves an earlier run aside instead of destroying it', () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-force-'));
    expect(spawnSync(process.execPath, [BIN, 'evolve', '--generations', '3', '--out', 'run', '--quiet', '--workers', '1'], { cwd }).status).toBe(0);
    const before = readFileSync(join(cwd, 'run', 'elite.json'), 'utf8');
    const r = spawnSync(process.execPath, [BIN, 'evolve', '--generations', '1', '--seed', '9', '--out', 'run', '--quiet', '--force', '--workers', '1'], { cwd, encoding: 'utf8' });
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/moved the earlier run's files to run\/replaced-1/);
    expect(readFileSync(join(cwd, 'run', 'replaced-1', 'elite.json'), 'utf8')).toBe(before);
  });

  it('resumes from the last checkpoint when checkpoints are written every k > 1 generations', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-resume-every-'));
    const args = ['--preset', 'mudfish', '--generations', '30', '--seed', '8', '--quiet', '--workers', '1'];
    expect(spawnSync(process.execPath, [BIN, 'evolve', ...args, '--out', 'full'], { cwd }).status).toBe(0);
    const dir = join(cwd, 'cut');
    await runAndKill([...args, '--out', 'cut', '--checkpoint-every', '7'], cwd, dir, 17);
    const cp = JSON.parse(readFileSync(join(dir, 'checkpoint.json'), 'utf8'));
    expect(cp.state.generation % 7).toBe(0); // written only every 7th generation
    expect(lines(dir)).toBeGreaterThan(cp.generationsWritten); // lines past it, to be recomputed
    const r = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'cut', '--quiet', '--workers', '1'], { cwd, encoding: 'utf8' });
    expect(r.status).toBe(0);
    expect(readFileSync(join(dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(cwd, 'full', 'elite.json'), 'utf8'));
    expect(withoutTimes(dir)).toBe(withoutTimes(join(cwd, 'full')));
  });

  it('resumes a run made with a custom adapter module from the module the user names, never from the one the run recorded', () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-resume-custom-'));
    const adapter = fileURLToPath(new URL('../../fixtures/renamed-adapter.js', import.meta.url));
    const args = ['--preset', 'mudfish', '--seed', '2', '--quiet', '--workers', '1'];
    expect(spawnSync(process.execPath, [BIN, 'evolve', ...args, '--generations', '6', '--engine', adapter, '--out', 'full'], { cwd }).status).toBe(0);
    expect(spawnSync(process.execPath, [BIN, 'evolve', ...args, '--generations', '3', '--engine', adapter, '--out', 'part'], { cwd }).status).toBe(0);
    // the recorded module is a hint in the message, not something resume imports
    const asked = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'part', '--generations', '6', '--quiet', '--workers', '1'], { cwd, encoding: 'utf8' });
    expect(asked.status).toBe(2);
    expect(asked.stderr).toMatch(/^skelevo: part\/checkpoint\.json: engine: the run used engine "renamed", which is not built in: give its adapter module \(--engine PATH\) \(the run recorded "file:.*renamed-adapter\.js"; skelevo never loads code named in a file\)\n$/);
    const r = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'part', '--generations', '6', '--quiet', '--workers', '1', '--engine', adapter], { cwd, encoding: 'utf8' });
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
    const lost = spawnSync(process.execPath, [BIN, 'evolve', '--resume', 'part', '--generations', '8', '--quiet', '--workers', '1'], { cwd, encoding: 'utf8' });
    expect(lost.status).toBe(2);
    expect(lost.stderr).toBe('skelevo: part/checkpoint.json: engine: the run used engine "renamed", which is not built in: give its adapter module (--engine PATH)\n');
  });
});
