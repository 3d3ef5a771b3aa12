/**
 * The physics adapter contract. The core (everything under `lib/`) talks to a
 * physics engine only through these shapes; engines live under `adapters/`.
 * This file holds types and one runtime check, never an engine import.
 *
 * Units and conventions: metres, kilograms, seconds, radians; y points up,
 * x points towards the goal; angles are counter-clockwise. The ground is
 * either the line y = 0 (addGround) or static terrain pieces (addTerrain):
 * polylines given left to right, solid below them and free space above.
 *
 * An adapter module exports `name` (string) and `createEngine(options)`,
 * which loads the engine once (WASM, if any) and resolves to an {@link Engine}.
 *
 * @module physics-adapter
 */

/**
 * @typedef {object} TerrainDef  A static piece of ground: a chain of segments.
 * @property {ArrayLike<number>} points  x0, y0, x1, y1, … m: at least two points, left to right
 *   (x never decreases; equal x is a vertical wall), consecutive points at least 5 mm apart.
 *   The solid side is below the chain: bodies above it rest on it and slide along it.
 * @property {number} friction
 * @property {boolean} [obstacle]  an obstacle (a stump) rather than ground: contact with it
 *   is reported by isTouchingObstacle as well as isTouchingGround
 */

/**
 * @typedef {object} WorldDef
 * @property {[number, number]} gravity        m/s²
 * @property {number} timeStep                 s, fixed for the world's life
 * @property {number} velocityIterations
 * @property {number} positionIterations
 */

/**
 * @typedef {object} BoxDef    A dynamic box: one creature bone.
 * @property {number} x        centre, m
 * @property {number} y        centre, m
 * @property {number} angle    rad, of the box's long axis
 * @property {number} halfLength  m, along the long axis
 * @property {number} halfWidth   m, across it
 * @property {number} density  kg/m²
 * @property {number} friction
 */

/**
 * @typedef {object} CircleDef A dynamic circle: the creature's head.
 * @property {number} x
 * @property {number} y
 * @property {number} radius
 * @property {number} density
 * @property {number} friction
 */

/**
 * @typedef {object} JointDef  A revolute joint with limits and a motor. The
 *   joint angle is measured from the bodies' relative angle at creation, so it
 *   starts at 0; limits are relative to that pose.
 * @property {number} bodyA    parent body id
 * @property {number} bodyB    child body id
 * @property {number} x        anchor in world coordinates, m
 * @property {number} y
 * @property {number} lowerAngle  rad, <= 0
 * @property {number} upperAngle  rad, >= 0
 * @property {boolean} enableMotor
 * @property {number} maxMotorTorque N·m
 * @property {number} motorSpeed     rad/s
 */

