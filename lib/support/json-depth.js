// How deep a JSON value nests its arrays and objects. JSON.parse reads any
// depth, but what comes after it does not: JSON.stringify, structuredClone,
// the schema validator and every walk over a document recurse, and a value a
// million levels deep (two megabytes of brackets) overflows their stack with
// a RangeError in the middle of a listing or a reply. The deepest document
// skelevo writes nests well under the limit (lib/support/limits.js, jsonDepth).
// The walk keeps its own stack, so it cannot overflow itself, and visits each
// value once.

/**
 * Where `value` nests deeper than `max`, or null. A first walk only counts
 * (a document of 200,000 points is 200,000 arrays: naming each one's path
 * would cost more than the rest of its checks); the path of the first value
 * too deep is found by a second walk, once there is one to name.
 * @param {unknown} value
 * @param {number} max
 * @returns {{ path: string, depth: number } | null}  path: the first value past the limit
 */
export function depthProblem(value, max) {
  if (!beyond(value, max)) return null;
  /** @type {[unknown, number, string][]} */
  const stack = [[value, 0, '']];
  while (stack.length) {
    const [v, depth, path] = /** @type {[unknown, number, string]} */ (stack.pop());
    if (depth >= max) return { path, depth: depth + 1 };
    // only the way down to the first value too deep is walked here: the rest was counted
    const deep = /** @param {unknown} c */ (c) => c !== null && typeof c === 'object' && beyond(c, max - depth - 1);
    if (Array.isArray(v)) {
      const i = v.findIndex(deep);
      stack.push([v[i], depth + 1, `${path}[${i}]`]);
    } else {
      const k = Object.keys(/** @type {object} */ (v)).find((key) => deep(/** @type {any} */ (v)[key]));
      stack.push([/** @type {any} */ (v)[/** @type {string} */ (k)], depth + 1, path ? `${path}.${k}` : /** @type {string} */ (k)]);
    }
  }
  return null;
}

/** Whether `value` has a value nested past `max` levels, counted with a stack of its own. @param {unknown} value @param {number} max */
function beyond(value, max) {
  if (value === null || typeof value !== 'object') return false;
  const values = [value];
  const depths = [0];
  while (values.length) {
    const v = /** @type {any} */ (values.pop());
    const depth = /** @type {number} */ (depths.pop());
    if (depth >= max) return true;
    if (Array.isArray(v)) {
      for (let i = 0; i < v.length; i++) {
        const c = v[i];
        if (c !== null && typeof c === 'object') { values.push(c); depths.push(depth + 1); }
      }
    } else {
      for (const k in v) {
        if (!Object.hasOwn(v, k)) continue;
        const c = v[k];
        if (c !== null && typeof c === 'object') { values.push(c); depths.push(depth + 1); }
      }
    }
  }
  return false;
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
