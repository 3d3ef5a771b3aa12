// The order in which a generation's individuals are handed out: longest
// first, by a guess at each one's length. A worker that takes a long
// evaluation last keeps the generation waiting while the others idle; taken
// first, it runs while the others share out the short ones.
//
// The guess is the parents' lengths: the GA breeds a child by crossover
// (which copies genes) and mutation (which redraws some), so a child's
// parents are the recent individuals it shares the most exact genes with. An
// optimizer whose children share no genes with earlier individuals (CMA-ES
// samples every gene afresh) gets no guess, and its individuals go out in
// order. Measured on recorded generations (bench/barrier.js): on two workers
// it saves 2-3% of a snake generation and nothing on the human, against
// 1-8% for the true lengths, which nobody knows in advance. The order never
// changes a result: results are placed by index.

/** Individuals remembered as possible parents: the last two generations (an elite may be older, and is missed). */
const REMEMBER = 2;
/** A child is taken to descend from an individual only if it shares at least this share of its genes. */
const MIN_SHARED = 0.25;

export function createCostOrder() {
  /** @type {{ chromosome: ArrayLike<number>, steps: number }[][]} */
  let past = [];
  return {
    /**
     * Indices 0 … n − 1, longest guess first (ties, and no guess, in index order).
     * @param {ArrayLike<number>[]} chromosomes
     */
    order(chromosomes) {
      const n = chromosomes.length;
      const idx = Array.from({ length: n }, (_, i) => i);
      const known = past.flat();
      if (!known.length || !n) return idx;
      const genes = chromosomes[0].length;
      const min = MIN_SHARED * genes;
      // A plain comparison of every child with every remembered individual:
      // at 20 × 40 × 77 genes, faster than any index (measured).
      const guess = chromosomes.map((c) => {
        let a = -1;
        let sa = -1;
        let b = -1;
        let sb = -1;
        for (let j = 0; j < known.length; j++) {
          const k = known[j].chromosome;
          let same = 0;
          for (let g = 0; g < genes; g++) if (c[g] === k[g]) same += 1;
          if (same > sa) { b = a; sb = sa; a = j; sa = same; } else if (same > sb) { b = j; sb = same; }
        }
        let longest = -1;
        if (sa >= min) longest = known[a].steps;
        if (sb >= min) longest = Math.max(longest, known[b].steps);
        return longest;
      });
      return idx.sort((x, y) => guess[y] - guess[x] || x - y);
    },
    /**
     * Remembers a generation's individuals and their lengths.
     * @param {ArrayLike<number>[]} chromosomes
     * @param {{ steps: number }[]} results
     */
    learn(chromosomes, results) {
      past = [...past.slice(1 - REMEMBER), chromosomes.map((chromosome, i) => ({ chromosome, steps: results[i].steps }))];
    },
  };
}
