// How many individuals a job carries when the queue's jobSize is 'auto'.
//
// A job costs about 1.1-1.7 ms beyond its evaluations (Redis round trips
// and BullMQ's scripts, measured by bench/queue.js), against evaluations of
// 1-10 ms: a job of one individual doubles the cost of short ones, while a
// generation of few big jobs leaves threads idle (at population 20 and five a
// job, four jobs: no more than four threads, whatever the machines). Each
// worker announces its threads in its BullMQ worker name; a generation is
// then cut into two jobs per thread connected. A worker process evaluates the
// jobs it holds on its own threads (it takes twice as many jobs as it has
// threads), so every thread has work, a faster machine takes more jobs than
// a slower one, and no job is smaller than it needs to be.
import { QUEUE_DEFAULTS } from './defaults.js';

/** Jobs per worker thread connected. */
export const JOBS_PER_THREAD = 2;
/** The largest job 'auto' makes: a stalled job is run again whole. */
export const MAX_AUTO_JOB = 50;
/** The job size when no worker says how many threads it has (none connected yet, or a Redis without CLIENT LIST). */
export const UNKNOWN_THREADS_JOB = 5;

/** The BullMQ worker name of a `skelevo worker` with this many threads. */
/** @param {number} threads */
export const workerName = (threads) => `threads-${threads}`;

/**
 * The threads of the connected workers, from BullMQ's worker list (a Redis
 * client name ends in `:w:<worker name>`); a worker that does not say counts as one.
 * @param {{ rawname?: string }[]} workers  what Queue.getWorkers() gives
 */
export function connectedThreads(workers) {
  let threads = 0;
  for (const w of workers) {
    if (typeof w.rawname !== 'string') continue;
    const m = /:w:threads-(\d+)$/.exec(w.rawname);
    threads += m ? Number(m[1]) : 1;
  }
  return threads;
}

/**
 * @param {number} population  individuals in the generation
 * @param {number} threads     worker threads connected (0: unknown)
 * @param {number | 'auto'} [jobSize]  the run's setting
 */
export function jobSizeFor(population, threads, jobSize = QUEUE_DEFAULTS.jobSize) {
  if (jobSize !== 'auto') return jobSize;
  if (!threads) return UNKNOWN_THREADS_JOB;
  return Math.max(1, Math.min(MAX_AUTO_JOB, Math.ceil(population / (JOBS_PER_THREAD * threads))));
}
