// Tasks: what a run asks of the creature. Each adds its own terms to
// whichever fitness profile runs, reported on their own, and says when it is
// done; the default (distance) adds nothing. Real physics, real presets.
import { describe, it, expect, beforeAll } from 'vitest';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { evolve } from '../../lib/run/evolve.js';
import { createEliteDocument } from '../../lib/run/elite.js';
import { replayElite } from '../../lib/run/replay.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { resolveScoring, reportProfile } from '../../lib/fitness/index.js';
import { withTerrain, terrainFor } from '../../lib/creature/ground.js';
import { climbHeight, JUMP_HEIGHT } from '../../lib/fitness/terms.js';
import { TASKS, TASK_NAMES, checkRunGround } from '../../lib/fitness/tasks.js';
import { randomChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { validateSkeleton, creatureFrame } from '../../lib/creature/skeleton.js';
import { createRandom } from '../../lib/support/random.js';

const say = (f) => { try { f(); } catch (e) { return `${e.constructor.name}: ${String(e)}`; } return 'no error'; };
const sum = (f) => Object.entries(f).filter(([k]) => k !== 'total').reduce((a, [, v]) => a + v, 0);

describe('tasks', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it('leave the profile alone for the distance task, and add their terms after its own for the others', () => {
    expect(resolveScoring('report', 'distance')).toBe(reportProfile);
    expect(resolveScoring('report', 'jump').terms).toEqual([...reportProfile.terms, 'jump']);
    expect(resolveScoring('natural', 'climb').terms.at(-1)).toBe('climb');
    expect(resolveScoring('natural', 'obstacles').terms.at(-1)).toBe('obstacleContact');
    expect(resolveConfig({ task: 'jump' }).fitnessWeights.jump).toBe(TASKS.jump.terms.jump);
    expect(say(() => resolveConfig({ task: 'fly' }))).toBe('ConfigError: task: expected one of "distance", "jump", "climb", "obstacles", found "fly"');
    expect(say(() => resolveConfig({ task: 'jump', fitnessWeights: { jump: -1 } }))).toMatch(/^ConfigError: fitnessWeights\.jump: expected a number/);
  });

  it.each(TASK_NAMES.flatMap((task) => ['report', 'natural'].map((fitness) => [task, fitness])))(
    '%s under the %s profile: its terms are reported on their own, and sum to the total', (task, fitness) => {
      const kind = { distance: 'hills', jump: 'flat', climb: 'stairs', obstacles: 'course' }[task];
      const model = withTerrain(loadPreset('spider'), { kind });
      const config = resolveConfig({ task, fitness });
      const r = simulate(engine, model, randomChromosome(model.joints.length, createRandom(3)), simulationOptions(config));
      expect(Object.keys(r.fitness)).toEqual(resolveScoring(fitness, task).terms);
      expect(r.fitness.total).toBeCloseTo(sum(r.fitness), 6);
      for (const v of Object.values(r.fitness)) expect(Number.isFinite(v)).toBe(true);
    });

  it('jump: a creature whose motors barely push never clears the ground', () => {
    const model = loadPreset('spider');
    const r = simulate(engine, model, randomChromosome(model.joints.length, createRandom(1)), { task: 'jump', motorStrength: 1e-6 });
    // a settling bounce of a few millimetres at most
    expect(r.fitness.jump / TASKS.jump.terms.jump).toBeLessThan(0.05);
    expect(r.goalReached).toBe(false);
    expect(JUMP_HEIGHT).toBe(0.25);
  });

  it('climb: scored against the height of the highest step before the goal line, done when it stands there', () => {
    const model = withTerrain(loadPreset('mudfish'), { kind: 'stairs', seed: 3 });
    const h = climbHeight(model, terrainFor(model));
    expect(h).toBeGreaterThan(0);
    const r = simulate(engine, model, randomChromosome(model.joints.length, createRandom(2)), { task: 'climb' });
    expect(r.fitness.climb).toBeGreaterThanOrEqual(0);
    expect(r.fitness.climb).toBeLessThanOrEqual(TASKS.climb.terms.climb);
    expect(r.goalReached).toBe(r.fitness.climb === TASKS.climb.terms.climb);
    expect(say(() => checkRunGround(loadPreset('mudfish'), { task: 'climb', terrainSamples: 1 })))
      .toBe('ConfigError: task: the climb task needs ground that rises between the creature and its goal line, and flat ground does not (try the terrain "stairs")');
  });

  it('obstacles: touching a stump costs, ground without obstacles costs nothing', () => {
    const chromosome = (model) => randomChromosome(model.joints.length, createRandom(4));
    const hills = withTerrain(loadPreset('mudfish'), { kind: 'hills' });
    expect(simulate(engine, hills, chromosome(hills), { task: 'obstacles' }).fitness.obstacleContact).toBe(0);
    // a stump a centimetre ahead of the mudfish's nose: it cannot help touching it
    const flat = loadPreset('mudfish');
    const doc = structuredClone(flat.document);
    doc.world = { terrain: { kind: 'stumps', start: creatureFrame(flat).front + 0.01, height: 0.3 } };
    const stumps = validateSkeleton(doc);
    const costs = [1, 2, 3].map((seed) => simulate(engine, stumps, randomChromosome(stumps.joints.length, createRandom(seed)), { task: 'obstacles' }).fitness.obstacleContact);
    for (const c of costs) expect(c).toBeLessThanOrEqual(0);
    expect(Math.min(...costs)).toBeLessThan(0);
  });

  it('evolve and replay exactly with a task', async () => {
    const model = withTerrain(loadPreset('mudfish'), { kind: 'stairs', seed: 2 });
    const run = await evolve({ model, engine, config: { seed: 2, generations: 3, populationSize: 10, task: 'climb', fitness: 'natural' } });
    const doc = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: run.elite, config: run.config, engine })));
    expect(doc.config.task).toBe('climb');
    expect(Object.keys(doc.fitness)).toContain('climb');
    const r = replayElite(doc, engine);
    expect(r.matches).toBe(true);
  });
});
