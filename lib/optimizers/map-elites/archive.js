// MAP-Elites' archive (Mouret & Clune 2015): a grid over a behaviour space,
// holding in each cell the best individual whose behaviour fell there. It
// knows descriptors and scores, not how individuals were made: emitters
// propose, a scheduler adds (pyribs' split of archive, emitters, scheduler).

/**
 * @typedef {object} DescriptorSpec  the behaviour space: one entry per dimension
 * @property {string[]} names    what each coordinate measures (see descriptors.js)
 * @property {[number, number][]} ranges  the span of each coordinate; values outside fall in the edge cells
 * @property {number[]} bins     cells along each coordinate
 */

/**
 * @typedef {object} ArchiveEntry
 * @property {number} index        the cell
 * @property {number[]} descriptor  the behaviour measured (not the cell's centre)
 * @property {number[]} chromosome
 * @property {number[]} genotype   the point of the normalised box it was sampled at
 * @property {number} score
 * @property {number} generation
 * @property {unknown} [details]
 */

/**
 * @typedef {object} ArchiveState  plain data, JSON-safe
 * @property {ArchiveEntry[]} cells  filled cells, by index
 */

/** @typedef {ReturnType<typeof createGridArchive>} GridArchive */

/**
 * @param {DescriptorSpec} spec
 * @param {{ state?: ArchiveState }} [options]
 */
export function createGridArchive(spec, { state } = {}) {
  const { ranges, bins } = spec;
  const dims = bins.length;
  const cellCount = bins.reduce((a, b) => a * b, 1);
  /** @type {Map<number, ArchiveEntry>} */
  const cells = new Map();
  for (const c of state?.cells ?? []) cells.set(c.index, structuredClone(c));

  /**
   * The cell of a descriptor, row-major over the dimensions (the last
   * varies fastest), or -1 when a coordinate is not a number.
   * @param {ArrayLike<number>} d
   */
  function indexOf(d) {
    if (d.length !== dims) return -1;
    let index = 0;
    for (let k = 0; k < dims; k++) {
      if (!Number.isFinite(d[k])) return -1;
      const [lo, hi] = ranges[k];
      const b = Math.min(bins[k] - 1, Math.max(0, Math.floor(((d[k] - lo) / (hi - lo)) * bins[k])));
      index = index * bins[k] + b;
    }
    return index;
  }

  /**
   * The grid coordinates of a cell.
   * @param {number} index
   * @returns {number[]}
   */
  function binsOf(index) {
    const out = new Array(dims);
    for (let k = dims - 1; k >= 0; k--) { out[k] = index % bins[k]; index = Math.floor(index / bins[k]); }
    return out;
  }

  return {
    spec,
    cellCount,
    indexOf,
    binsOf,
    /** Filled cells. */
    get size() { return cells.size; },
    /** Share of cells filled. */
    get coverage() { return cells.size / cellCount; },
    /**
     * Offers an individual to its cell: it stays if the cell is empty or
     * holds a lower score. Equal scores keep the incumbent (found first).
     * @param {Omit<ArchiveEntry, 'index'>} entry
     * @returns {{ status: 'new' | 'improved' | 'rejected', index: number }}
     */
    add(entry) {
      const index = indexOf(entry.descriptor);
      if (index < 0) return { status: 'rejected', index };
      const old = cells.get(index);
      if (old && !(entry.score > old.score)) return { status: 'rejected', index };
      cells.set(index, { index, ...entry });
      return { status: old ? 'improved' : 'new', index };
    },
    /** @param {number} index */
    get(index) { return cells.get(index); },
    /** Filled cells, by index. @returns {ArchiveEntry[]} */
    entries() { return [...cells.values()].sort((a, b) => a.index - b.index); },
    /**
     * QD-score: the sum over filled cells of score − offset, with the offset
     * below every score an individual can get, so that filling a cell never
     * lowers it (Pugh et al. 2016; pyribs' qd_score_offset).
     * @param {number} offset
     */
    qdScore(offset) {
      let sum = 0;
      for (const c of this.entries()) sum += Math.max(0, c.score - offset);
      return sum;
    },
    /**
     * `count` filled cells drawn uniformly, with replacement (MAP-Elites'
     * parent selection).
     * @param {number} count
     * @param {import('../../support/random.js').Random} random
     */
    sample(count, random) {
      const all = this.entries();
      return Array.from({ length: count }, () => all[random.int(all.length)]);
    },
    /** @returns {ArchiveState} */
    getState() { return { cells: structuredClone(this.entries()) }; },
  };
}
