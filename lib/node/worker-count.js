// How many worker threads a run may have. More threads than cores add no
// speed, only memory and start-up (each loads its own engine: about 23 MB and
// a third of a second of a core for box2d-wasm), and thousands of them
// exhaust memory before the first generation. A few more than cores are
// harmless and keep fault isolation and multi-worker tests possible on small
// machines, hence the floor of 8.
import { availableParallelism } from 'node:os';
import { ConfigError } from '../errors.js';

export const WORKER_FLOOR = 8;

/** The most worker threads this machine allows: the larger of 8 and its cores. */
export function maxWorkers(cores = availableParallelism()) {
  return Math.max(WORKER_FLOOR, cores);
}

/**
 * @param {unknown} workers
 * @param {string} [path]  how the option is named where it was given
 * @returns {number}
 */
export function checkWorkers(workers, path = 'workers') {
  if (typeof workers !== 'number' || !Number.isInteger(workers) || workers < 1) throw new ConfigError(`expected an integer >= 1, found ${JSON.stringify(workers)}`, { path });
  const cores = availableParallelism();
  if (workers > maxWorkers(cores)) {
    throw new ConfigError(`expected at most ${maxWorkers(cores)} worker threads on this machine (the larger of ${WORKER_FLOOR} and its ${cores} cores: `
      + `more threads than cores add no speed, only memory and start-up), found ${workers}`, { path });
  }
  return workers;
}

/**
 * The worker threads a run uses: as many as asked for, or one per core,
 * and never more than a generation has individuals, since it cannot use them.
 * @param {number | undefined} workers
 * @param {number} populationSize
 */
export function workersFor(workers, populationSize) {
  return Math.min(workers === undefined ? availableParallelism() : checkWorkers(workers), populationSize);
}
