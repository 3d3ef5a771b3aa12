// The locomotion profile (lib/fitness/locomotion.js): a fixed time, the goal
// line only a marker, a target speed from the creature's own leg length, an
// effort and a steady head, a fall that ends the evaluation exactly where the
// walk verdict says it fell, and its settings resolved once into the run's
// config; and locomotion-v1, the profile as it was, which older files replay with.
import { describe, it, expect, beforeAll } from 'vitest';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { locomotionProfile, LOCOMOTION_DEFAULTS, targetSpeed, standing, UPRIGHT_HEAD, FORM_STEP, beyondBars, froudeHeight, froudeSchedule } from '../../lib/fitness/locomotion.js';
import { locomotionV1Profile } from '../../lib/fitness/locomotion-v1.js';
import { WALK_BARS } from '../../lib/gait/walk-bars.js';
import { findLegs } from '../../lib/creature/legs.js';
import { createRandom } from '../../lib/support/random.js';
import { FALL_HEAD, FALL_TILT, hasFallen, headRidesLow } from '../../lib/gait/falls.js';
import { walkVerdict } from '../../lib/gait/walk.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { controllerGenes, controllerSpec } from '../../lib/controllers/index.js';
import { bodyFacts } from '../../lib/creature/body-facts.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { ConfigError } from '../../lib/support/errors.js';

const derived = locomotionProfile.derive(LOCOMOTION_DEFAULTS, { timeStep: 1 / 60 });

describe('the locomotion profile in a run config', () => {
  it('lasts its seconds (20 s = 1200 steps), with its own motor strength and joint speed, and records its settings', () => {
    const c = resolveConfig({ fitness: 'locomotion' });
    expect(c.maxSteps).toBe(1200);
    expect(c.motorStrength).toBe(derived.motorStrength);
    expect(c.jointSpeed).toBe(derived.jointSpeed);
    expect(c.locomotion).toEqual({ seconds: 20, froude: 0.25 });
    expect(simulationOptions(c).fitnessSettings).toEqual({ seconds: 20, froude: 0.25 });
  });

  it('runs 6,000 evaluations unless the run sets a budget or a generation count', () => {
    expect(resolveConfig({ fitness: 'locomotion' })).toMatchObject({ evaluations: 6000, generations: 6000 });
    expect(resolveConfig({ fitness: 'locomotion', evaluations: 100 })).toMatchObject({ evaluations: 100, generations: 100 });
    const g = resolveConfig({ fitness: 'locomotion', generations: 5 });
    expect(g.generations).toBe(5);
    expect(g.evaluations).toBeUndefined();
    expect(resolveConfig({}).evaluations).toBeUndefined();
  });

  it('turns seconds into steps at the run\'s time step', () => {
    expect(resolveConfig({ fitness: 'locomotion', locomotion: { seconds: 5 } }).maxSteps).toBe(300);
    expect(resolveConfig({ fitness: 'locomotion', locomotion: { seconds: 5 }, timeStep: 1 / 120 }).maxSteps).toBe(600);
  });

  it('lets --motor-strength override its own, and leaves the report\'s default alone', () => {
    expect(resolveConfig({ fitness: 'locomotion', motorStrength: 7 }).motorStrength).toBe(7);
    expect(resolveConfig({}).motorStrength).toBe(10);
    expect(resolveConfig({}).jointSpeed).toBeUndefined();
  });

  it('refuses a step count that contradicts its seconds, naming the setting to use', () => {
    expect(() => resolveConfig({ fitness: 'locomotion', maxSteps: 600 })).toThrow(/locomotion\.seconds \(20 s = 1200 steps\), found 600 steps: set the seconds instead/);
    expect(resolveConfig({ fitness: 'locomotion', maxSteps: 1200 }).maxSteps).toBe(1200);
  });

  it('refuses its settings under another profile, and bad settings by their path', () => {
    const e = (o) => { try { resolveConfig(o); } catch (err) { return err; } return null; };
    expect(e({ fitness: 'natural', locomotion: { seconds: 10 } })).toBeInstanceOf(ConfigError);
    expect(e({ fitness: 'natural', locomotion: { seconds: 10 } }).path).toBe('locomotion.seconds');
    expect(e({ fitness: 'locomotion', locomotion: { seconds: 0.1 } }).path).toBe('locomotion.seconds');
    expect(e({ fitness: 'locomotion', locomotion: { froude: 0 } }).path).toBe('locomotion.froude');
    expect(e({ fitness: 'locomotion', locomotion: { speed: 1 } }).path).toBe('locomotion.speed');
  });
});

