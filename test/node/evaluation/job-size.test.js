// The queue's job size under 'auto': two jobs per worker thread connected.
import { describe, it, expect } from 'vitest';
import { jobSizeFor, connectedThreads, workerName, UNKNOWN_THREADS_JOB, MAX_AUTO_JOB } from '../../../lib/node/queue/job-size.js';

describe('queue job size', () => {
  it('cuts a generation into two jobs per thread, within [1, the largest auto job]', () => {
    expect(jobSizeFor(20, 2)).toBe(5);      // one 2-core worker: as before
    expect(jobSizeFor(100, 2)).toBe(25);    // few threads, big jobs: less overhead
    expect(jobSizeFor(20, 32)).toBe(1);     // many threads: every one has work
    expect(jobSizeFor(100, 16)).toBe(4);
    expect(jobSizeFor(10_000, 1)).toBe(MAX_AUTO_JOB);
    expect(jobSizeFor(100, 0)).toBe(UNKNOWN_THREADS_JOB); // nobody says: the old default
    expect(jobSizeFor(100, 64, 7)).toBe(7); // a number is a number
  });

  it('counts the threads the connected workers announce in their names', () => {
    const named = (threads) => ({ rawname: `bull:c2tlbGV2by1ldmFsdWF0ZQ==:w:${workerName(threads)}` });
    expect(connectedThreads([named(4), named(2), { rawname: 'bull:x:w:someone-else' }, { name: 'GCP does not support client list' }])).toBe(7);
    expect(connectedThreads([])).toBe(0);
  });
});
