// The worker-thread side of the pool evaluator. Each worker loads the
// physics adapter (and its WASM) once, builds the skeleton model once from
// the run's workerData, and then evaluates batches of chromosomes: a packed
// Float64Array in, results out through the task's shared block (task-block.js).
import { workerData } from 'node:worker_threads';
import { simulate } from '../simulate.js';
import { validateSkeleton } from '../skeleton.js';
import { sameEngine, describeEngine } from '../engine-identity.js';
import { engineErrorText, isEngineTrap } from '../evaluator.js';
import { layoutFor } from './result-packing.js';
import { openTaskBlock } from './task-block.js';

const { adapter, skeleton, simulation, expectEngine, started } = workerData;
const layout = layoutFor(simulation);

// Top-level await: piscina hands this worker no task until its engine is
// loaded, so start-up time never counts against an evaluation's time limit.
const { engine, model } = await (async () => {
  const mod = await import(adapter);
  const engine = await mod.createEngine();
  // A worker must run the very engine build the main thread recorded, or the
  // run's results would depend on which thread evaluated what.
  if (!sameEngine(engine, expectEngine)) {
    throw new Error(`worker loaded engine ${describeEngine(engine)}, the run uses ${describeEngine(expectEngine)}`);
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
 * @param {{ chromosomes: Float64Array, count: number, block: SharedArrayBuffer } | { warmUp: number, ms: number }} task
 *   a batch's outcomes go to its shared block (task-block.js)
 */
export default function evaluateBatch(task) {
  if ('warmUp' in task) return waitForStarted(task.warmUp, task.ms);
  const { chromosomes, count } = task;
  const block = openTaskBlock(task.block, count, layout);
  const genes = chromosomes.length / count;
  for (let i = 0; i < count; i++) {
    block.start(i);
    const c = Array.from(chromosomes.subarray(i * genes, (i + 1) * genes));
    let result;
    try {
      result = simulate(engine, model, c, simulation);
    } catch (e) {
      if (isEngineTrap(e)) {
        // A trapped engine may be corrupt: this worker retires, and the pool
        // starts a fresh one. It exits here, inside the task, rather than
        // after replying: once it replied, piscina could hand it the next
        // task, and that innocent individual would die with it.
        block.trapped(i, engineErrorText(e));
        process.exit(1);
      }
      // Any other throw left the engine as it was (see isEngineTrap).
      block.threw(i, engineErrorText(e));
      continue;
    }
    layout.pack(result, block.results, i * layout.width);
    block.evaluated(i);
  }
  return null;
}
