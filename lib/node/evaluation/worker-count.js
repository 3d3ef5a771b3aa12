// How many worker threads a run may have, and how many `auto` picks. More
// threads than cores add no speed, only memory and start-up (each loads its
// own engine: about 23 MB and a third of a second of a core for
// box2d-wasm), and thousands of them exhaust memory before the first
// generation. A few more than cores are harmless and keep fault isolation
// and multi-worker tests possible on small machines, hence the floor of 8.
import { availableParallelism } from 'node:os';
import { ConfigError } from '../../support/errors.js';
import { brief } from '../../support/brief.js';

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
  if (typeof workers !== 'number' || !Number.isInteger(workers) || workers < 1) throw new ConfigError(`expected an integer >= 1, found ${brief(workers)}`, { path });
  const cores = availableParallelism();
  if (workers > maxWorkers(cores)) {
    throw new ConfigError(`expected at most ${maxWorkers(cores)} worker threads on this machine (the larger of ${WORKER_FLOOR} and its ${cores} cores: `
      + `more threads than cores add no speed, only memory and start-up), found ${workers}`, { path });
  }
  return workers;
}

/**
 * `workers` as a run may give it: a count, or 'auto' (the default).
 * @param {unknown} workers
 * @param {string} [path]
 * @returns {number | 'auto'}
 */
export function checkWorkersOption(workers, path = 'workers') {
  if (workers === undefined || workers === 'auto') return 'auto';
  if (typeof workers === 'string') throw new ConfigError(`expected an integer >= 1 or "auto", found ${brief(workers)}`, { path });
  return checkWorkers(workers, path);
}

/**
 * What `auto` picks: one worker per core, but never more than a generation
 * has individuals. With dynamic hand-out (one individual at a time) every
 * worker up to the population then has work each generation; beyond it, a
 * worker would have none. 1 (one core, or a population of one) is inline.
 * @param {number} populationSize  individuals per generation
 * @param {number} [cores]
 */
export function autoWorkers(populationSize, cores = availableParallelism()) {
  return Math.max(1, Math.min(cores, populationSize));
}

/**
 * The worker threads a run uses: as many as asked for (or `auto`'s pick),
 * and never more than a generation has individuals, since it cannot use them.
 * @param {number | 'auto' | undefined} workers
 * @param {number} populationSize
 */
export function workersFor(workers, populationSize) {
  const w = checkWorkersOption(workers);
  return w === 'auto' ? autoWorkers(populationSize) : Math.min(w, populationSize);
}
