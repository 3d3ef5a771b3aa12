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

/**
 * Where JSON text first nests deeper than `max` (the offset of the bracket
 * too many), or -1: found before the parse, which would otherwise build
 * every level first (a document of many values a hundred thousand deep
 * took gigabytes to parse). One pass; brackets inside strings do not count.
 * @param {string} text
 * @param {number} max
 */
export function textDepthBeyond(text, max) {
  let depth = 0;
  const n = text.length;
  for (let i = 0; i < n; i++) {
    const c = text.charCodeAt(i);
    if (c === 34) { // a string: to its closing quote, past escapes
      for (i++; i < n; i++) {
        const d = text.charCodeAt(i);
        if (d === 92) i++;
        else if (d === 34) break;
      }
    } else if (c === 91 || c === 123) {
      if (++depth > max) return i;
    } else if (c === 93 || c === 125) depth--;
  }
  return -1;
}
