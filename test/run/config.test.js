import { describe, it, expect } from 'vitest';
import { resolveConfig, DEFAULT_CONFIG } from '../../lib/run/config.js';
import { limitsFor } from '../../lib/support/limits.js';

describe('run configuration', () => {
  it("defaults to the report's numbers: population 20, mutation 0.35, one elite, 20 s at 60 Hz", () => {
    expect(DEFAULT_CONFIG).toMatchObject({
      populationSize: 20, mutationRate: 0.35, elites: 1, crossoverRate: 1,
      timeStep: 1 / 60, velocityIterations: 8, positionIterations: 3, maxSteps: 1200,
    });
    expect(DEFAULT_CONFIG.fitnessWeights).toEqual({ goal: 100000, backtrack: 0.25, headContact: 5000, time: 0.01 });
  });

  it('merges options over the defaults, fitness weights one by one', () => {
    const c = resolveConfig({ seed: 9, fitnessWeights: { time: 0 } });
    expect(c.seed).toBe(9);
    expect(c.populationSize).toBe(20);
    expect(c.fitnessWeights).toEqual({ goal: 100000, backtrack: 0.25, headContact: 5000, time: 0 });
  });

  it('rejects each bad value with its field, what was expected and what was found', () => {
    const err = (o) => { try { resolveConfig(o, { file: 'c.json' }); } catch (e) { return String(e); } return null; };
    expect(err({ populationSize: 1 })).toBe('c.json: populationSize: expected an integer in [2, 100000], found 1');
    expect(err({ mutationRate: -0.1 })).toBe('c.json: mutationRate: expected a number in [0, 1], found -0.1');
    expect(err({ seed: 'x' })).toBe('c.json: seed: expected an integer in [0, 4294967295], found "x"');
    expect(err({ fitnessWeights: { goal: 0 } })).toBe('c.json: fitnessWeights.goal: expected a number in (0, 1000000000000], found 0');
    expect(err({ stopAtGoal: 'yes' })).toBe('c.json: stopAtGoal: expected true or false, found "yes"');
    expect(err({ mutation: 0.3 })).toMatch(/^c\.json: mutation: unknown option \(known: seed, /);
    expect(err({ populationSize: 5, elites: 5 })).toBe('c.json: elites: expected fewer elites than the population (5), found 5');
  });
});

describe('run configuration: optimizers and the evaluation budget', () => {
  it('records the optimizer (the GA by default) and fills the chosen one\'s settings, and only its', () => {
    expect(resolveConfig({}).optimizer).toBe('ga');
    expect(resolveConfig({}).cmaes).toBeUndefined();
    const c = resolveConfig({ optimizer: 'cmaes', cmaes: { sigma0: 2 } });
    expect(c.cmaes).toMatchObject({ sigma0: 2, restarts: 9, populationGrowth: 2, active: true });
    expect(c.cmaes.populationSize).toBeUndefined(); // derived from the creature: 4 + ⌊3 ln n⌋
    expect(resolveConfig(c)).toEqual(c); // a resolved config resolves to itself (elite.json, checkpoint.json)
  });

  it("refuses the GA's settings for a run of another optimizer, as it refuses another optimizer's, and keeps the GA's defaults that every config.json records", () => {
    for (const optimizer of ['cmaes', 'map-elites']) {
      for (const [k, v] of [['mutationRate', 0.9], ['elites', 3], ['crossoverRate', 0.5], ['selection', 'tournament']]) {
        expect(() => resolveConfig({ optimizer, [k]: v })).toThrow(expect.objectContaining({ path: k, message: expect.stringContaining(`a setting of the GA, which this run does not use (its optimizer is "${optimizer}")`) }));
      }
      const c = resolveConfig({ optimizer });
      expect(resolveConfig(c)).toEqual(c);
    }
    expect(resolveConfig({ mutationRate: 0.9, selection: 'tournament' })).toMatchObject({ mutationRate: 0.9, selection: 'tournament' });
  });

  it('takes a budget alone as the only limit, and keeps an explicit generation limit', () => {
    expect(resolveConfig({ evaluations: 6000 })).toMatchObject({ evaluations: 6000, generations: 6000 });
    expect(resolveConfig({ evaluations: 6000, generations: 50 })).toMatchObject({ evaluations: 6000, generations: 50 });
    expect(resolveConfig({}).evaluations).toBeUndefined();
    expect(() => resolveConfig({ evaluations: 0 })).toThrow(expect.objectContaining({ path: 'evaluations' }));
  });
});

describe('run configuration: a misspelt key', () => {
  it('is refused with the known keys and the one it was likely meant to be, nested ones too', () => {
    const message = (o) => { try { resolveConfig(o); } catch (e) { return e.message; } return 'no error'; };
    expect(message({ mutationrate: 0.2 })).toMatch(/^unknown option \(known: seed, .*; did you mean "mutationRate"\?\)$/);
    expect(message({ controller: 'cpg', cpg: { servogain: 1 } })).toMatch(/; did you mean "servoGain"\?\)$/);
    // nothing near: no guess; a huge key: no guess, and no time spent on one
    expect(message({ zzzzzz: 1 })).toMatch(/^unknown option \(known: [^;]*\)$/);
    expect(message({ [`m${'u'.repeat(200000)}`]: 1 })).toMatch(/^unknown option \(known: [^;]*\)$/);
  });
});

describe("run configuration: a fitness profile of one's own", () => {
  const refusal = (options, where) => { try { resolveConfig(options, { file: 'c.json', ...where }); } catch (e) { return String(e); } return null; };
  it('refuses weights past the limit, which made a run whose own files its resume refused, and a name longer than a name may be', () => {
    expect(refusal({ fitness: { name: 'mine', terms: { progress: 1e308 } } })).toBe("c.json: fitness.terms.progress: expected a weight in [0, 1e12] (skelevo's limit), found 1e308");
    expect(refusal({ fitness: { name: 'mine', terms: { progress: 1.7e308, goal: 1 } } })).toBe("c.json: fitness.terms.progress: expected a weight in [0, 1e12] (skelevo's limit), found 1.7e308");
    expect(refusal({ fitness: { name: 'x'.repeat(5_000_000), terms: { progress: 1 } } })).toBe("c.json: fitness.name: expected at most 1000 characters (skelevo's limit), found 5000000");
    expect(refusal({ fitness: { name: 'x'.repeat(201), terms: { progress: 1 } } }, { limits: limitsFor('studio') })).toBe("c.json: fitness.name: expected at most 200 characters (the studio's limit), found 201");
    expect(resolveConfig({ fitness: { name: 'mine', terms: { progress: 1e12 } } }).fitness).toMatchObject({ name: 'mine' });
  });
});
