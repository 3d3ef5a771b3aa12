// Fitness profiles: the term library on hand-made measurements, the natural
// profile on real physics, user-defined profiles, and determinism.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { uprightness, TERMS } from '../../lib/fitness/terms.js';
import { resolveProfile, PROFILES, composeProfile } from '../../lib/fitness/index.js';
import { resolveConfig } from '../../lib/run/config.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { evolve } from '../../lib/run/evolve.js';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { createEngine } from '../../adapters/box2d-wasm.js';

const deg = (d) => (d * Math.PI) / 180;
const M = (over) => ({ step: 0, x0: 0, headY0: 1, headX: 0, headY: 1, dx: 0, distance: 0, maxDistance: 0, travel: 0, headTouched: false, goalReached: false, tilt: 0, work: 0, ...over });

describe('uprightness', () => {
  it('is 1 with the head at 60% of its height and the torso within 45°, 0 below 50% or past 60°, linear between', () => {
    expect(uprightness(M({ headY: 0.6, tilt: deg(45) }))).toBeCloseTo(1, 12);
    expect(uprightness(M({ headY: 0.5 }))).toBe(0);
    expect(uprightness(M({ tilt: deg(-60) }))).toBeCloseTo(0, 12);
    expect(uprightness(M({ headY: 0.55 }))).toBeCloseTo(0.5, 12);
    expect(uprightness(M({ headY: 0.55, tilt: deg(52.5) }))).toBeCloseTo(0.25, 12);
  });
});

describe('a composed profile', () => {
  const model = { goal: { distance: 2 }, mass: 3, world: { gravity: [0, -10] } };
  const profile = composeProfile({ name: 't', weights: { progress: 100, survival: 10, finish: 20, tilt: 5, energy: 1 }, endWhenFallen: true });
  /** Feeds a scorer a scripted run: upright walking at 1 cm a step, then a fall. */
  function scripted(walkSteps, { maxSteps = 1000 } = {}) {
    const scorer = profile.createScorer(model, profile.weights, { maxSteps, timeStep: 1 / 60, jointAngles: new Float64Array(0) });
    const m = M({});
    let ended = false;
    while (!ended && m.step < maxSteps) {
      m.step += 1;
      const walking = m.step <= walkSteps;
      m.dx = walking ? 0.01 : 0.02; // a fall lurches forward: it must not count
      m.headX += m.dx;
      m.distance = m.headX;
      m.goalReached = m.distance >= model.goal.distance;
      m.tilt = walking ? 0 : deg(90);
      m.work += 0.5;
      ended = scorer.observe(m);
    }
    return { terms: scorer.finish(m), steps: m.step };
  }

  it('counts progress only while upright, and ends half a second after the fall', () => {
    const { terms, steps } = scripted(100);
    expect(steps).toBe(100 + 30); // 0.5 s at 60 Hz fully fallen
    expect(terms.progress).toBeCloseTo(100 * (100 * 0.01) / 2, 9); // 1 m of 2
    expect(terms.survival).toBeCloseTo(10 * 130 / 1000, 9); // it fell for good at step 130
    expect(terms.finish).toBe(0);
    expect(terms.energy).toBeCloseTo(-1 * (130 * 0.5) / (3 * 10 * 2), 9);
    expect(terms.tilt).toBeCloseTo(-5 * (30 * 1) / 130, 9); // 30 steps at a right angle
    expect(terms.total).toBeCloseTo(terms.progress + terms.survival + terms.finish + terms.tilt + terms.energy, 9);
  });

  it('rewards a sooner finish, and survival is whole once the goal is reached', () => {
    const { terms, steps } = scripted(1000);
    expect(steps).toBe(200);
    expect(terms.progress).toBeCloseTo(100, 9);
    expect(terms.survival).toBe(10);
    expect(terms.finish).toBeCloseTo(20 * (1 - 200 / 1000), 9);
  });

  it('describes every term of the library', () => {
    for (const [name, t] of Object.entries(TERMS)) expect(t.description.length, name).toBeGreaterThan(20);
  });
});

