// @ts-check
// The population view's physics off the page's thread (issue 35, item 8):
// a module worker that simulates a generation's creatures, one message per
// creature as it is done, on the same box2d-wasm build and core as the
// page and the server, so that each scores the server's fitness to the bit.
// While it simulates, the page's thread only draws. A trap ends this
// worker's use: the page makes a new one for the next generation.
import { simulate, simulationOptions, validateSkeleton } from '../lib/core.js';
import { createEngine } from '../adapters/box2d-wasm-browser.js';
import { box2dBase } from './box2d-base.js';

/** Recorded poses every this many physics steps: as studio/population-sim.js records in the page. */
const RECORD_EVERY = 2;
let engine = null;

self.onmessage = async ({ data }) => {
  const { job, skeleton, config, todo } = data;
  try {
    engine ??= await createEngine({ base: box2dBase() });
    const model = validateSkeleton(skeleton);
    const sim = { ...simulationOptions(config), recordEvery: RECORD_EVERY };
    for (const c of todo) {
      const t0 = performance.now();
      let r;
      try {
        r = simulate(engine, model, c.chromosome, sim);
      } catch (err) {
        const trap = typeof WebAssembly !== 'undefined' && err instanceof WebAssembly.RuntimeError;
        self.postMessage({ job, error: err instanceof Error ? err.message : String(err), trap, who: c.kind === 'elite' ? 'the best so far' : `creature ${c.index}` });
        return;
      }
      const t = r.trajectory;
      // recordEvery above asks for one: a simulation without it is a bug of the core's, said as one
      if (!t) throw new Error('simulate gave no trajectory though one was asked for');
      // the poses move to the page rather than being copied: a human's 20 s are a few hundred KB
      self.postMessage({ job, creature: { kind: c.kind, index: c.index, generation: c.generation, fitness: r.fitness.total, recorded: c.recorded, trajectory: t }, ms: performance.now() - t0 }, { transfer: [t.poses.buffer] });
    }
  } catch (err) {
    self.postMessage({ job, error: err instanceof Error ? err.message : String(err), trap: false, who: 'the generation' });
  }
};
