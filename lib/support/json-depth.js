// How deep a JSON value nests its arrays and objects. JSON.parse reads any
// depth, but what comes after it does not: JSON.stringify, structuredClone,
// the schema validator and every walk over a document recurse, and a value a
// million levels deep (two megabytes of brackets) overflows their stack with
// a RangeError in the middle of a listing or a reply. The deepest document
// skelevo writes nests well under the limit (lib/support/limits.js, jsonDepth).
// The walk keeps its own stack, so it cannot overflow itself, and visits each
// value once.

/**
 * Where `value` nests deeper than `max`, or null.
 * @param {unknown} value
 * @param {number} max
 * @returns {{ path: string, depth: number } | null}  path: the first value past the limit
 */
export function depthProblem(value, max) {
  /** @type {[unknown, number, string][]} */
  const stack = [[value, 0, '']];
  while (stack.length) {
    const [v, depth, path] = /** @type {[unknown, number, string]} */ (stack.pop());
    if (v === null || typeof v !== 'object') continue;
    if (depth >= max) return { path, depth: depth + 1 };
    if (Array.isArray(v)) {
      for (let i = v.length - 1; i >= 0; i--) if (v[i] !== null && typeof v[i] === 'object') stack.push([v[i], depth + 1, `${path}[${i}]`]);
    } else {
      for (const k of Object.keys(v)) {
        const c = /** @type {any} */ (v)[k];
        if (c !== null && typeof c === 'object') stack.push([c, depth + 1, path ? `${path}.${k}` : k]);
      }
    }
  }
  return null;
}
