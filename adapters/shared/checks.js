// Argument checks every adapter makes the same way, so that a bad call gives
// the same clear error whatever the engine (the conformance suite checks it).

/**
 * @param {string} engine  adapter name, for the message
 * @param {string} what    the method
 * @param {Record<string, unknown>} values
 */
export function checkFinite(engine, what, values) {
  for (const [k, v] of Object.entries(values)) {
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(`${engine} ${what}: ${k} must be a finite number, got ${v}`);
    }
  }
}

/**
 * Id → object lookups with a clear error for unknown ids.
 * @param {string} engine
 */
export function registry(engine) {
  const bodies = [];
  const joints = [];
  let destroyed = false;
  return {
    bodies,
    joints,
    body(id, what) {
      const b = bodies[id];
      if (b === undefined) throw new RangeError(`${engine} ${what}: unknown body ${id}`);
      return b;
    },
    joint(id, what) {
      const j = joints[id];
      if (j === undefined) throw new RangeError(`${engine} ${what}: unknown joint ${id}`);
      return j;
    },
    alive(what) {
      if (destroyed) throw new Error(`${engine} ${what}: world was destroyed`);
    },
    /** @returns {boolean} whether this call destroyed it (false if it already was) */
    destroy() {
      if (destroyed) return false;
      destroyed = true;
      bodies.length = 0;
      joints.length = 0;
      return true;
    },
  };
}
