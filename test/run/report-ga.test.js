import { describe, it, expect } from 'vitest';
import { createGeneticAlgorithm } from '../../lib/run/report-ga.js';
import { createGeneticAlgorithm as createGaOverGenes } from '../../lib/optimizers/ga/genetic-algorithm.js';
import { genesFor } from '../../lib/controllers/open-loop/genes.js';
import { createRandom } from '../../lib/support/random.js';

describe("the report's GA for a creature (the public createGeneticAlgorithm)", () => {
  it('takes a joint count for the open loop’s table, and then draws and breeds exactly as the GA over that table', () => {
    const run = (ga) => {
      const first = ga.ask();
      ga.tell(first.map((c) => c.reduce((a, b) => a + b, 0)));
      return [first, ga.getState(), ga.ask()];
    };
    const byJoints = run(createGeneticAlgorithm({ jointCount: 3, populationSize: 8, random: createRandom(11) }));
    const byGenes = run(createGaOverGenes({ genes: genesFor(3), populationSize: 8, random: createRandom(11) }));
    expect(byJoints).toEqual(byGenes);
    expect(byJoints[0][0]).toHaveLength(21);
  });

  it('passes a gene table through, and asks for a joint count when given neither', () => {
    const genes = [{ name: 'x', min: 0, max: 1, kind: 'real', unit: '', description: '' }];
    expect(createGeneticAlgorithm({ genes, seed: 2 }).ask()[0]).toHaveLength(1);
    expect(() => createGeneticAlgorithm({})).toThrow(expect.objectContaining({ path: 'jointCount', message: 'required option is missing' }));
    expect(() => createGeneticAlgorithm({ jointCount: 0 })).toThrow(expect.objectContaining({ path: 'jointCount' }));
    expect(() => createGeneticAlgorithm({ jointCount: 3, mutationrate: 0.2 })).toThrow(/unknown option/);
  });
});
