// One suite over every registered optimizer as a run builds it (evosax's
// conftest pattern): the same seed asks for the same chromosomes, a state
// survives JSON and continues exactly, misuse of ask/tell is refused, and
// each converges on a sphere in the gene space of a real creature's
// chromosome. The registry on its own, blind to creatures, is
// test/optimizers/optimizers.test.js.
import { describe, it, expect } from 'vitest';
import { OPTIMIZERS, OPTIMIZER_NAMES } from '../../lib/optimizers/index.js';
import { createRunOptimizer, stateEvaluations } from '../../lib/run/optimizer.js';
import { genesFor } from '../../lib/controllers/open-loop/genes.js';
import { resolveConfig } from '../../lib/run/config.js';
import { createRandom, fromState } from '../../lib/support/random.js';
import { validateChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { symmetricEigen } from '../../lib/node/engines/eigen.js';

const JOINTS = 3;
const genes = genesFor(JOINTS);
// A known optimum inside every range: the sphere is the mean squared
// distance to it, each gene scaled by its range (so a random chromosome
// scores about −0.17 and the optimum 0).
const target = genes.map((g) => (g.kind === 'real' ? g.min + 0.37 * (g.max - g.min) : Math.round(g.min + 0.6 * (g.max - g.min))));
const sphere = (c) => -c.reduce((a, v, i) => a + ((v - target[i]) / (genes[i].max - genes[i].min)) ** 2, 0) / c.length;
// MAP-Elites places individuals by their first two genes.
const details = (cs) => cs.map((c) => ({ fitness: { total: sphere(c) }, steps: 1, goalReached: false, headTouched: false, descriptor: [c[0] / 3, -c[1] / 3] }));

const configFor = (name, extra = {}) => resolveConfig({
  optimizer: name,
  ...(name === 'map-elites' ? { mapElites: { descriptor: { names: ['time', 'drive'], bins: [5, 5] }, initialEvaluations: 40 } } : {}),
  ...extra,
});
const make = (name, { seed = 1, state, config = configFor(name) } = {}) => createRunOptimizer({
  config, jointCount: JOINTS, eigen: symmetricEigen, state,
  random: state ? fromState(state.random) : createRandom(seed),
});

/** Runs `generations` ask/tell rounds on the sphere; returns every ask. */
function drive(opt, generations) {
  const asked = [];
  for (let g = 0; g < generations; g++) {
    const cs = opt.ask();
    asked.push(cs);
    opt.tell(cs.map(sphere), details(cs));
  }
  return asked;
}

describe('the optimizer registry, as runs use it', () => {
  it('needs an eigensolver for CMA-ES, and says where to get one', () => {
    expect(() => createRunOptimizer({ config: configFor('cmaes'), jointCount: JOINTS, random: createRandom(1) }))
      .toThrow(expect.objectContaining({ path: 'eigen', message: expect.stringMatching(/CMA-ES needs a symmetric eigensolver/) }));
  });

  it('registers the GA, CMA-ES and MAP-Elites, and the run configuration accepts exactly these', () => {
    expect(OPTIMIZER_NAMES).toEqual(['ga', 'cmaes', 'map-elites']);
    for (const name of OPTIMIZER_NAMES) expect(resolveConfig({ optimizer: name }).optimizer).toBe(name);
    expect(() => resolveConfig({ optimizer: 'pso' })).toThrow(expect.objectContaining({ path: 'optimizer', message: 'expected one of "ga", "cmaes", "map-elites", found "pso"' }));
  });
});

describe.each(OPTIMIZER_NAMES)('optimizer %s', (name) => {
  it('asks for valid chromosomes of the creature', () => {
    const opt = make(name);
    expect(opt.name).toBe(name);
    for (const cs of drive(opt, 4)) for (const c of cs) validateChromosome(c, JOINTS);
    expect(opt.generation).toBe(4);
    expect(opt.elites[0].score).toBe(Math.max(...opt.elites.map((e) => e.score)));
  });

  it('counts what it was told: evaluations is the sum of the asks, and a saved state says as much', () => {
    const opt = make(name);
    const asked = drive(opt, 5);
    expect(opt.evaluations).toBe(asked.reduce((a, cs) => a + cs.length, 0));
    expect(stateEvaluations(configFor(name), JSON.parse(JSON.stringify(opt.getState())))).toBe(opt.evaluations);
    expect(stateEvaluations(configFor(name), make(name).getState())).toBe(0);
  });

  it('asks for the same chromosomes from the same seed, and for others from another', () => {
    expect(drive(make(name, { seed: 7 }), 6)).toEqual(drive(make(name, { seed: 7 }), 6));
    expect(drive(make(name, { seed: 8 }), 1)).not.toEqual(drive(make(name, { seed: 7 }), 1));
  });

  it('continues exactly from a state that went through JSON', () => {
    const a = make(name, { seed: 3 });
    drive(a, 7);
    const saved = JSON.parse(JSON.stringify(a.getState()));
    const b = make(name, { state: saved });
    expect(b.generation).toBe(a.generation);
    expect(b.evaluations).toBe(a.evaluations);
    expect(drive(b, 6)).toEqual(drive(a, 6));
    expect(JSON.stringify(b.getState())).toBe(JSON.stringify(a.getState()));
  });

  it('refuses misuse: tell before ask, ask twice, the wrong number of scores, a state mid-generation', () => {
    const opt = make(name);
    expect(() => opt.tell([1])).toThrow(/tell\(\) called without ask\(\)/);
    const cs = opt.ask();
    expect(() => opt.ask()).toThrow(/ask\(\) called twice without tell\(\)/);
    expect(() => opt.getState()).toThrow(/getState\(\) between ask\(\) and tell\(\)/);
    expect(() => opt.tell([...cs.map(sphere), 0])).toThrow(new RegExp(`tell\\(\\) expected ${cs.length} scores, got ${cs.length + 1}`));
  });

  it('draws nothing for a refused ask: a run that misused it goes on as one that did not', () => {
    const misused = make(name);
    const clean = make(name);
    for (const opt of [misused, clean]) {
      const cs = opt.ask();
      if (opt === misused) expect(() => opt.ask()).toThrow(/called twice/);
      opt.tell(cs.map(sphere), details(cs));
    }
    expect(misused.ask()).toEqual(clean.ask());
  });

  it('refuses an unknown setting, naming it', () => {
    const key = OPTIMIZERS[name].settingsKey;
    if (!key) {
      expect(() => resolveConfig({ optimizer: name, mutationrate: 0.2 })).toThrow(expect.objectContaining({ path: 'mutationrate' }));
      return;
    }
    expect(() => resolveConfig({ optimizer: name, [key]: { sigma: 2 } })).toThrow(expect.objectContaining({ path: `${key}.sigma` }));
    // and settings for another optimizer than the run's
    const other = OPTIMIZER_NAMES.find((n) => n !== name);
    expect(() => resolveConfig({ optimizer: other, [key]: {} })).toThrow(expect.objectContaining({ path: key, message: expect.stringMatching(/settings of an optimizer this run does not use/) }));
  });

  // How close each gets in 4,000 evaluations, from a first best of −0.06 to
  // −0.12 (measured over seeds 1–3: GA −0.019 to −0.024, CMA-ES −0.00002 or
  // better, MAP-Elites −0.0013 to −0.0017). The GA's uniform resampling
  // cannot fine-tune a gene, the report's known weakness; it still closes
  // most of the gap.
  const SPHERE_TARGET = { ga: -0.03, cmaes: -1e-4, 'map-elites': -0.005 };

  it('converges on a sphere in the gene space of a 3-joint creature (4,000 evaluations)', () => {
    const opt = make(name, { seed: 2 });
    const first = opt.ask();
    const start = Math.max(...first.map(sphere));
    opt.tell(first.map(sphere), details(first));
    while (opt.evaluations < 4000) {
      const cs = opt.ask();
      opt.tell(cs.map(sphere), details(cs));
    }
    expect(start).toBeLessThan(-0.05);
    expect(opt.elites[0].score).toBeGreaterThan(SPHERE_TARGET[name]);
  });
});
