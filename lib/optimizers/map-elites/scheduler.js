// The scheduler drives a MAP-Elites generation (pyribs' Scheduler): it asks
// each emitter for its share of the batch, and offers every evaluated
// individual to the archive. Neither the archive nor the emitters know about
// each other's internals.

/** @typedef {import('./archive.js').GridArchive} GridArchive */
/** @typedef {import('./archive.js').ArchiveEntry} ArchiveEntry */
/** @typedef {import('./archive.js').ArchiveState} ArchiveState */
/** @typedef {import('./archive.js').DescriptorSpec} DescriptorSpec */
/**
 * @param {{ archive: GridArchive,
 *   emitters: import('./emitters.js').Emitter[] }} parts
 */
export function createScheduler({ archive, emitters }) {
  return {
    archive,
    emitters,
    /**
     * One batch of genotypes, the emitters' shares in order (the first ones
     * take the remainder of an uneven split).
     * @param {number} batchSize
     * @param {import('../../support/random.js').Random} random
     * @returns {{ genotypes: number[][], emitter: number[] }}
     */
    ask(batchSize, random) {
      /** @type {number[][]} */
      const genotypes = [];
      /** @type {number[]} */
      const emitter = [];
      emitters.forEach((e, k) => {
        const share = Math.floor(batchSize / emitters.length) + (k < batchSize % emitters.length ? 1 : 0);
        for (const g of e.ask(archive, share, random)) { genotypes.push(g); emitter.push(k); }
      });
      return { genotypes, emitter };
    },
    /**
     * Offers the evaluated individuals to the archive, in batch order (so an
     * earlier one wins a tie for a cell).
     * @param {(Omit<ArchiveEntry, 'index'> | null)[]} entries  null entries (failed evaluations) are skipped
     */
    tell(entries) {
      return entries.map((e) => (e ? archive.add(e) : { status: /** @type {'rejected'} */ ('rejected'), index: -1 }));
    },
  };
}
