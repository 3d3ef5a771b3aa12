// Disturbances are seeded plain data, scaled by the creature's own size and
// mass; a disturbed trial really is disturbed; and a score over K trials is
// the worst of exactly those trials, so that it replays.
import { describe, it, expect, beforeAll } from 'vitest';
import { drawPerturbations, PERTURBATION_DEFAULTS } from '../../lib/simulation/perturbation.js';
import { creatureSize } from '../../lib/creature/scale.js';
import { randomChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../lib/support/random.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

const human = loadPreset('human');
const mudfish = loadPreset('mudfish');
const DT = 1 / 60;
let engine;
beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

describe('drawn disturbances', () => {
  const draws = drawPerturbations(human, { trials: 200, seed: 1, timeStep: DT });

  it('are the same for the same seed, and differ between seeds and between training and replay', () => {
    expect(drawPerturbations(human, { trials: 200, seed: 1, timeStep: DT })).toEqual(draws);
    expect(drawPerturbations(human, { trials: 5, seed: 2, timeStep: DT })).not.toEqual(draws.slice(0, 5));
    expect(drawPerturbations(human, { trials: 5, seed: 1, timeStep: DT, stream: 'replay' })).not.toEqual(draws.slice(0, 5));
  });

  it('push the torso at 0.5–3 s, forwards or backwards, by mass × 0.1 √(g size), and scale friction within ±30%', () => {
    const dv = PERTURBATION_DEFAULTS.push * Math.sqrt(10 * creatureSize(human));
    for (const p of draws) {
      expect(p.pushStep).toBeGreaterThanOrEqual(30);
      expect(p.pushStep).toBeLessThanOrEqual(180);
      expect(Math.abs(p.pushImpulse[0])).toBeCloseTo(human.mass * dv, 9);
      expect(p.pushImpulse[1]).toBe(0);
      expect(p.frictionScale).toBeGreaterThanOrEqual(0.7);
      expect(p.frictionScale).toBeLessThan(1.3);
    }
    const forwards = draws.filter((p) => p.pushImpulse[0] > 0).length;
    expect(forwards).toBeGreaterThan(70);
    expect(forwards).toBeLessThan(130);
  });
});

describe('disturbed simulation', () => {
  const c = randomChromosome(mudfish.joints.length, createRandom(4)); // one that runs all 300 steps
  const opts = { maxSteps: 300 };
  const calm = { pushStep: -1, pushImpulse: /** @type {[number, number]} */ ([0, 0]), frictionScale: 1 };

  it('is the undisturbed one without a push or a change of friction, and differs with either', () => {
    const base = simulate(engine, mudfish, c, opts);
    expect(simulate(engine, mudfish, c, { ...opts, perturbation: calm })).toEqual(base);
    expect(simulate(engine, mudfish, c, { ...opts, perturbation: { ...calm, pushStep: 30, pushImpulse: [mudfish.mass * 2, 0] } }).finalDistance).not.toBe(base.finalDistance);
    expect(simulate(engine, mudfish, c, { ...opts, perturbation: { ...calm, frictionScale: 0.7 } }).finalDistance).not.toBe(base.finalDistance);
  });

  it('refuses more trials than the limit in simulate() itself, which every other entry point already held', () => {
    // a billion trials was a billion objects, and the process aborted
    const refusal = (f) => { try { f(); } catch (e) { return String(e); } return null; };
    expect(refusal(() => simulate(engine, mudfish, c, { ...opts, perturbTrain: { trials: 1e9, seed: 1 } })))
      .toBe("perturbTrain.trials: expected an integer in [0, 1000] trials (skelevo's limit), found 1000000000");
    expect(refusal(() => drawPerturbations(mudfish, { trials: 2.5, seed: 1, timeStep: DT, stream: 'replay' }))).toBe("trials: expected an integer in [0, 1000] trials (skelevo's limit), found 2.5");
  });

  it('scores perturbTrain K by the worst of the K trials drawn from the seed', () => {
    const trials = drawPerturbations(mudfish, { trials: 3, seed: 8, timeStep: DT }).map((perturbation) => simulate(engine, mudfish, c, { ...opts, perturbation }));
    const worst = trials.reduce((w, r) => (r.fitness.total < w.fitness.total ? r : w));
    expect(simulate(engine, mudfish, c, { ...opts, perturbTrain: { trials: 3, seed: 8 } })).toEqual(worst);
  });
});
