// Evaluation results as fixed-width rows of a Float64Array, so that a
// batch's results cross the thread boundary as one transferred buffer.
const FAILURES = ['', 'physics-explosion'];

/** Numbers per result: total, distance, backtrack, headContact, time, steps, flags, failure code. */
export const RESULT_WIDTH = 8;

/**
 * @param {import('../evaluator.js').EvaluationResult} r
 * @param {Float64Array | number[]} out
 * @param {number} o  offset
 */
export function packResult(r, out, o) {
  const f = r.fitness;
  out[o] = f.total; out[o + 1] = f.distance; out[o + 2] = f.backtrack; out[o + 3] = f.headContact; out[o + 4] = f.time;
  out[o + 5] = r.steps;
  out[o + 6] = (r.goalReached ? 1 : 0) | (r.headTouched ? 2 : 0);
  const code = r.failed ? FAILURES.indexOf(r.failed) : 0;
  // A failure with a text of its own (an engine's error) has no code here.
  // An inline evaluator's result still holds the error it came from: raising
  // that fails the packer's job as the engine's throw itself would have.
  if (code < 0) throw r.error ?? new Error(`unknown failure kind "${r.failed}"`);
  out[o + 7] = code;
}

/**
 * @param {Float64Array} a
 * @param {number} o
 * @returns {import('../evaluator.js').EvaluationResult}
 */
export function unpackResult(a, o) {
  const r = {
    fitness: { total: a[o], distance: a[o + 1], backtrack: a[o + 2], headContact: a[o + 3], time: a[o + 4] },
    steps: a[o + 5],
    goalReached: (a[o + 6] & 1) === 1,
    headTouched: (a[o + 6] & 2) === 2,
  };
  if (a[o + 7]) r.failed = FAILURES[a[o + 7]];
  return r;
}
