// The JavaScript runtime a result was computed on. The core computes its
// transcendental functions with lib/math, the same bits on every runtime, so
// a result should not depend on it; it is recorded still, and named when a
// replay differs, because that is the first thing to ask then.
// Read from globals (no imports), so the core still runs in a browser.

/**
 * @typedef {{ node?: string, v8?: string, userAgent?: string }} RuntimeIdentity
 */

/** @returns {RuntimeIdentity} */
export function runtimeIdentity() {
  const versions = /** @type {any} */ (globalThis).process?.versions;
  if (versions?.node) return { node: versions.node, v8: versions.v8 };
  return { userAgent: /** @type {any} */ (globalThis).navigator?.userAgent ?? 'unknown' };
}

/** Whether two runtimes compute Math the same way, as far as we can tell: the same V8, or the same browser. @param {RuntimeIdentity | undefined} a @param {RuntimeIdentity | undefined} b */
export function sameRuntime(a, b) {
  if (!a || !b) return false;
  return a.v8 !== undefined ? a.v8 === b.v8 : a.userAgent === b.userAgent;
}

/** `Node 20.20.2 (V8 11.3.244.8-node.33)`, for messages. @param {RuntimeIdentity | undefined} r */
export function describeRuntime(r) {
  if (!r) return 'an unrecorded runtime';
  return r.node ? `Node ${r.node} (V8 ${r.v8})` : r.userAgent ?? 'an unknown runtime';
}
