// Simulates a generation in the page, from the genomes the server sent
// (lib/node/studio/population-feed.js), on the box2d-wasm build the server
// evaluated them on: each creature's fitness comes out as the server's to the
// bit, which the view counts. A generation is simulated a few creatures at a
// time, within a budget of milliseconds per animation frame, so that the page
// keeps drawing and answering meanwhile.
import { simulate, simulationOptions, validateSkeleton } from '../lib/core.js';
import { createEngine } from '../adapters/box2d-wasm-browser.js';
import { createPageEngines, isTrap } from './page-engine.js';
import { box2dBase } from './box2d-base.js';

/** Recorded poses every this many physics steps: 30 a second at the default 1/60 s, as the replay panel records. */
const RECORD_EVERY = 2;

// Each instance its own WASM: the adapter loads one per base URL, and a query of its own
// makes a new base for the same files.
const PAGE_ENGINES = createPageEngines((n) => createEngine({ base: box2dBase(n) }));

/**
 * The simulation of one generation of a run.
 * @param {{ skeleton: unknown, config: any }} run  the run's skeleton document and resolved config
 * @param {{ generation: number, size: number, shown: number, elite: { generation: number, fitness: number, chromosome: number[] },
 *   individuals: { index: number, fitness: number, failed?: string, chromosome: number[] }[] }} g  a population event
 * @param {{ engines?: ReturnType<typeof createPageEngines> }} [options]  where its engine comes from (the page's)
 */
export async function createGenerationSimulation(run, g, { engines = PAGE_ENGINES } = {}) {
  const held = engines.acquire();
  const e = await held;
  const model = validateSkeleton(run.skeleton);
  const sim = { ...simulationOptions(run.config), recordEvery: RECORD_EVERY };
  // what failed on the server (an explosion, a time limit) is not drawn: counted, not waited for
  const todo = [
    ...g.individuals.filter((i) => !i.failed).map((i) => ({ kind: /** @type {const} */ ('individual'), index: i.index, recorded: i.fitness, chromosome: i.chromosome })),
    { kind: /** @type {const} */ ('elite'), index: -1, generation: g.elite.generation, recorded: g.elite.fitness, chromosome: g.elite.chromosome },
  ];
  /** @type {{ kind: 'individual' | 'elite', index: number, generation?: number, fitness: number, exact: boolean, trajectory: any, duration: number }[]} */
  const creatures = [];
  let spent = 0;
  return {
    generation: g.generation,
    size: g.size,
    failed: g.individuals.filter((i) => i.failed).length,
    total: todo.length,
    get done() { return creatures.length; },
    get finished() { return creatures.length === todo.length; },
    /** ms spent simulating so far */
    get spent() { return spent; },
    creatures,
    /**
     * Simulates creatures until `until` (a performance.now() time), at least one.
     * @param {number} until
     */
    work(until) {
      do {
        const t0 = performance.now();
        const c = todo[creatures.length];
        let r;
        try {
          r = simulate(e, model, c.chromosome, sim);
        } catch (err) {
          if (!isTrap(err)) throw err;
          // this engine runs nothing more: the next generation gets a fresh one
          engines.retire(held);
          throw new Error(`the physics engine trapped on ${c.kind === 'elite' ? 'the best so far' : `creature ${c.index}`} (${err.message}); the next generation is simulated on a fresh engine`);
        }
        const t = r.trajectory;
        creatures.push({
          kind: c.kind, index: c.index, generation: c.generation, fitness: r.fitness.total,
          // the server's number, to the bit (=== : JSON has no sign of zero)
          exact: r.fitness.total === c.recorded,
          trajectory: t, duration: t.steps[t.frameCount - 1] * t.timeStep,
        });
        spent += performance.now() - t0;
      } while (creatures.length < todo.length && performance.now() < until);
    },
  };
}
