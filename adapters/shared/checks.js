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
 * checkFinite for the named fields of a def the caller built, without
 * making an object per call.
 * @param {string} engine
 * @param {string} what
 * @param {Record<string, unknown>} def
 * @param {readonly string[]} keys
 */
function checkFields(engine, what, def, keys) {
  for (const k of keys) {
    const v = def[k];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(`${engine} ${what}: ${k} must be a finite number, got ${v}`);
    }
  }
}

// The checks of the defs a creature is built from, run thousands of times a
// second: each field is read by name (a keyed read of changing names is a
// slow, generic lookup), and only a def that fails goes through
// checkFields to name the field. Number.isFinite is false for non-numbers.
const finite = Number.isFinite;
const BOX_FIELDS = Object.freeze(['x', 'y', 'angle', 'halfLength', 'halfWidth', 'density', 'friction']);
const CIRCLE_FIELDS = Object.freeze(['x', 'y', 'radius', 'density', 'friction']);
const JOINT_FIELDS = Object.freeze(['x', 'y', 'lowerAngle', 'upperAngle', 'maxMotorTorque', 'motorSpeed']);

/** @param {string} engine @param {import('../../lib/simulation/physics-adapter.js').BoxDef} d */
export function checkBox(engine, d) {
  if (!(finite(d.x) && finite(d.y) && finite(d.angle) && finite(d.halfLength) && finite(d.halfWidth) && finite(d.density) && finite(d.friction))) {
    checkFields(engine, 'addBox', /** @type {any} */ (d), BOX_FIELDS);
  }
}

/** @param {string} engine @param {import('../../lib/simulation/physics-adapter.js').CircleDef} d */
export function checkCircle(engine, d) {
  if (!(finite(d.x) && finite(d.y) && finite(d.radius) && finite(d.density) && finite(d.friction))) {
    checkFields(engine, 'addCircle', /** @type {any} */ (d), CIRCLE_FIELDS);
  }
}

/** @param {string} engine @param {import('../../lib/simulation/physics-adapter.js').JointDef} d */
export function checkJoint(engine, d) {
  if (!(finite(d.x) && finite(d.y) && finite(d.lowerAngle) && finite(d.upperAngle) && finite(d.maxMotorTorque) && finite(d.motorSpeed))) {
    checkFields(engine, 'addRevoluteJoint', /** @type {any} */ (d), JOINT_FIELDS);
  }
}

/**
 * The error for an id the world never gave out (or gave out before it was destroyed).
 * @param {string} engine
 * @param {string} what
 * @param {'body' | 'joint'} kind
 * @param {unknown} id
 */
export const unknownId = (engine, what, kind, id) => new RangeError(`${engine} ${what}: unknown ${kind} ${id}`);

/**
 * Id → object lookups with a clear error for unknown ids. B and J are what the
 * engine holds for a body and a joint; a caller names them by the type it
 * declares the registry with (inferred from that), else they stay unknown.
 * @template [B=unknown]
 * @template [J=unknown]
 * @param {string} engine
 */
export function registry(engine) {
  /** @type {B[]} */
  const bodies = [];
  /** @type {J[]} */
  const joints = [];
  let destroyed = false;
  /** @param {string} what */
  const alive = (what) => {
    if (destroyed) throw new Error(`${engine} ${what}: world was destroyed`);
  };
  return {
    bodies,
    joints,
    /** @param {number} id @param {string} what */
    body(id, what) {
      const b = bodies[id];
      if (b === undefined) throw unknownId(engine, what, 'body', id);
      return b;
    },
    /** @param {number} id @param {string} what */
    joint(id, what) {
      const j = joints[id];
      if (j === undefined) throw unknownId(engine, what, 'joint', id);
      return j;
    },
    alive,
    /**
     * What addGround and addTerrain check first, in this order: the world, then the friction.
     * @param {string} what
     * @param {number} friction
     */
    groundCall(what, friction) {
      alive(what);
      checkFinite(engine, what, { friction });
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
 * Checks a terrain piece's points (lib/simulation/physics-adapter.js, TerrainDef): at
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
