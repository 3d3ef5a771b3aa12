// Limits that agree with each other: what a run within the limits saves to
// resume from is a file its resume reads (checkpoint.json and a MAP-Elites
// run's archive.json, bounded before the run starts, from above), and no
// file skelevo reads whole may be larger than one string can hold.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { checkRunLimits } from '../../lib/run/run-limits.js';
import { resolveConfig } from '../../lib/run/config.js';
import { LIMITS, LIMIT_PROFILES, LIBRARY_LIMITS } from '../../lib/support/limits.js';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { ConfigError } from '../../lib/support/errors.js';

/** V8's longest string: a text limit above it is one the reader cannot hold. */
const V8_STRING = 2 ** 29 - 24;

describe('limits that agree', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it("keeps every bound on bytes read whole under V8's longest string", () => {
    for (const [name, l] of Object.entries(LIMITS)) {
      if (l.unit !== 'bytes') continue;
      for (const p of LIMIT_PROFILES) if (typeof l[p] === 'number') expect(l[p], `${name}: ${p}`).toBeLessThan(V8_STRING);
    }
  });

  it.each([
    ['the GA', 'spider', { populationSize: 40, generations: 2, elites: 3, fitness: 'natural' }],
    ['CMA-ES', 'spider', { optimizer: 'cmaes', evaluations: 40 }],
    ['MAP-Elites', 'mudfish', { optimizer: 'map-elites', evaluations: 300 }],
  ])('bounds what %s saves from above, before the run starts', async (_, preset, options) => {
    const model = loadPreset(preset);
    const config = resolveConfig({ seed: 2, maxSteps: 120, ...options });
    const outDir = join(mkdtempSync(join(tmpdir(), 'skelevo-saved-')), 'run');
    await runEvolution({ run: await prepareRun({ model, engine, config, outDir }), workers: 1, archiveMedia: false });
    const files = ['checkpoint.json', ...(options.optimizer === 'map-elites' ? ['archive.json'] : [])];
    const written = Math.max(...files.map((f) => statSync(join(outDir, f)).size));
    // the bound refuses a limit just under what the run wrote: it is at least that
    expect(() => checkRunLimits(model, config, { limits: { ...LIBRARY_LIMITS, checkpointBytes: written - 1 } })).toThrow(ConfigError);
    expect(() => checkRunLimits(model, config)).not.toThrow();
  }, 60_000);

  it('refuses, before it starts, a run whose checkpoint its resume would refuse, naming what makes it large', () => {
    const model = loadPreset('spider');
    let error;
    try { checkRunLimits(model, resolveConfig({ populationSize: 100_000, elites: 99_999 }), { file: 'c.json' }); } catch (e) { error = String(e); }
    expect(error).toMatch(/^c\.json: populationSize: expected what a run saves to resume from at most 256 MiB, what resume reads \(skelevo's limit\): this run's checkpoint\.json could reach \d+ MiB \(199999 individuals of 70 genes\): lower the population, or the genes per individual$/);
    // the population limit itself, with the genes of the smallest preset, is a run its resume reads
    expect(() => checkRunLimits(loadPreset('mudfish'), resolveConfig({ populationSize: LIBRARY_LIMITS.populationSize }))).not.toThrow();
  });
});

describe('limits an optimizer declares', () => {
  const refusal = (config, limits) => { try { checkRunLimits(loadPreset('spider'), resolveConfig(config), { file: 'c.json', limits: { ...LIBRARY_LIMITS, ...limits } }); } catch (e) { return String(e); } return null; };

  it("bounds CMA-ES's genes, whose covariance is n × n, and points to the optimizers without that bound", () => {
    expect(refusal({ optimizer: 'cmaes' }, { cmaesDimension: 10 }))
      .toMatch(/^c\.json: optimizer: expected at most 10 genes per individual with CMA-ES \(.+\), found 70 \(its covariance is 70 × 70\): use the GA or MAP-Elites$/);
    expect(refusal({ optimizer: 'ga' }, { cmaesDimension: 10 })).toBeNull();
  });

  it("counts CMA-ES's generations at their largest, after every IPOP restart, and says so", () => {
    // 70 genes: a first λ of 4 + ⌊3 ln 70⌋ = 16, doubled by each of 9 restarts
    expect(refusal({ optimizer: 'cmaes', maxSteps: 100 }, { stepsPerGeneration: 100 * 16 * 2 ** 9 - 1 }))
      .toMatch(/^c\.json: cmaes\.restarts: expected steps a generation at most .+, found 100 steps an evaluation × 8,?192 individuals \(CMA-ES's largest population, 16 × 2\^9 after its restarts\) = 819,?200$/);
    expect(refusal({ optimizer: 'cmaes', maxSteps: 100 }, { stepsPerGeneration: 100 * 16 * 2 ** 9 })).toBeNull();
    expect(refusal({ optimizer: 'map-elites', maxSteps: 100, populationSize: 30 }, { stepsPerGeneration: 2999 }))
      .toMatch(/^c\.json: populationSize: expected steps a generation at most .+, found 100 steps an evaluation × 30 individuals = 3,?000$/);
  });
});
