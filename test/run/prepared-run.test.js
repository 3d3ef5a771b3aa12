// A run's options are resolved once: resolveConfig checks what the user gave
// where the run is prepared, and the Node run, the core's evolution, the
// optimizer, the controller and the elite's files take that frozen result as
// it is. Counted by watching the one checker every resolution goes through
// (lib/support/options.js) over a real run.
import { describe, it, expect, vi } from 'vitest';
import { mkdtempSync } from 'node:fs';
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
    await runEvolution({ model: loadPreset('mudfish'), config: { generations: 3, controller: 'cpg', optimizer: 'cmaes', maxSteps: 120 }, outDir: out, workers: 1, engine: 'box2d-wasm' });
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
    await expect(runEvolution({ run, config: { seed: 2 } })).rejects.toMatchObject({ path: 'config', message: expect.stringMatching(/^is part of the prepared run/) });
    await expect(runEvolution({ run: { ...run } })).rejects.toMatchObject({ path: 'run', message: 'expected a run from prepareRun()' });
    await expect(prepareRun({ preset: 'mudfish', skeleton: 'x.json' })).rejects.toMatchObject({ path: 'skeleton' });
  });
});
