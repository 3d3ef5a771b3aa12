// The search space the optimizers beyond the GA see: every gene mapped onto
// the same interval [0, 10], whatever its unit and range, plus which genes
// are integers. Hansen's practical advice for CMA-ES is exactly this: rescale
// every variable to a similar range, e.g. [0, 10], so that one step size
// fits them all. Nothing here knows what a gene means; it reads only the
// gene table's ranges and kinds.
//
// An integer gene with k values divides [0, 10] into k cells of equal width
// 10/k and takes the value of the cell a coordinate falls in, so that a
// uniform coordinate gives a uniform value (the GA's initialisation) and
// every value is as easy to reach as any other. A boolean gene is an integer
// gene with two values.

/** Upper end of every coordinate's box; the lower end is 0. */
export const BOX = 10;

/**
 * @typedef {object} GeneSpace
 * @property {number} dimension
 * @property {boolean[]} integer  whether gene i takes integer values (integers and booleans)
 * @property {number[]} step      width of one value's cell in box units (0 for real genes)
 * @property {number} integerCount
 * @property {number} booleanCount
 * @property {boolean[]} boolean  whether gene i has exactly two values
 * @property {(y: ArrayLike<number>) => number[]} toChromosome  a point of the box → gene values
 * @property {(chromosome: ArrayLike<number>) => number[]} toBox  gene values → the point of the box at the
 *   centre of each integer's cell (a real gene maps exactly)
 */

/**
 * @param {readonly import('./gene.js').Gene[]} genes  the gene of each chromosome position
 * @returns {GeneSpace}
 */
export function createGeneSpace(genes) {
  const n = genes.length;
  const integer = genes.map((g) => g.kind !== 'real');
  const count = genes.map((g) => (g.kind === 'real' ? 0 : g.max - g.min + 1));
  const step = count.map((k) => (k ? BOX / k : 0));
  const boolean = count.map((k) => k === 2);
  return {
    dimension: n,
    integer,
    step,
    boolean,
    integerCount: integer.filter(Boolean).length,
    booleanCount: boolean.filter(Boolean).length,
    toChromosome(y) {
      const c = new Array(n);
      for (let i = 0; i < n; i++) {
        const g = genes[i];
        const t = Math.min(BOX, Math.max(0, y[i]));
        c[i] = count[i]
          ? g.min + Math.min(count[i] - 1, Math.floor((count[i] * t) / BOX))
          // Clamped: min + range × t / 10 can round past max by an ulp.
          : Math.min(g.max, Math.max(g.min, g.min + ((g.max - g.min) * t) / BOX));
      }
      return c;
    },
    toBox(chromosome) {
      const y = new Array(n);
      for (let i = 0; i < n; i++) {
        const g = genes[i];
        y[i] = count[i] ? (chromosome[i] - g.min + 0.5) * step[i] : ((chromosome[i] - g.min) / (g.max - g.min)) * BOX;
      }
      return y;
    },
  };
}
