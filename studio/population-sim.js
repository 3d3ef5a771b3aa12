// @ts-check
// Simulates a generation in the page, from the genomes the server sent
// (lib/node/studio/population-feed.js), on the box2d-wasm build the server
// evaluated them on: each creature's fitness comes out as the server's to the
// bit, which the view counts. By default on a Web Worker
// (population-worker.js), so that the page's thread only draws while a run
// evaluates; where no worker can start, or with the page's engines given (a
// test), on the page's thread, a few creatures at a time within a budget of
// milliseconds per animation frame, so that the page keeps drawing meanwhile.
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
 * @typedef {{ skeleton: unknown, config: any }} PopulationRun  the run's skeleton document and resolved config (as the server sent it)
 * @typedef {{ generation: number, size: number, shown: number, elite: { generation: number, fitness: number, chromosome: number[] },
 *   individuals: { index: number, fitness: number, failed?: string, chromosome: number[] }[] }} PopulationEvent  a population event
 * @typedef {{ kind: 'individual' | 'elite', index: number, generation?: number, fitness: number, exact: boolean,
 *   trajectory: import('../lib/simulation/trajectory.js').Trajectory, duration: number }} SimulatedCreature
 */

/**
 * The simulation of one generation of a run.
 * @param {PopulationRun} run
 * @param {PopulationEvent} g
 * @param {{ engines?: ReturnType<typeof createPageEngines> }} [options]  where its engine comes from (the page's)
 */
export async function createGenerationSimulation(run, g, { engines } = {}) {
  if (!engines && typeof Worker === 'function' && !noWorker) {
    try {
      return workerSimulation(run, g);
    } catch {
      // no module worker here: on the page's thread
    }
  }
  return pageSimulation(run, g, engines ?? PAGE_ENGINES);
}

/**
 * What a generation is to simulate: its individuals that did not fail on the server, then the best so far.
 * @param {PopulationEvent} g
 * @returns {{ kind: 'individual' | 'elite', index: number, generation?: number, recorded: number, chromosome: number[] }[]}
 */
const todoOf = (g) => [
  ...g.individuals.filter((i) => !i.failed).map((i) => ({ kind: /** @type {const} */ ('individual'), index: i.index, recorded: i.fitness, chromosome: i.chromosome })),
  { kind: /** @type {const} */ ('elite'), index: -1, generation: g.elite.generation, recorded: g.elite.fitness, chromosome: g.elite.chromosome },
];

/** The one worker, made when first wanted and replaced after a trap. */
/** @type {Worker | null} */
let worker = null;
let jobs = 0;
/** set once a worker could not start (its module failed to load): the page simulates on its own thread from then on */
let noWorker = false;

/**
 * A generation simulated on the worker: the same object as the page's, whose work() only says why the
 * worker failed, if it did (the view's frame loop calls it, and shows what it throws).
 * @param {PopulationRun} run
 * @param {PopulationEvent} g
 */
function workerSimulation(run, g) {
  worker ??= new Worker(new URL('./population-worker.js', import.meta.url), { type: 'module' });
  const mine = worker;
  const job = ++jobs;
  const todo = todoOf(g);
  /** @type {SimulatedCreature[]} */
  const creatures = [];
  let spent = 0;
  /** @type {string | null} */
  let failure = null;
  const onMessage = (/** @type {MessageEvent} */ { data }) => {
    if (data.job !== job) return;
    if (data.error) {
      failure = data.trap
        ? `the physics engine trapped on ${data.who} (${data.error}); the next generation is simulated on a fresh engine`
        : data.error;
      // a trapped engine runs nothing more: the next generation gets a new worker, with a new WASM
      if (data.trap && worker === mine) { mine.terminate(); worker = null; }
      mine.removeEventListener('message', onMessage);
      return;
    }
    const c = data.creature;
    const t = c.trajectory;
    // the server's number, to the bit (=== : JSON has no sign of zero)
    creatures.push({ kind: c.kind, index: c.index, generation: c.generation, fitness: c.fitness, exact: c.fitness === c.recorded, trajectory: t, duration: t.steps[t.frameCount - 1] * t.timeStep });
    spent += data.ms;
    if (creatures.length === todo.length) mine.removeEventListener('message', onMessage);
  };
  mine.addEventListener('message', onMessage);
  mine.addEventListener('error', (/** @type {ErrorEvent} */ e) => {
    e.preventDefault();
    failure = `the simulation worker could not start (${e.message || 'its module did not load'}); the next generation is simulated on this page's thread`;
    noWorker = true;
    if (worker === mine) worker = null;
  }, { once: true });
  mine.postMessage({ job, skeleton: run.skeleton, config: run.config, todo });
  // nothing to do on this thread: throws what the worker met, once
  return generationSimulation('worker', g, todo, creatures, () => spent, () => {
    if (failure) { const f = failure; failure = null; throw new Error(f); }
  });
}

/**
 * A generation simulated on the page's thread, in slices.
 * @param {PopulationRun} run
 * @param {PopulationEvent} g
 * @param {ReturnType<typeof createPageEngines>} engines
 */
async function pageSimulation(run, g, engines) {
  const held = engines.acquire();
  const e = await held;
  const model = validateSkeleton(run.skeleton);
  const sim = { ...simulationOptions(run.config), recordEvery: RECORD_EVERY };
  // what failed on the server (an explosion, a time limit) is not drawn: counted, not waited for
  const todo = todoOf(g);
  /** @type {SimulatedCreature[]} */
  const creatures = [];
  let spent = 0;
  /**
   * Simulates creatures until `until` (a performance.now() time), at least one.
   * @param {number} until
   */
  const work = (until) => {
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
        throw new Error(`the physics engine trapped on ${c.kind === 'elite' ? 'the best so far' : `creature ${c.index}`} (${/** @type {Error} */ (err).message}); the next generation is simulated on a fresh engine`);
      }
      const t = r.trajectory;
      // recordEvery above asks for one: a simulation without it is a bug of the core's, said as one
      if (!t) throw new Error('simulate gave no trajectory though one was asked for');
      creatures.push({
        kind: c.kind, index: c.index, generation: c.generation, fitness: r.fitness.total,
        // the server's number, to the bit (=== : JSON has no sign of zero)
        exact: r.fitness.total === c.recorded,
        trajectory: t, duration: t.steps[t.frameCount - 1] * t.timeStep,
      });
      spent += performance.now() - t0;
    } while (creatures.length < todo.length && performance.now() < until);
  };
  return generationSimulation('page', g, todo, creatures, () => spent, work);
}

/**
 * A generation's simulation as the view reads it, on the worker or on the page's thread alike.
 * @param {'worker' | 'page'} where
 * @param {PopulationEvent} g
 * @param {unknown[]} todo  what it is to simulate
 * @param {SimulatedCreature[]} creatures  simulated so far
 * @param {() => number} spent  ms spent simulating so far
 * @param {(until: number) => void} work  simulates (on the page) or says what the worker met
 */
function generationSimulation(where, g, todo, creatures, spent, work) {
  return {
    where,
    generation: g.generation,
    size: g.size,
    failed: g.individuals.filter((i) => i.failed).length,
    total: todo.length,
    get done() { return creatures.length; },
    get finished() { return creatures.length === todo.length; },
    /** ms spent simulating so far */
    get spent() { return spent(); },
    creatures,
    work,
  };
}
