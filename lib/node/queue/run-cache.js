// The runs a queue worker has set up (engine loaded, threads started), kept
// for the few runs it served last. A run is closed only once no job of it is
// under way: closing the threads of a job in flight would fail that job.

/**
 * @template {{ close(): Promise<void> }} R
 * @param {object} options
 * @param {number} options.keep  runs kept set up; more are closed as soon as they are idle
 * @param {(runId: string) => Promise<R>} options.open  sets a run up
 * @param {(runId: string) => void} [options.onClose]
 */
export function createRunCache({ keep, open, onClose = () => {} }) {
  /** @type {Map<string, { ready: Promise<R>, jobs: number }>} runId → { ready, jobs }, in order of last use (oldest first) */
  const entries = new Map();

  /** @param {string} runId @param {{ ready: Promise<R>, jobs: number }} entry */
  function closeEntry(runId, entry) {
    entries.delete(runId);
    return entry.ready.then((run) => run.close()).then(() => onClose(runId), () => {});
  }

  // Called whenever a job starts or ends, so an evicted run that was busy is
  // closed when its last job ends.
  function trim() {
    for (const [runId, entry] of entries) {
      if (entries.size <= keep) return;
      if (entry.jobs === 0) closeEntry(runId, entry);
    }
  }

  return {
    /**
     * Runs fn with the run set up, counting it as in flight until fn settles.
     * @template T
     * @param {string} runId
     * @param {(run: R) => Promise<T>} fn
     * @returns {Promise<T>}
     */
    async use(runId, fn) {
      let entry = entries.get(runId);
      if (entry) {
        entries.delete(runId);
      } else {
        entry = { ready: open(runId), jobs: 0 };
        // a run that could not be set up is tried again by its next job
        entry.ready.catch(() => { if (entries.get(runId) === entry) entries.delete(runId); });
      }
      entries.set(runId, entry);
      entry.jobs += 1;
      trim();
      try {
        return await fn(await entry.ready);
      } finally {
        entry.jobs -= 1;
        trim();
      }
    },
    /** run ids set up now, oldest use first */
    runs: () => [...entries.keys()],
    /** Closes every run; call once no job is under way. */
    async close() {
      await Promise.all([...entries].map(([runId, entry]) => closeEntry(runId, entry)));
    },
  };
}
