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
 * checkFinite for the named fields of a def the caller built: no object is
 * made per call, which counts where a creature is built thousands of times.
 * @param {string} engine
 * @param {string} what
 * @param {Record<string, unknown>} def
 * @param {readonly string[]} keys
 */
export function checkFields(engine, what, def, keys) {
  for (let i = 0; i < keys.length; i++) {
    const v = def[keys[i]];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(`${engine} ${what}: ${keys[i]} must be a finite number, got ${v}`);
    }
  }
}

/** The finite-number fields of each def (lib/physics-adapter.js), for checkFields. */
export const BOX_FIELDS = Object.freeze(['x', 'y', 'angle', 'halfLength', 'halfWidth', 'density', 'friction']);
export const CIRCLE_FIELDS = Object.freeze(['x', 'y', 'radius', 'density', 'friction']);
export const JOINT_FIELDS = Object.freeze(['x', 'y', 'lowerAngle', 'upperAngle', 'maxMotorTorque', 'motorSpeed']);

/**
 * The error for an id the world never gave out (or gave out before it was destroyed).
 * @param {string} engine
 * @param {string} what
 * @param {'body' | 'joint'} kind
 * @param {unknown} id
 */
export const unknownId = (engine, what, kind, id) => new RangeError(`${engine} ${what}: unknown ${kind} ${id}`);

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
      if (b === undefined) throw unknownId(engine, what, 'body', id);
      return b;
    },
    joint(id, what) {
      const j = joints[id];
      if (j === undefined) throw unknownId(engine, what, 'joint', id);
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

/**
 * Checks a terrain piece's points (lib/physics-adapter.js, TerrainDef): at
 * least two points, finite, x never decreasing, consecutive points apart.
 * @param {string} engine
 * @param {ArrayLike<number>} points  x0, y0, x1, y1, …
 */
export function checkTerrainPoints(engine, points) {
  const n = points?.length;
  if (!(n >= 4) || n % 2 !== 0) throw new RangeError(`${engine} addTerrain: points must hold at least two [x, y] pairs, got ${n} numbers`);
  for (let i = 0; i < n; i++) {
    if (typeof points[i] !== 'number' || !Number.isFinite(points[i])) throw new RangeError(`${engine} addTerrain: points[${i}] must be a finite number, got ${points[i]}`);
  }
  for (let i = 2; i < n; i += 2) {
    if (points[i] < points[i - 2]) throw new RangeError(`${engine} addTerrain: x must not decrease along the points (point ${i / 2} at x = ${points[i]} after ${points[i - 2]})`);
    if (Math.hypot(points[i] - points[i - 2], points[i + 1] - points[i - 1]) < MIN_TERRAIN_SEGMENT) {
      throw new RangeError(`${engine} addTerrain: point ${i / 2} is within ${MIN_TERRAIN_SEGMENT} m of the one before`);
    }
  }
}

/** m: consecutive terrain points closer than this make no segment an engine can collide with (Box2D's linear slop). */
export const MIN_TERRAIN_SEGMENT = 0.005;
