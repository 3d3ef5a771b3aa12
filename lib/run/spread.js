// A generation's spread: percentiles of its scores and of the distances its
// individuals walked, so that a chart can show the population climbing and
// not only its best. Pure arithmetic on values already measured: sorted
// first, so the result depends on the generation's values and never on the
// order in which evaluators returned them.

/** The percentiles a generation's spread holds, in this order. */
export const SPREAD_PERCENTILES = Object.freeze([10, 25, 50, 75, 90]);

/**
 * The p-th percentile (0..100) of sorted values, by each rule a run's files
 * record. Two, because each file has kept its own since it first had one:
 * changing either would change the numbers of runs already written.
 * @type {Readonly<Record<'linear' | 'nearest', (sorted: number[], p: number) => number>>}
 */
const AT = Object.freeze({
  // between closest ranks (the default of R and NumPy): generations.jsonl's spread
  linear: (sorted, p) => {
    const at = (sorted.length - 1) * (p / 100);
    const lo = Math.floor(at);
    const hi = Math.min(lo + 1, sorted.length - 1);
    return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo);
  },
  // by nearest rank, always a score some individual had: champions.jsonl's spread
  nearest: (sorted, p) => sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil((p / 100) * sorted.length) - 1))],
});

/**
 * Percentiles of the finite values, in the order of `ps`, whatever order the
 * values come in; null when there are none.
 * @param {number[]} values
 * @param {readonly number[]} [ps]  in 0..100
 * @param {keyof typeof AT} [rule]
 * @returns {number[] | null}
 */
export function percentiles(values, ps = SPREAD_PERCENTILES, rule = 'linear') {
  const sorted = values.filter(Number.isFinite).sort((a, b) => a - b);
  if (!sorted.length) return null;
  return ps.map((p) => AT[rule](sorted, p));
}

/**
 * @typedef {object} GenerationSpread
 * @property {number[]} score  p10, p25, p50, p75, p90 of the scores the optimizer ranked
 * @property {number[] | null} distance  the same of the head's distance from its start at the
 *   end, m, over the individuals whose evaluation did not fail (null when every one failed)
 */

/**
 * @param {number[]} scores  the generation's scores (failed ones as the optimizer ranked them)
 * @param {{ distance?: number, failed?: string }[]} results  its evaluations
 * @returns {GenerationSpread}
 */
export function generationSpread(scores, results) {
  const walked = results.filter((r) => !r.failed && typeof r.distance === 'number').map((r) => /** @type {number} */ (r.distance));
  return { score: /** @type {number[]} */ (percentiles(scores)), distance: percentiles(walked) };
}
