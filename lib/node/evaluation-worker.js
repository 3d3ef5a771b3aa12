// The worker-thread side of the pool evaluator. Each worker loads the
// physics adapter (and its WASM) once, builds the skeleton model once from
// the run's workerData, and then evaluates batches of chromosomes: a packed
// Float64Array in, a packed Float64Array of results out, both transferred.
import { workerData } from 'node:worker_threads';
import { Piscina } from 'piscina';
import { simulate } from '../simulate.js';
import { validateSkeleton } from '../skeleton.js';
import { RESULT_WIDTH, packResult } from './result-packing.js';

const { adapter, skeleton, simulation, expectEngine, started } = workerData;

// Top-level await: piscina hands this worker no task until its engine is
// loaded, so start-up time never counts against an evaluation's time limit.
const { engine, model } = await (async () => {
  const mod = await import(adapter);
  const engine = await mod.createEngine();
  // A worker must run the very engine build the main thread recorded, or the
  // run's results would depend on which thread evaluated what.
  for (const k of ['name', 'version', 'build']) {
    if (expectEngine[k] !== engine[k]) {
      throw new Error(`worker loaded engine ${k} "${engine[k]}", the run uses "${expectEngine[k]}"`);
    }
  }
  return { engine, model: validateSkeleton(skeleton) };
})();
Atomics.add(started, 0, 1);

/** Blocks until `count` workers have started (or `ms` pass): see the pool's warm-up. */
function waitForStarted(count, ms) {
  const deadline = Date.now() + ms;
  while (Atomics.load(started, 0) < count && Date.now() < deadline) Atomics.wait(started, 0, Atomics.load(started, 0), 50);
  return Atomics.load(started, 0) >= count;
}

/**
 * @param {{ chromosomes: Float64Array, count: number } | { warmUp: number, ms: number }} task
 */
export default function evaluateBatch(task) {
  if ('warmUp' in task) return waitForStarted(task.warmUp, task.ms);
  const { chromosomes, count } = task;
  const genes = chromosomes.length / count;
  const out = new Float64Array(count * RESULT_WIDTH);
  for (let i = 0; i < count; i++) {
    const c = Array.from(chromosomes.subarray(i * genes, (i + 1) * genes));
    try {
      packResult(simulate(engine, model, c, simulation), out, i * RESULT_WIDTH);
    } catch (e) {
      // The engine threw: its state may be corrupt (a WASM trap leaves the
      // module unusable), so this worker retires and the pool starts a fresh
      // one; the main thread re-runs the batch's individuals.
      setImmediate(() => process.exit(1));
      throw e;
    }
  }
  return Piscina.move(out);
}
