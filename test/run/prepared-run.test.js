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
vi.mock('../../lib/support/options.js', async (importOriginal) => {
  const real = await importOriginal();
  return { ...real, checkOptions: (rules, defaults, options, where) => { calls.push({ defaults, prefix: where?.prefix ?? '' }); return real.checkOptions(rules, defaults, options, where); } };
});

const { runEvolution } = await import('../../lib/node/runs/run.js');
const { loadPreset } = await import('../../lib/node/runs/presets.js');
const { DEFAULT_CONFIG, resolveConfig } = await import('../../lib/run/config.js');

describe('one prepared run', () => {
  it('resolves a 3-generation cpg CMA-ES run\'s config once, and its controller\'s settings once', async () => {
    calls.length = 0;
    const out = join(mkdtempSync(join(tmpdir(), 'skelevo-prepared-')), 'run');
    await runEvolution({ model: loadPreset('mudfish'), config: { generations: 3, controller: 'cpg', optimizer: 'cmaes', maxSteps: 120 }, outDir: out, workers: 1 });
    expect(calls.filter((c) => c.defaults === DEFAULT_CONFIG)).toHaveLength(1);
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
});