describe('the locomotion profile\'s scoring', () => {
  it('targets the speed of its Froude number at the leg length: 1.36 m/s for the human\'s hips at 0.74 m at 0.25, a person\'s walking speed', () => {
    const human = loadPreset('human');
    expect(froudeHeight(human)).toBe(findLegs(human).hipHeight);
    expect(targetSpeed(0.25, 10, froudeHeight(human))).toBeCloseTo(1.357, 3);
    const scorer = locomotionProfile.createScorer(human, locomotionProfile.weights, { maxSteps: 100, timeStep: 1 / 60, jointAngles: new Float64Array(11), settings: LOCOMOTION_DEFAULTS });
    // what a controller that steers by speed is told
    expect(scorer.targetSpeed).toBe(targetSpeed(0.25, 10, froudeHeight(human)));
  });

  it("takes h as the torso's drawn height for a creature without legs", () => {
    const snake = loadPreset('snake');
    expect(findLegs(snake).legs).toEqual([]);
    expect(froudeHeight(snake)).toBe(snake.bones[0].y);
    expect(targetSpeed(0.25, 10, 0.11)).toBeCloseTo(Math.sqrt(0.275), 12);
  });

  it('counts a creature upright from 85% of its head height and within 45°, fallen at the fall bars, linear between', () => {
    const m = (share, tilt = 0) => ({ headY: share, headY0: 1, tilt });
    expect(standing(m(UPRIGHT_HEAD), false)).toBe(1);
    expect(standing(m(1.2), false)).toBe(1);
    expect(standing(m(FALL_HEAD), false)).toBe(0);
    expect(standing(m((FALL_HEAD + UPRIGHT_HEAD) / 2), false)).toBeCloseTo(0.5, 12);
    expect(standing(m(1, FALL_TILT), false)).toBe(0);
    expect(standing(m(1, (Math.PI / 4 + FALL_TILT) / 2), false)).toBeCloseTo(0.5, 12);
    // a head that rides on the ground counts only by the torso
    expect(standing(m(0.1), true)).toBe(1);
  });

  it('does not end at the goal line: only a fall ends it', () => {
    const model = loadPreset('mudfish');
    const scorer = locomotionProfile.createScorer(model, locomotionProfile.weights, { maxSteps: 100, timeStep: 1 / 60, jointAngles: new Float64Array(3), settings: LOCOMOTION_DEFAULTS });
    const m = { headY: 1, headY0: 1, headTouched: false, tilt: 0, torsoX: 0, torsoX0: 0, torsoY0: 0.5, goalReached: true };
    expect(scorer.observe(m)).toBe(false);
    expect(scorer.observe({ ...m, headTouched: true })).toBe(true);
  });

  it('scores the failed fitness at or below anything a run can score', () => {
    const w = locomotionProfile.weights;
    const worst = -w.speed - w.tilt - w.form * (FORM_STEP + 3) - w.effort - w.head;
    expect(locomotionProfile.failed(w, { maxSteps: 1200 }).total).toBeLessThanOrEqual(worst);
  });
});

describe('the form term: how far a motion misses a natural walk', () => {
  const natural = { tiltRms: 5, headBob: 0.1, headLow: 0.85 };
  it('is 0 for a motion that clears every bar, and counts each miss as a share of its bar, capped at 1', () => {
    expect(beyondBars(natural, false)).toBe(0);
    expect(beyondBars({ ...natural, tiltRms: 1.5 * WALK_BARS.tiltRms }, false)).toBeCloseTo(0.5, 12);
    expect(beyondBars({ ...natural, tiltRms: 100 }, false)).toBe(1);
    expect(beyondBars({ ...natural, headLow: 0.5 * WALK_BARS.headLow, headBob: 1.25 * WALK_BARS.headBob }, false)).toBeCloseTo(0.75, 12);
  });

  it('leaves a head that rides on the ground out, and counts what was not measured as a whole miss', () => {
    expect(beyondBars({ ...natural, headBob: 9, headLow: 0 }, true)).toBe(0);
    expect(beyondBars({ tiltRms: null, headBob: null, headLow: null }, false)).toBe(3);
  });
});

