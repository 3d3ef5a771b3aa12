// A queue worker's check of a run's settings with an evolving body: the body
// spec is part of the simulation options a valid config implies, and each
// job's chromosomes are checked against the whole table, body genes included.
import { describe, it, expect } from 'vitest';
import { checkRunSettings, checkJobChromosomes } from '../../../lib/node/queue/run-settings.js';
import { resolveConfig, simulationOptions } from '../../../lib/run/config.js';
import { chromosomeGenes } from '../../../lib/run/genes.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { randomGenes } from '../../../lib/genome/chromosome.js';
import { createRandom } from '../../../lib/support/random.js';
import { ChromosomeError } from '../../../lib/support/errors.js';

describe('a queued run with an evolving body', () => {
  const human = loadPreset('human');
  const simulation = simulationOptions(resolveConfig({ body: 'symmetric-proportions', bodyRange: 0.4, controller: 'cpg' }));

  it('is accepted with its body spec, and its chromosomes are checked over the body genes too', () => {
    const run = checkRunSettings({ skeleton: human.document, simulation });
    expect(run.simulation.body).toEqual({ mode: 'symmetric-proportions', range: 0.4 });
    const genes = chromosomeGenes(human, simulation);
    const c = randomGenes(genes, createRandom(1));
    expect(() => checkJobChromosomes([c], run)).not.toThrow();
    const bad = c.slice();
    bad[bad.length - 1] = genes.at(-1).max * 2;
    expect(() => checkJobChromosomes([bad], run)).toThrow(ChromosomeError);
    expect(() => checkJobChromosomes([c.slice(0, c.length - 1)], run)).toThrow(ChromosomeError);
  });

  it('is refused with a body spec no config implies', () => {
    let error;
    try { checkRunSettings({ skeleton: human.document, simulation: { ...simulation, body: { mode: 'proportions', range: 2 } } }); } catch (e) { error = e; }
    expect(String(error)).toBe('bodyRange: expected a number in (0, 0.9], found 2');
  });
});

describe('a queued run of a profile with settings of its own', () => {
  it('carries the locomotion profile\'s seconds, Froude number and joint speed to the worker as the run resolved them', () => {
    const config = resolveConfig({ fitness: 'locomotion', controller: 'cpg', locomotion: { seconds: 3, froude: 0.2 } });
    const simulation = simulationOptions(config);
    const run = checkRunSettings({ skeleton: loadPreset('human').document, simulation });
    expect(run.simulation).toEqual(simulation);
    expect(run.simulation).toMatchObject({ maxSteps: 180, jointSpeed: 2.4, fitnessSettings: { seconds: 3, froude: 0.2 } });
  });
});
