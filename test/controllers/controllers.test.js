// One suite over every registered controller kind (evosax's conftest
// pattern): its gene table is well formed, random chromosomes over it are
// valid and simulate to finite results, the same chromosome gives the same
// bits twice, and the optimizers search its table. Then what each kind
// promises on its own: open-loop is the report's to the bit, the cpg's wave,
// servo, tilt feedback and phase reset, the neural net's size.
import { describe, it, expect, beforeAll } from 'vitest';
import { CONTROLLERS, CONTROLLER_NAMES, controllerGenes, controllerSpec, createControllerFor, validateControllerChromosome } from '../../lib/controllers/index.js';
import { bodyFacts } from '../../lib/creature/body-facts.js';
import { dutyWave, CPG_GENES_PER_JOINT } from '../../lib/controllers/cpg.js';
import { inputCount } from '../../lib/controllers/neural.js';
import { servoSpeed } from '../../lib/controllers/servo.js';
import { naturalTime } from '../../lib/creature/scale.js';
import { randomGenes } from '../../lib/genome/chromosome.js';
import { randomChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { createRunOptimizer } from '../../lib/run/optimizer.js';
import { createRandom } from '../../lib/support/random.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { symmetricEigen } from '../../lib/node/engines/eigen.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

const human = loadPreset('human');
const mudfish = loadPreset('mudfish');
let engine;
beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

const specOf = (kind, settings) => controllerSpec(resolveConfig({ controller: kind, ...(settings ? { [kind]: settings } : {}) }));

describe('the controller registry', () => {
  it('registers open-loop (the default), cpg, neural and simbicon, and the run configuration accepts exactly these', () => {
    expect(CONTROLLER_NAMES).toEqual(['open-loop', 'cpg', 'neural', 'simbicon']);
    expect(resolveConfig({}).controller).toBe('open-loop');
    expect(() => resolveConfig({ controller: 'pid' })).toThrow(expect.objectContaining({ path: 'controller', message: 'expected one of "open-loop", "cpg", "neural", "simbicon", found "pid"' }));
  });

  it('fills in the settings of the run\'s kind and refuses another kind\'s, or a bad one, naming the field', () => {
    expect(resolveConfig({ controller: 'cpg' }).cpg).toEqual(CONTROLLERS.cpg.defaults);
    expect(resolveConfig({ controller: 'neural', neural: { hidden: 2 } }).neural.hidden).toBe(2);
    expect(() => resolveConfig({ controller: 'cpg', neural: { hidden: 2 } })).toThrow(expect.objectContaining({ path: 'neural' }));
    expect(() => resolveConfig({ neural: {} })).toThrow(expect.objectContaining({ path: 'neural', message: expect.stringMatching(/its controller is "open-loop"/) }));
    expect(() => resolveConfig({ controller: 'neural', neural: { hidden: -1 } })).toThrow(expect.objectContaining({ path: 'neural.hidden' }));
    expect(() => resolveConfig({ controller: 'cpg', cpg: { servogain: 3 } })).toThrow(expect.objectContaining({ path: 'cpg.servogain', message: expect.stringMatching(/unknown option/) }));
  });

  it('refuses a reset bone the creature does not have, when the genes are made', () => {
    expect(() => controllerGenes(human, specOf('cpg', { resetBone: 'tail' }), bodyFacts(human))).toThrow(expect.objectContaining({ path: 'cpg.resetBone', message: expect.stringMatching(/unknown bone "tail"/) }));
  });

  it('adds nothing to the simulation options of the report\'s controller', () => {
    expect(simulationOptions(resolveConfig({}))).not.toHaveProperty('controller');
    expect(simulationOptions(resolveConfig({ controller: 'cpg' })).controller).toEqual({ kind: 'cpg', settings: CONTROLLERS.cpg.defaults });
  });
});

describe.each(CONTROLLER_NAMES)('controller %s', (kind) => {
  const spec = specOf(kind);
  const genes = controllerGenes(human, spec, bodyFacts(human));

  it('has a well-formed gene table: named, min < max, real or integer', () => {
    expect(genes.length).toBeGreaterThan(human.joints.length);
    for (const g of genes) {
      expect(typeof g.name).toBe('string');
      expect(g.min).toBeLessThan(g.max);
      expect(['real', 'integer', 'boolean']).toContain(g.kind);
    }
  });

  it('simulates random chromosomes over its table to finite, repeatable results', () => {
    const r = createRandom(11);
    const opts = { maxSteps: 240, controller: spec };
    for (let i = 0; i < 3; i++) {
      const c = validateControllerChromosome(randomGenes(genes, r), human, spec, bodyFacts(human));
      const a = simulate(engine, human, c, opts);
      expect(Number.isFinite(a.fitness.total)).toBe(true);
      expect(simulate(engine, human, c, opts)).toEqual(a);
    }
  });

  it('refuses a chromosome that does not fit its table, naming the gene', () => {
    const c = randomGenes(genes, createRandom(1));
    expect(() => validateControllerChromosome(c.slice(1), human, spec, bodyFacts(human))).toThrow(/expected \d+ genes/);
    const bad = c.slice();
    bad[1] = genes[1].max + 1;
    expect(() => validateControllerChromosome(bad, human, spec, bodyFacts(human))).toThrow(expect.objectContaining({ path: 'chromosome[1]' }));
  });

  it.each(['ga', 'cmaes'])('is searched by %s within its table', (optimizer) => {
    const config = resolveConfig({ optimizer, controller: kind });
    const opt = createRunOptimizer({ config, jointCount: human.joints.length, genes, random: createRandom(3), eigen: symmetricEigen });
    for (let g = 0; g < 3; g++) {
      const cs = opt.ask();
      for (const c of cs) validateControllerChromosome(c, human, spec, bodyFacts(human));
      opt.tell(cs.map((c) => -c.reduce((a, v) => a + v * v, 0)), cs.map(() => ({ fitness: { total: 0 }, steps: 1, goalReached: false, headTouched: false })));
    }
  });
});

describe('open-loop', () => {
  it('is the report\'s controller to the bit: naming it changes nothing', () => {
    const c = randomChromosome(mudfish.joints.length, createRandom(5));
    const spec = specOf('open-loop');
    expect(simulate(engine, mudfish, c, { maxSteps: 300, controller: spec })).toEqual(simulate(engine, mudfish, c, { maxSteps: 300 }));
    // and its gene table is the report's
    const r1 = createRandom(9), r2 = createRandom(9);
    expect(randomGenes(controllerGenes(mudfish, spec, bodyFacts(mudfish)), r1)).toEqual(randomChromosome(mudfish.joints.length, r2));
  });
});

describe('servo', () => {
  it('drives at a speed proportional to the angle error, capped by the joint\'s speed', () => {
    expect(servoSpeed(0.5, 0.3, 10, 6)).toBeCloseTo(2, 12);
    expect(servoSpeed(-2, 1, 10, 6)).toBe(-6);
    expect(servoSpeed(2, -1, 10, 6)).toBe(6);
    expect(servoSpeed(1, 1, 10, 6)).toBe(0);
  });
});

/** Senses as the simulation fills them, set by hand. */
const senses = (n, bones) => ({ step: 0, time: 0, angles: new Float64Array(n), speeds: new Float64Array(n), tilt: 0, torsoSpeed: 0,
  contacts: new Uint8Array(bones), headHeight: 0, headVx: 0, headVy: 0, read() {} });

describe('cpg', () => {
  it('has a wave that starts at +1, reaches −1 at the duty cycle, and returns to +1 at the period\'s end', () => {
    expect(dutyWave(0, 0.3)).toBe(1);
    expect(dutyWave(0.3, 0.3)).toBeCloseTo(-1, 12);
    expect(dutyWave(0.15, 0.3)).toBeCloseTo(0, 12);
    expect(dutyWave(0.65, 0.3)).toBeCloseTo(0, 12);
    expect(dutyWave(1 - 1e-12, 0.3)).toBeCloseTo(1, 9);
  });

  // one joint of the mudfish driven alone; the others at rest
  const spec = specOf('cpg', { servoGain: 1, maxSpeed: 100 });
  const n = mudfish.joints.length;
  const chromosome = (o) => {
    const c = [o.period ?? 2];
    for (let j = 0; j < n; j++) c.push(...(j === 0 ? [o.amplitude ?? 0.5, o.phase ?? 0, o.duty ?? 0.5, o.offset ?? 0.1, o.tiltGain ?? 0, o.tiltRateGain ?? 0] : [0, 0, 0.5, 0, 0, 0]));
    expect(c).toHaveLength(1 + n * CPG_GENES_PER_JOINT);
    return c;
  };
  const target = (ctrl, s) => { const out = new Float64Array(n); ctrl.drive(s, out); return out[0]; }; // gain 1, angle 0: speed = target

  it('shares one clock of `period` natural times: a joint\'s target repeats every period and follows its phase', () => {
    const period = 2 * naturalTime(mudfish);
    const ctrl = createControllerFor(mudfish, spec, chromosome({}), bodyFacts(mudfish));
    const s = senses(n, mudfish.bones.length);
    expect(target(ctrl, s)).toBeCloseTo(0.1 + 0.5, 12);
    s.time = period / 4; // half of the duty cycle 0.5: the wave crosses 0
    expect(target(ctrl, s)).toBeCloseTo(0.1, 12);
    s.time = period / 2;
    expect(target(ctrl, s)).toBeCloseTo(0.1 - 0.5, 12);
    s.time = 3 * period;
    expect(target(ctrl, s)).toBeCloseTo(0.6, 9);
    const late = createControllerFor(mudfish, spec, chromosome({ phase: 0.5 }), bodyFacts(mudfish));
    s.time = 0;
    expect(target(late, s)).toBeCloseTo(0.1 - 0.5, 12);
  });

  it('adds tiltGain × the torso\'s tilt to the target, and sets limits just beyond the swing', () => {
    const ctrl = createControllerFor(mudfish, spec, chromosome({ tiltGain: -1.5 }), bodyFacts(mudfish));
    const s = senses(n, mudfish.bones.length);
    s.tilt = 0.2;
    expect(target(ctrl, s)).toBeCloseTo(0.6 - 0.3, 12);
    expect(ctrl.lower[0]).toBeCloseTo(-0.4 - 0.3, 12);
    expect(ctrl.upper[0]).toBeCloseTo(0.6 + 0.3, 12);
    expect([ctrl.lower[1], ctrl.upper[1]]).toEqual([-0.3, 0.3]);
  });

  it('adds tiltRateGain × the torso\'s angular speed in radians per natural time: a damper on the tilt', () => {
    const ctrl = createControllerFor(mudfish, spec, chromosome({ tiltRateGain: 0.5 }), bodyFacts(mudfish));
    const s = senses(n, mudfish.bones.length);
    s.torsoSpeed = 2; // rad/s
    expect(target(ctrl, s)).toBeCloseTo(0.6 + 0.5 * 2 * naturalTime(mudfish), 12);
  });

  it('restarts the clock when the reset bone lands, and not while it stays down', () => {
    const bone = mudfish.bones[1].id;
    const ctrl = createControllerFor(mudfish, specOf('cpg', { servoGain: 1, maxSpeed: 100, resetBone: bone }), chromosome({}), bodyFacts(mudfish));
    expect(ctrl.needs.contacts).toBe(true);
    const period = 2 * naturalTime(mudfish);
    const s = senses(n, mudfish.bones.length);
    s.time = period / 2;
    expect(target(ctrl, s)).toBeCloseTo(-0.4, 12);
    s.contacts[1] = 1; // lands: the clock restarts, the wave is back at its start
    expect(target(ctrl, s)).toBeCloseTo(0.6, 12);
    s.time = period; // still down: half a period since landing
    expect(target(ctrl, s)).toBeCloseTo(-0.4, 12);
  });
});

describe('neural', () => {
  it('has a period gene and one weight per connection of its layers, biases included', () => {
    const I = inputCount(human);
    expect(I).toBe(2 * 11 + 12 + 2 + 3 + 2 + 1);
    expect(controllerGenes(human, specOf('neural', { hidden: 5 }), bodyFacts(human))).toHaveLength(1 + 5 * I + 11 * 6);
    expect(controllerGenes(human, specOf('neural', { hidden: 0 }), bodyFacts(human))).toHaveLength(1 + 11 * I);
  });

  it('outputs targets within ±outputRange, and all-zero weights hold the drawn pose', () => {
    const spec = specOf('neural', { servoGain: 1, maxSpeed: 100 });
    const genes = controllerGenes(human, spec, bodyFacts(human));
    const s = senses(human.joints.length, human.bones.length);
    const out = new Float64Array(human.joints.length);
    createControllerFor(human, spec, genes.map((g, i) => (i === 0 ? 2 : 0)), bodyFacts(human)).drive(s, out);
    expect([...out]).toEqual(new Array(human.joints.length).fill(0));
    createControllerFor(human, spec, genes.map((g, i) => (i === 0 ? 2 : g.max)), bodyFacts(human)).drive(s, out);
    for (const v of out) expect(Math.abs(v)).toBeLessThanOrEqual(1.2);
  });
});

describe('a controller\'s own measures', () => {
  it('belong to the kind whose genes they read: the open loop\'s drive is refused for another controller and for an evolving body', async () => {
    const { resolveConfig } = await import('../../lib/run/config.js');
    const { CONTROLLER_MEASURES } = await import('../../lib/controllers/index.js');
    expect(CONTROLLER_MEASURES.drive.kind).toBe('open-loop');
    const me = (o) => ({ optimizer: 'map-elites', mapElites: { descriptor: { names: ['time', 'drive'], bins: [4, 4] } }, ...o });
    expect(resolveConfig(me({})).mapElites.descriptor.names).toEqual(['time', 'drive']);
    expect(() => resolveConfig(me({ controller: 'cpg' }))).toThrow(expect.objectContaining({ path: 'mapElites.descriptor.names', message: expect.stringMatching(/^the "drive" measure reads open-loop genes, and this run's controller is "cpg"/) }));
    expect(() => resolveConfig(me({ body: 'proportions' }))).toThrow(expect.objectContaining({ message: expect.stringMatching(/^the "drive" measure reads open-loop genes only, and this run's chromosome also holds body genes/) }));
  });
});