describe('the locomotion profile on real physics', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  const still = (model, config) => controllerGenes(model, controllerSpec(config), bodyFacts(model)).map((g) => (g.name === 'period' ? 2 : g.name.endsWith('duty') ? 0.5 : 0));

  it('gives a creature that holds its drawn pose upright the whole time the whole alive weight and no speed', () => {
    const model = loadPreset('mudfish');
    const config = resolveConfig({ fitness: 'locomotion', controller: 'cpg' });
    const r = simulate(engine, model, still(model, config), simulationOptions(config));
    expect(r.steps).toBe(1200);
    expect(r.fitness.alive).toBe(locomotionProfile.weights.alive);
    expect(Math.abs(r.fitness.speed)).toBeLessThan(0.001 * locomotionProfile.weights.speed);
  });

  it('ends the evaluation at the step the walk verdict times its fall', () => {
    // a biped whose servos hold its drawn pose does not balance: it topples
    const model = loadPreset('human');
    const config = resolveConfig({ fitness: 'locomotion', controller: 'cpg' });
    const r = simulate(engine, model, still(model, config), { ...simulationOptions(config), recordEvery: 1 });
    expect(r.steps).toBeLessThan(1200);
    const w = walkVerdict(r.trajectory, { seconds: 20, gravity: 10 });
    expect(w.survived).toBeCloseTo(r.steps / 60, 12);
    expect(w.natural).toBe(false);
  });

  it('scores the form term from the same measures the walk verdict gives the replay', () => {
    const model = loadPreset('mudfish');
    const config = resolveConfig({ fitness: 'locomotion', controller: 'cpg', locomotion: { seconds: 6 } });
    const genes = controllerGenes(model, controllerSpec(config), bodyFacts(model));
    const random = createRandom(7);
    let missed = 0;
    for (let k = 0; k < 6; k++) {
      const chromosome = genes.map((g) => g.min + random.next() * (g.max - g.min));
      const r = simulate(engine, model, chromosome, { ...simulationOptions(config), recordEvery: 1 });
      const v = walkVerdict(r.trajectory, { seconds: 6, gravity: 10 });
      const e = v.froude === null ? 3 : beyondBars(v, v.headRidesLow);
      if (e > 0) missed += 1;
      expect(r.fitness.form / -locomotionProfile.weights.form).toBeCloseTo(e > 0 ? FORM_STEP + e : 0, 9);
    }
    expect(missed).toBeGreaterThan(0); // random gaits miss, so the term was tested on misses
  });

  it('treats the snake\'s and the chain\'s heads as riding on the ground, and the human\'s as not', () => {
    for (const [name, low] of [['snake', true], ['chain', true], ['human', false], ['mudfish', false]]) {
      const m = loadPreset(name);
      expect(headRidesLow(m.head.y, m.head.radius)).toBe(low);
    }
    // as the engine reports it, in single precision: the chain's head at 0.1 m starts at 0.10000000149 m
    expect(headRidesLow(Math.fround(0.1), 0.05)).toBe(true);
    expect(headRidesLow(0.1 + 1e-4, 0.05)).toBe(false);
    expect(hasFallen({ headY: 0.07, headY0: 0.11, headTouched: true, tilt: 0 }, true)).toBe(false);
    expect(hasFallen({ headY: 0.07, headY0: 0.11, headTouched: true, tilt: 0 }, false)).toBe(true);
  });
});

describe('effort and a steady head', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it('cost nothing for a creature whose motors hold still in the air, and more the harder its motors and head work', () => {
    const model = loadPreset('mudfish');
    const config = resolveConfig({ fitness: 'locomotion', controller: 'cpg', locomotion: { seconds: 4 } });
    const genes = controllerGenes(model, controllerSpec(config), bodyFacts(model));
    const at = (amplitude) => genes.map((g) => (g.name === 'period' ? 2 : g.name.endsWith('duty') ? 0.5 : g.name.endsWith('amplitude') ? amplitude : 0));
    const still = simulate(engine, model, at(0), simulationOptions(config));
    const busy = simulate(engine, model, at(1.2), simulationOptions(config));
    expect(still.fitness.effort).toBeLessThanOrEqual(0);
    expect(busy.fitness.effort).toBeLessThan(still.fitness.effort);
    expect(busy.fitness.head).toBeLessThan(still.fitness.head);
    // each a mean of per-step values capped at 1: never past its weight
    expect(busy.fitness.effort).toBeGreaterThanOrEqual(-locomotionProfile.weights.effort);
    expect(busy.fitness.head).toBeGreaterThanOrEqual(-locomotionProfile.weights.head);
  });
});

