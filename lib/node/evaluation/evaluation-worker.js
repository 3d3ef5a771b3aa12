// The worker-thread side of the worker pool. Each worker loads the physics
// adapter (and its WASM) once and then runs lanes (lane.js): work items from
// shared blocks, for whichever runs the pool serves, until the pool stops.
import { workerData } from 'node:worker_threads';
import { sameEngine, describeEngine } from '../../simulation/engine-identity.js';
import { serveLane } from './lane.js';

const { adapter, expectEngine, started } = workerData;

// Top-level await: piscina hands this worker no task until its engine is
// loaded, so start-up time never counts against an evaluation's time limit.
const engine = await (async () => {
  const mod = await import(adapter);
  const loaded = await mod.createEngine();
  // A worker must run the very engine build the main thread recorded, or the
  // run's results would depend on which thread evaluated what.
  if (!sameEngine(loaded, expectEngine)) {
    throw new Error(`worker loaded engine ${describeEngine(loaded)}, the run uses ${describeEngine(expectEngine)}`);
  }
  return loaded;
})();
Atomics.add(started, 0, 1);
Atomics.notify(started, 0);

/**
 * @param {Parameters<typeof serveLane>[1]} task
 */
export default function lane(task) {
  return serveLane(engine, task);
}
