// A run's options are resolved once: resolveConfig checks what the user gave
// where the run is prepared, and the Node run, the core's evolution, the
// optimizer, the controller and the elite's files take that frozen result as
// it is. Counted by watching the one checker every resolution goes through
// (lib/support/options.js) over a real run.
import { describe, it, expect, vi } from 'vitest';
import { mkdtempSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const calls = vi.hoisted(() => []);
const checks = vi.hoisted(() => ({ ground: 0, loads: 0 }));
vi.mock('../../lib/support/options.js', async (importOriginal) => {
  const real = await importOriginal();
  return { ...real, checkOptions: (rules, defaults, options, where) => { calls.push({ defaults, prefix: where?.prefix ?? '' }); return real.checkOptions(rules, defaults, options, where); } };
});
// the creature's ground against the config, and the engine's module loaded and started
vi.mock('../../lib/fitness/tasks.js', async (importOriginal) => {
  const real = await importOriginal();
  return { ...real, checkRunGround: (...a) => { checks.ground += 1; return real.checkRunGround(...a); } };
});
// every call of resolveConfig, and whether it was given a config to resolve or one already resolved
const resolves = vi.hoisted(() => []);
vi.mock('../../lib/run/config.js', async (importOriginal) => {
  const real = await importOriginal();
  const { isResolvedConfig } = await import('../../lib/support/resolved.js');
  return { ...real, resolveConfig: (given, where) => { resolves.push(isResolvedConfig(given) ? 'resolved' : 'given'); return real.resolveConfig(given, where); } };
});
vi.mock('../../lib/node/engines/engine-loader.js', async (importOriginal) => {
  const real = await importOriginal();
  return { ...real, loadEngine: (spec, ...a) => { if (typeof spec === 'string') checks.loads += 1; return real.loadEngine(spec, ...a); } };
});

const { runEvolution } = await import('../../lib/node/runs/run.js');
const { prepareRun, isPreparedRun } = await import('../../lib/node/runs/prepare.js');
const { loadPreset } = await import('../../lib/node/runs/presets.js');
const { DEFAULT_CONFIG, resolveConfig } = await import('../../lib/run/config.js');

describe('one prepared run', () => {
  it('resolves a 3-generation cpg CMA-ES run\'s config once, and its controller\'s settings once', async () => {
    calls.length = 0;
    Object.assign(checks, { ground: 0, loads: 0 });
    const out = join(mkdtempSync(join(tmpdir(), 'skelevo-prepared-')), 'run');
    await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), config: { generations: 3, controller: 'cpg', optimizer: 'cmaes', maxSteps: 120 }, outDir: out, engine: 'box2d-wasm' }), workers: 1 });
    expect(calls.filter((c) => c.defaults === DEFAULT_CONFIG)).toHaveLength(1);
    expect(checks).toEqual({ ground: 1, loads: 1 });
    expect(calls.filter((c) => c.prefix === 'cpg.')).toHaveLength(1);
    expect(calls.filter((c) => c.prefix === 'cmaes.')).toHaveLength(1);
  });

  it('gives a frozen config, which resolves to itself without a second check', () => {
    const c = resolveConfig({ controller: 'cpg' });
    expect(Object.isFrozen(c) && Object.isFrozen(c.cpg) && Object.isFrozen(c.fitnessWeights)).toBe(true);
    calls.length = 0;
    expect(resolveConfig(c)).toBe(c);
    expect(calls).toHaveLength(0);
  });

  it('is one frozen description a run takes whole: prepared once, run as it is, and a run given it takes none of its parts again', async () => {
    calls.length = 0;
    Object.assign(checks, { ground: 0, loads: 0 });
    const out = join(mkdtempSync(join(tmpdir(), 'skelevo-prepared-')), 'run');
    const run = await prepareRun({ preset: 'mudfish', terrain: { kind: 'hills', seed: 3 }, config: { generations: 2, populationSize: 4, maxSteps: 60 }, outDir: out });
    expect(isPreparedRun(run) && Object.isFrozen(run) && Object.isFrozen(run.config)).toBe(true);
    expect(run.model.world.terrain).toMatchObject({ kind: 'hills', seed: 3 });
    const r = await runEvolution({ run, workers: 1 });
    expect(r.generations).toBe(2);
    expect(calls.filter((c) => c.defaults === DEFAULT_CONFIG)).toHaveLength(1);
    expect(checks).toEqual({ ground: 1, loads: 1 });
    await expect(runEvolution({ run, config: { seed: 2 } })).rejects.toMatchObject({ path: 'config', message: expect.stringMatching(/^is part of a run request: give it to prepareRun\(\)/) });
    await expect(runEvolution({ run: { ...run } })).rejects.toMatchObject({ path: 'run', message: 'expected a run from prepareRun()' });
    await expect(prepareRun({ preset: 'mudfish', skeleton: 'x.json' })).rejects.toMatchObject({ path: 'skeleton' });
  });

  it('is the only door: a run\'s parts given to runEvolution are refused with where they go, and a run is required', async () => {
    const out = join(mkdtempSync(join(tmpdir(), 'skelevo-door-')), 'run');
    for (const [parts, path] of [[{ model: loadPreset('mudfish'), outDir: out }, 'model'], [{ outDir: out, resume: true }, 'outDir'], [{ preset: 'mudfish' }, 'preset']]) {
      await expect(runEvolution(/** @type {any} */ (parts))).rejects.toMatchObject({ path, message: 'is part of a run request: give it to prepareRun() and pass its result as runEvolution({ run })' });
    }
    await expect(runEvolution(/** @type {any} */ ({ workers: 1 }))).rejects.toMatchObject({ path: 'run', message: expect.stringMatching(/^required: the run from prepareRun\(\)/) });
    expect(existsSync(out)).toBe(false);
  });

  it('resolves the config in one pass along a run: the Node run, the core loop and the summary take it as resolved', async () => {
    resolves.length = 0;
    const out = join(mkdtempSync(join(tmpdir(), 'skelevo-once-')), 'run');
    const run = await prepareRun({ preset: 'mudfish', config: { generations: 2, populationSize: 4, maxSteps: 60 }, outDir: out, engine: 'box2d-wasm' });
    expect(resolves).toEqual(['given']);
    await runEvolution({ run, workers: 1 });
    expect(resolves).toEqual(['given']);
    // a resume reads its checkpoint and elite.json (each document resolves its own config) and
    // resolves the raised limit once; the run itself resolves none
    resolves.length = 0;
    const resumed = await prepareRun({ resume: out, config: { generations: 3 } });
    expect(resolves).toEqual(['given', 'given', 'given']);
    await runEvolution({ run: resumed, workers: 1 });
    expect(resolves).toHaveLength(3);
  });

  it('holds resume\'s rules: a run to resume by its directory, and nothing it keeps of its own given again', async () => {
    const out = join(mkdtempSync(join(tmpdir(), 'skelevo-resume-rules-')), 'run');
    await runEvolution({ run: await prepareRun({ preset: 'mudfish', config: { generations: 1, populationSize: 4, maxSteps: 60 }, outDir: out }), workers: 1 });
    const byDir = await prepareRun({ resume: out, config: { generations: 2 } });
    const byFlag = await prepareRun({ resume: true, outDir: out, config: { generations: 2 } });
    expect([byDir.outDir, byDir.resume?.checkpoint.doc.generationsWritten, byDir.config]).toEqual([out, 1, byFlag.config]);
    const refusals = [
      [{ resume: out, outDir: 'elsewhere' }, 'outDir', 'cannot be combined with resume: a resumed run keeps its own directory'],
      [{ resume: out, preset: 'spider' }, 'preset', 'cannot be combined with resume: a resumed run keeps its own skeleton, terrain and directory'],
      [{ resume: out, terrain: { seed: 3 } }, 'terrainSeed', 'cannot be combined with resume: a resumed run keeps its own skeleton, terrain and directory'],
      [{ resume: out, terrain: { kind: 'hills' } }, 'terrain', 'cannot be combined with resume: a resumed run keeps its own skeleton, terrain and directory'],
      [{ resume: out, force: true }, 'force', 'cannot be combined with resume: a resumed run keeps its own files (force starts over, resume continues)'],
      [{ resume: out, config: { seed: 4 } }, 'seed', 'cannot be changed on resume: a resumed run keeps its own settings (only generations, evaluations may change)'],
      [{ resume: 5 }, 'resume', 'expected true or the directory of the run to resume, found 5'],
      [{ resume: true }, 'outDir', 'give the directory of the run to resume'],
    ];
    for (const [request, path, message] of refusals) await expect(prepareRun(/** @type {any} */ (request)), path).rejects.toMatchObject({ path, message });
  });
});