describe('locomotion-v1: the profile older files recorded', () => {
  it("keeps the torso's height for h, no effort and its own bars, so that what it scored then it scores now", () => {
    expect(locomotionV1Profile.terms).toEqual(['total', 'alive', 'speed', 'tilt', 'form']);
    expect(locomotionV1Profile.settings.key).toBe('locomotion');
    const c = resolveConfig({ fitness: 'locomotion-v1' });
    expect(c.fitnessWeights).toEqual({ alive: 20000, speed: 100000, tilt: 20000, form: 50000 });
    expect(c.locomotion).toEqual({ seconds: 20, froude: 0.25 });
  });
});

describe('several speeds in one evaluation', () => {
  it('asks for each in turn over an equal share of the time, and tells a controller the speed of the step', () => {
    const at = froudeSchedule([0.1, 0.25, 1], 1200);
    expect([0, 399, 400, 799, 800, 1199].map(at)).toEqual([0.1, 0.1, 0.25, 0.25, 1, 1]);
    expect(froudeSchedule(0.3, 1200)(700)).toBe(0.3);
    const human = loadPreset('human');
    const settings = { seconds: 20, froude: [0.1, 1] };
    const scorer = locomotionProfile.createScorer(human, locomotionProfile.weights, { maxSteps: 1200, timeStep: 1 / 60, jointAngles: new Float64Array(11), settings });
    const h = froudeHeight(human);
    expect(scorer.targetSpeed(0)).toBeCloseTo(targetSpeed(0.1, 10, h), 12);
    expect(scorer.targetSpeed(900)).toBeCloseTo(targetSpeed(1, 10, h), 12);
  });

  it('costs going faster than asked as going slower does, where one speed alone does not', () => {
    const human = loadPreset('human');
    // a torso gliding upright at a constant speed, from its drawn pose
    const score = (froude, speed) => {
      const n = 600;
      const scorer = locomotionProfile.createScorer(human, { ...locomotionProfile.weights }, { maxSteps: n, timeStep: 1 / 60, jointAngles: new Float64Array(11), settings: { seconds: 10, froude } });
      const m = { step: 0, headY: 1.6, headY0: 1.6, headTouched: false, tilt: 0, torsoX: 0, torsoX0: 0, torsoY0: 1.25, effort: 0 };
      for (let k = 1; k <= n; k++) { m.step = k; m.torsoX = (speed * k) / 60; scorer.observe(m); }
      return scorer.finish(m).speed;
    };
    const h = froudeHeight(human);
    const slow = targetSpeed(0.1, 10, h);
    expect(score(0.1, 2 * slow)).toBeGreaterThan(0.95 * locomotionProfile.weights.speed);
    expect(score([0.1, 0.1], 2 * slow)).toBeLessThan(0.1 * locomotionProfile.weights.speed);
    expect(score([0.1, 0.1], slow)).toBeGreaterThan(0.95 * locomotionProfile.weights.speed);
  });

  it('is refused past its bounds, naming the setting', () => {
    expect(resolveConfig({ fitness: 'locomotion', locomotion: { froude: [0.1, 1] } }).locomotion.froude).toEqual([0.1, 1]);
    for (const froude of [[], new Array(9).fill(0.2), [0.1, -1], [0.1, 'x']]) {
      expect(() => resolveConfig({ fitness: 'locomotion', locomotion: { froude } })).toThrow(expect.objectContaining({ path: 'locomotion.froude', message: expect.stringMatching(/expected 1 to 8 numbers in \(0, 10\]/) }));
    }
    expect(() => resolveConfig({ fitness: 'locomotion-v1', locomotion: { froude: [0.1, 1] } })).toThrow(expect.objectContaining({ path: 'locomotion.froude' }));
  });
});
