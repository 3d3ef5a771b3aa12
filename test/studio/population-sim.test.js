// The population view's simulation on the page's thread
// (studio/population-sim.js), in Node: the module loads here as in the page,
// and simulates on the same box2d-wasm build the run evaluated on. A real
// run's generation (the champions and elite it recorded) comes back to its
// recorded fitness to the bit, the work is sliced within a time budget, what
// failed on the server is counted and not drawn, and an engine that traps
// (a real WebAssembly `unreachable`) is never used again.
import { describe, it, expect, beforeAll } from 'vitest';
import { evolve } from '../../lib/run/evolve.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { createGenerationSimulation } from '../../studio/population-sim.js';
import { createPageEngines } from '../../studio/page-engine.js';

/** A population event (lib/node/studio/population-feed.js's shape) of a real run's generation: its champions, then the elite so far. */
const eventOf = (step, extra = []) => ({
  generation: step.report.generation,
  size: step.config.populationSize,
  shown: step.champions.champions.length + extra.length,
  elite: { generation: step.elite.generation, fitness: step.elite.fitness.total, chromosome: step.elite.chromosome },
  individuals: [...step.champions.champions.map((c) => ({ index: c.index, fitness: c.fitness, chromosome: c.chromosome })), ...extra],
});

// `(func (export "trap") unreachable)`
const TRAP = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 4, 1, 96, 0, 0, 3, 2, 1, 0, 7, 8, 1, 4, 116, 114, 97, 112, 0, 0, 10, 5, 1, 3, 0, 0, 11]);

describe("the page's simulation of a generation", () => {
  const model = loadPreset('mudfish');
  let run;
  let step;
  beforeAll(async () => {
    const steps = [];
    await evolve({ model, engine: await createEngine(), config: { generations: 2, populationSize: 6, seed: 3 }, onGeneration: (s) => { steps.push(s); } });
    step = steps[1];
    run = { skeleton: model.document, config: step.config };
  });

  it("simulates each individual the server scored, then the elite, each to its recorded fitness to the bit", async () => {
    const engines = createPageEngines(() => createEngine());
    const event = eventOf(step);
    const sim = await createGenerationSimulation(run, event, { engines });
    expect(sim).toMatchObject({ where: 'page', generation: event.generation, size: 6, failed: 0, total: event.individuals.length + 1, done: 0, finished: false });
    sim.work(Infinity);
    expect(sim.finished).toBe(true);
    expect(sim.creatures.map((c) => [c.kind, c.index])).toEqual([...event.individuals.map((i) => ['individual', i.index]), ['elite', -1]]);
    expect(sim.creatures.map((c) => c.fitness)).toEqual([...event.individuals.map((i) => i.fitness), event.elite.fitness]);
    expect(sim.creatures.every((c) => c.exact)).toBe(true);
    expect(sim.creatures.at(-1).generation).toBe(step.elite.generation);
    // what the view draws: a trajectory each, and how long its walk lasted
    for (const c of sim.creatures) {
      expect(c.trajectory.frameCount).toBeGreaterThan(1);
      expect(c.duration).toBe(c.trajectory.steps[c.trajectory.frameCount - 1] * c.trajectory.timeStep);
    }
    expect(sim.spent).toBeGreaterThan(0);
  });

  it('says when a creature does not come back to its recorded fitness', async () => {
    const event = eventOf(step);
    event.individuals[0] = { ...event.individuals[0], fitness: event.individuals[0].fitness + 1e-9 };
    const sim = await createGenerationSimulation(run, event, { engines: createPageEngines(() => createEngine()) });
    sim.work(Infinity);
    expect(sim.creatures.map((c) => c.exact)).toEqual([false, ...event.individuals.slice(1).map(() => true), true]);
  });

  it('counts what failed on the server without simulating it', async () => {
    const failed = { index: 5, fitness: -1e6, failed: 'explosion', chromosome: step.elite.chromosome };
    const event = eventOf(step, [failed]);
    const sim = await createGenerationSimulation(run, event, { engines: createPageEngines(() => createEngine()) });
    expect(sim).toMatchObject({ failed: 1, total: event.individuals.length });
    sim.work(Infinity);
    expect(sim.creatures.map((c) => c.index)).not.toContain(5);
  });

  it('works in slices: at least one creature a call, however little time is left, and never past the last', async () => {
    const event = eventOf(step);
    const sim = await createGenerationSimulation(run, event, { engines: createPageEngines(() => createEngine()) });
    const done = [];
    while (!sim.finished) { sim.work(0); done.push(sim.done); }
    expect(done).toEqual(Array.from({ length: sim.total }, (_, i) => i + 1));
  });

  it('keeps one engine across generations, and after a trap makes a fresh one, never using the trapped one again', async () => {
    const trap = /** @type {any} */ (new WebAssembly.Instance(new WebAssembly.Module(TRAP)).exports).trap;
    const engines = createPageEngines(async (n) => {
      const e = await createEngine();
      // the first engine traps in its first step, as a poisoned one would
      return n === 0 ? { ...e, createWorld: (def) => ({ ...e.createWorld(def), step: () => trap() }) } : e;
    });
    const event = eventOf(step);
    const first = await createGenerationSimulation(run, event, { engines });
    expect(() => first.work(Infinity)).toThrow(/^the physics engine trapped on creature \d+ \(unreachable\); the next generation is simulated on a fresh engine$/);
    const second = await createGenerationSimulation(run, event, { engines });
    second.work(Infinity);
    expect(second.creatures.every((c) => c.exact)).toBe(true);
    const third = await createGenerationSimulation(run, event, { engines });
    third.work(0);
    expect(engines.instances).toBe(2);
  });
});