describe('profiles from a config', () => {
  it('names the built-ins, and checks a user definition field by field', () => {
    expect(Object.keys(PROFILES)).toEqual(['report', 'natural', 'locomotion']);
    const err = (spec) => { try { resolveProfile(spec, { file: 'c.json' }); } catch (e) { return String(e); } return null; };
    expect(err('walky')).toMatch(/^c\.json: fitness: expected one of "report", "natural", "locomotion" or a profile definition/);
    expect(err({ name: 'mine', terms: { progres: 1 } })).toMatch(/^c\.json: fitness\.terms\.progres: unknown term \(known: progress, /);
    expect(err({ name: 'natural', terms: { progress: 1 } })).toMatch(/^c\.json: fitness\.name: expected a name of your own/);
    expect(err({ name: 'mine', terms: { progress: -1 } })).toBe("c.json: fitness.terms.progress: expected a weight in [0, 1e12] (skelevo's limit), found -1");
    expect(err({ name: 'mine', terms: { progress: 1 }, colour: 'red' })).toMatch(/^c\.json: fitness\.colour: unknown field/);
    const spec = { name: 'mine', terms: { progress: 1000, energy: 10 } };
    expect(resolveProfile(spec)).toBe(resolveProfile(spec)); // composed once
    expect(resolveProfile(spec).terms).toEqual(['total', 'progress', 'energy']);
  });

  it("takes weights for the chosen profile's terms, and refuses the others' by name", () => {
    expect(resolveConfig({ fitness: 'natural', fitnessWeights: { energy: 5 } }).fitnessWeights).toEqual({ ...PROFILES.natural.weights, energy: 5 });
    expect(() => resolveConfig({ fitness: 'natural', fitnessWeights: { goal: 5 } }))
      .toThrow(expect.objectContaining({ path: 'fitnessWeights.goal', message: 'unknown option (known: progress, survival, finish, tilt, energy)' }));
    expect(resolveConfig({}).fitness).toBe('report');
  });
});

describe('the natural profile, on real physics', () => {
  let engine;
  beforeAll(async () => { engine = await createEngine(); });

  it('does not pay for a tumble: a report elite that cartwheels to the goal earns little progress', async () => {
    const model = loadPreset('human');
    const report = await evolve({ model, engine, config: { seed: 1, generations: 300, stopAtGoal: true } });
    expect(report.elite.goalReached).toBe(true);
    expect(report.elite.gait.maxTilt).toBeGreaterThan(90); // it turned over on the way
    const natural = simulate(engine, model, report.elite.chromosome, { fitness: 'natural', fitnessWeights: PROFILES.natural.weights });
    expect(natural.goalReached).toBe(false); // scoring ended when it fell
    expect(natural.fitness.progress).toBeLessThan(0.6 * PROFILES.natural.weights.progress);
  });

  it('is deterministic: the same elite and generations on 1 and 2 workers, and after a resume', async () => {
    const model = loadPreset('spider');
    const config = { seed: 2, generations: 8, fitness: 'natural' };
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-natural-'));
    const run = async (name, { workers, ...request }) => runEvolution({
      run: await prepareRun({ model: request.resume ? undefined : model, engine: 'box2d-wasm', outDir: join(dir, name), ...request }), workers,
    });
    await run('one', { config, workers: 1 });
    await run('two', { config, workers: 2 });
    await run('cut', { config: { ...config, generations: 4 }, workers: 1 });
    await run('cut', { config: { generations: 8 }, resume: true, workers: 2 });
    const read = (name, f) => readFileSync(join(dir, name, f), 'utf8');
    const lines = (name) => read(name, 'generations.jsonl').trim().split('\n').map((l) => { const { seconds, ...g } = JSON.parse(l); return g; });
    expect(read('two', 'elite.json')).toBe(read('one', 'elite.json'));
    expect(lines('two')).toEqual(lines('one'));
    expect(read('cut', 'elite.json')).toBe(read('one', 'elite.json'));
    expect(lines('cut')).toEqual(lines('one'));
    const one = JSON.parse(read('one', 'elite.json'));
    expect(Object.keys(one.fitness)).toEqual(['total', 'progress', 'survival', 'finish', 'tilt', 'energy']);
    expect(one.gait).toMatchObject({ upright: expect.any(Number), maxTilt: expect.any(Number), dutyFactors: expect.any(Object) });
  });
});