/**
 * @typedef {object} World
 * Every body added with addBox/addCircle belongs to the one creature: those
 * bodies never collide with each other, and all of them collide with the
 * ground and every terrain piece. Ids are small integers, dense from 0, in
 * order of creation.
 * @property {(def: {friction: number}) => void} addGround  the plane y = 0
 * @property {(def: TerrainDef) => void} addTerrain  a static terrain piece; call it once per piece
 *   (a world may have several: the ground, and each obstacle)
 * @property {(def: BoxDef) => number} addBox
 * @property {(def: CircleDef) => number} addCircle
 * @property {(def: JointDef) => number} addRevoluteJoint
 * @property {(joint: number, speed: number) => void} setMotorSpeed rad/s
 * @property {(joint: number, torque: number) => void} setMaxMotorTorque  N·m, >= 0: the most torque the joint's
 *   motor may apply from the next step on (it was made with maxMotorTorque). With a speed the joint cannot
 *   reach, the motor then applies exactly this torque: a torque-driven joint
 * @property {(joint: number) => number} getJointAngle  rad, 0 at creation
 * @property {(joint: number) => number} getJointSpeed  rad/s
 * @property {(body: number, out: Float64Array, offset: number) => void} readPose
 *   writes x, y, angle of the body's origin (its centre) at out[offset..offset+2]
 * @property {(body: number) => boolean} isTouchingGround  true once the body's
 *   shape is in contact with the ground, or any terrain piece, after the last step
 * @property {(body: number) => boolean} isTouchingObstacle  true once it is in contact
 *   with a piece added with `obstacle: true` after the last step
 * @property {(body: number, out: Float64Array) => number} readGroundContacts  writes the world points (x, y
 *   pairs, m) where the body touches the ground or any terrain piece after the last step, as the engine's
 *   contact manifolds give them, into out (at most out.length / 2 of them), and returns how many it wrote:
 *   0 when it touches nothing. A box resting flat has two, a box on its corner one
 * @property {(body: number, out: Float64Array, offset: number) => void} readVelocity
 *   writes vx, vy (m/s, of the body's origin, its centre) and ω (rad/s, counter-clockwise)
 *   at out[offset..offset+2]
 * @property {(joint: number) => number} getMotorTorque  N·m: the torque the joint's motor
 *   applied over the last step (on body B, counter-clockwise positive; 0 without a motor)
 * @property {(body: number, ix: number, iy: number) => void} applyImpulse  applies a linear impulse
 *   (N·s) at the body's centre, now: its velocity changes at once by the impulse over its mass (a push,
 *   for disturbance trials)
 * @property {() => void} step  advances by the world's fixed time step
 * @property {() => void} destroy  frees everything the world made; the world
 *   must not be used afterwards
 */

/**
 * @typedef {object} Engine
 * @property {string} name
 * @property {string} version    the engine package's version
 * @property {string} [build]    which build of the engine, when it has several
 * @property {(def: WorldDef) => World} createWorld
 * @property {() => { nativeBytes: number, heapTop?: number, wrappers?: number }} [memory]
 *   optional, for leak tests: native memory reserved by the engine (WASM
 *   memory only grows), the address where a large allocation would land
 *   (rises when anything leaks), and live binding wrappers
 * @property {string} [specifier]  set by loadEngine: the module worker threads import to load it again
 * @property {string} [adapter]    set by loadEngine: the adapter's name, by which queue workers find it
 */

/**
 * An engine as a caller may name it: a built-in name ('box2d-wasm', 'planck'),
 * a module path ('./my-adapter.js'), an adapter module, or a loaded Engine.
 * @typedef {string | AdapterModule | Engine} EngineSpec
 */

/**
 * @typedef {object} AdapterModule
 * @property {string} name
 * @property {(options?: object) => Promise<Engine>} createEngine
 */

const WORLD_METHODS = ['addGround', 'addTerrain', 'addBox', 'addCircle', 'addRevoluteJoint', 'setMotorSpeed', 'setMaxMotorTorque',
  'getJointAngle', 'getJointSpeed', 'readPose', 'readVelocity', 'getMotorTorque', 'isTouchingGround', 'isTouchingObstacle', 'readGroundContacts', 'applyImpulse', 'step', 'destroy'];

/**
 * Checks that an object has the adapter module's shape, so that a broken
 * third-party adapter fails at load with a message instead of mid-run.
 * @param {unknown} mod  whatever the module exported: this is the check
 * @param {string} where  how to name it in the error
 * @returns {AdapterModule}
 */
export function checkAdapterModule(mod, where) {
  const m = /** @type {Partial<AdapterModule> | null | undefined} */ (mod);
  if (!m || typeof m.createEngine !== 'function' || typeof m.name !== 'string') {
    throw new TypeError(`${where}: a physics adapter must export "name" (string) and "createEngine" (function)`);
  }
  return /** @type {AdapterModule} */ (m);
}

/**
 * Checks a world returned by an engine for the contract's methods.
 * @param {any} world
 * @param {string} engineName
 * @returns {World}
 */
export function checkWorld(world, engineName) {
  for (const m of WORLD_METHODS) {
    if (!world || typeof world[m] !== 'function') {
      throw new TypeError(`engine ${engineName}: world is missing method "${m}"`);
    }
  }
  return world;
}
