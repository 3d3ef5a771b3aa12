import { describe, it, expect } from 'vitest';
import { GAIT_MEASURES, gaitDescriptor } from '../../lib/gait/descriptors.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { loadPreset, loadEngine } from '../../lib/index.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { randomChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../lib/support/random.js';

const gait = { upright: 0.8, maxTilt: 540, speed: 1, stepsToGoal: null, costOfTransport: null, dutyFactors: { a: 0.5, b: 1 }, period: null };
const model = /** @type {any} */ ({ bones: [{}, {}, {}, {}] });

describe('gait descriptors', () => {
  it('are shares in [0, 1]: upright as measured, contact over every bone, tilt over a full turn (capped)', () => {
    expect(gaitDescriptor(['upright', 'contact', 'tilt'], gait, model)).toEqual([0.8, 1.5 / 4, 1]);
    expect(GAIT_MEASURES.tilt.measure({ ...gait, maxTilt: 90 }, model)).toBe(0.25);
  });

  it('leave NaN for a name that is not a gait measure, for the main thread to fill', () => {
    expect(gaitDescriptor(['time', 'upright'], gait, model)).toEqual([NaN, 0.8]);
  });

  it('are measured during a real simulation, without changing its fitness', async () => {
    const engine = await loadEngine();
    const human = loadPreset('human');
    const random = createRandom(3);
    const c = randomChromosome(human.joints.length, random);
    const config = resolveConfig({ optimizer: 'map-elites', seed: 1 });
    const sim = simulationOptions(config);
    expect(sim.descriptor).toEqual(['upright', 'tilt']);
    const plain = simulate(engine, human, c, simulationOptions(resolveConfig({ seed: 1 })));
    const described = simulate(engine, human, c, sim);
    const withGait = simulate(engine, human, c, { ...simulationOptions(resolveConfig({ seed: 1 })), gait: true });
    expect(described.fitness).toEqual(plain.fitness);
    expect(described.descriptor).toEqual(gaitDescriptor(['upright', 'tilt'], /** @type {any} */ (withGait.gait), human));
    described.descriptor.forEach((d) => { expect(d).toBeGreaterThanOrEqual(0); expect(d).toBeLessThanOrEqual(1); });
  });
});
