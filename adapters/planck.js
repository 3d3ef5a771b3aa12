// Physics adapter on planck.js, a pure-JavaScript port of Box2D 2.x: no
// WASM, so it runs anywhere JavaScript does. Contract: lib/simulation/physics-adapter.js.
// planck is an optional dependency; this module says how to install it.
import { createRequire } from 'node:module';
import { readFileSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { checkFinite as check, checkBox, checkCircle, checkJoint, checkTerrainPoints, registry } from './shared/checks.js';

const require = createRequire(import.meta.url);

export const name = 'planck';

// planck's module, as far as this adapter uses it. Typed here rather than as
// planck's own types, so that type-checking and the declarations build
// without the optional package installed (as lib/node/render/canvas.js does
// for node-canvas).
/**
 * @typedef {{ x: number, y: number }} PlanckVec2
 * @typedef {object} PlanckShape  a shape a fixture is made of (opaque here)
 * @typedef {PlanckShape & { setPrevVertex: (v: PlanckVec2) => void, setNextVertex: (v: PlanckVec2) => void }} PlanckChain
 * @typedef {object} PlanckContact
 * @property {() => boolean} isTouching
 * @property {() => { pointCount: number }} getManifold
 * @property {(into: null) => { points: PlanckVec2[] }} getWorldManifold
 * @typedef {object} PlanckContactEdge
 * @property {PlanckContactEdge | null} next
 * @property {PlanckBody} other
 * @property {PlanckContact} contact
 * @typedef {object} PlanckBody
 * @property {(shape: PlanckShape, def: { density: number, friction: number, filterGroupIndex?: number }) => unknown} createFixture
 * @property {() => PlanckVec2} getPosition
 * @property {() => number} getAngle
 * @property {() => PlanckVec2} getLinearVelocity
 * @property {() => number} getAngularVelocity
 * @property {() => PlanckContactEdge | null} getContactList
 * @property {(impulse: PlanckVec2, point: PlanckVec2, wake: boolean) => void} applyLinearImpulse
 * @property {() => PlanckVec2} getWorldCenter
 * @typedef {object} PlanckRevoluteJoint
 * @property {(speed: number) => void} setMotorSpeed
 * @property {(torque: number) => void} setMaxMotorTorque
 * @property {() => number} getJointAngle
 * @property {() => number} getJointSpeed
 * @property {(inverseTimeStep: number) => number} getMotorTorque
 * @typedef {object} PlanckWorld
 * @property {(def: { type: 'dynamic' | 'static', position?: PlanckVec2, angle?: number, allowSleep?: boolean }) => PlanckBody} createBody
 * @property {(joint: PlanckRevoluteJoint) => PlanckRevoluteJoint} createJoint
 * @property {(timeStep: number, velocityIterations: number, positionIterations: number) => void} step
 * @typedef {object} PlanckModule
 * @property {new (def: { gravity: PlanckVec2 }) => PlanckWorld} World
 * @property {(x: number, y: number) => PlanckVec2} Vec2
 * @property {new (a: PlanckVec2, b: PlanckVec2) => PlanckShape} Edge
 * @property {new (vertices: PlanckVec2[], loop: boolean) => PlanckChain} Chain
 * @property {new (halfWidth: number, halfHeight: number) => PlanckShape} Box
 * @property {new (radius: number) => PlanckShape} Circle
 * @property {new (def: object, a: PlanckBody, b: PlanckBody, anchor: PlanckVec2) => PlanckRevoluteJoint} RevoluteJoint
 */

/** @param {string} what @param {Record<string, unknown>} values */
const checkFinite = (what, values) => check(name, what, values);

/**
 * A body's pose or velocity as readPose and readVelocity lay it out: x, y, then the angle or its rate.
 * @param {Float64Array} out
 * @param {number} offset
 * @param {{ x: number, y: number }} v
 * @param {number} a
 */
const putState = (out, offset, v, a) => {
  out[offset] = v.x;
  out[offset + 1] = v.y;
  out[offset + 2] = a;
};

/** @type {PlanckModule | undefined} */
let planck;
/** @type {string | undefined} */
let version;

/**
 * @returns {Promise<import('../lib/simulation/physics-adapter.js').Engine>}
 */
export async function createEngine() {
  if (!planck) {
    try {
      planck = require('planck');
      // planck's exports do not include package.json: find it from the entry.
      let dir = dirname(require.resolve('planck'));
      while (!existsSync(join(dir, 'package.json'))) dir = dirname(dir);
      version = JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8')).version;
    } catch (e) {
      throw new Error(`the planck engine needs the planck package: run "npm install planck" (${String(/** @type {Error} */ (e).message).split('\n')[0]})`);
    }
  }
  // both set above, or it threw
  return { name, version: /** @type {string} */ (version), createWorld: (def) => createWorld(/** @type {PlanckModule} */ (planck), def) };
}

/**
 * @param {PlanckModule} pl
 * @param {import('../lib/simulation/physics-adapter.js').WorldDef} def
 * @returns {import('../lib/simulation/physics-adapter.js').World}
 */
function createWorld(pl, def) {
  checkFinite('createWorld', { gx: def.gravity[0], gy: def.gravity[1], timeStep: def.timeStep });
  const { timeStep, velocityIterations, positionIterations } = def;
  let world = new pl.World({ gravity: pl.Vec2(def.gravity[0], def.gravity[1]) });
  /** @type {ReturnType<typeof registry<PlanckBody, PlanckRevoluteJoint>>} */
  const ids = registry(name);
  const { bodies, joints, body, joint, alive, groundCall } = ids;
  /** @type {PlanckBody | null} */
  let ground = null;
  /** @type {PlanckBody | null} */
  let obstacles = null;  // the static body holding the obstacle pieces
  // Creature bodies share a negative group, so they never collide with each
  // other; the ground (group 0) collides with all of them.
  const CREATURE_GROUP = -1;

  /**
   * @param {number} x
   * @param {number} y
   * @param {number} angle
   * @param {PlanckShape} shape
   * @param {number} density
   * @param {number} friction
   * @returns {number} the body's id
   */
  function addDynamic(x, y, angle, shape, density, friction) {
    const b = world.createBody({ type: 'dynamic', position: pl.Vec2(x, y), angle, allowSleep: false });
    b.createFixture(shape, { density, friction, filterGroupIndex: CREATURE_GROUP });
    bodies.push(b);
    return bodies.length - 1;
  }

  return {
    addGround({ friction }) {
      groundCall('addGround', friction);
      ground ??= world.createBody({ type: 'static' });
      ground.createFixture(new pl.Edge(pl.Vec2(-1e4, 0), pl.Vec2(1e4, 0)), { friction, density: 0 });
    },
    addTerrain({ points, friction, obstacle = false }) {
      groundCall('addTerrain', friction);
      checkTerrainPoints(name, points);
      const body = obstacle ? (obstacles ??= world.createBody({ type: 'static' })) : (ground ??= world.createBody({ type: 'static' }));
      // planck's chains collide on both sides, so their direction does not
      // matter; its ghost vertices continue the end segments, as Box2D's do.
      const n = points.length / 2;
      const v = Array.from({ length: n }, (_, i) => pl.Vec2(points[2 * i], points[2 * i + 1]));
      const chain = new pl.Chain(v, false);
      chain.setPrevVertex(pl.Vec2(2 * v[0].x - v[1].x, 2 * v[0].y - v[1].y));
      chain.setNextVertex(pl.Vec2(2 * v[n - 1].x - v[n - 2].x, 2 * v[n - 1].y - v[n - 2].y));
      body.createFixture(chain, { friction, density: 0 });
    },
    addBox(def) {
      alive('addBox');
      checkBox(name, def);
      const { x, y, angle, halfLength, halfWidth, density, friction } = def;
      return addDynamic(x, y, angle, new pl.Box(halfLength, halfWidth), density, friction);
    },
    addCircle(def) {
      alive('addCircle');
      checkCircle(name, def);
      const { x, y, radius, density, friction } = def;
      return addDynamic(x, y, 0, new pl.Circle(radius), density, friction);
    },
    addRevoluteJoint(def) {
      alive('addRevoluteJoint');
      checkJoint(name, def);
      const { bodyA, bodyB, x, y, lowerAngle, upperAngle, enableMotor, maxMotorTorque, motorSpeed } = def;
      const a = body(bodyA, 'addRevoluteJoint');
      const b = body(bodyB, 'addRevoluteJoint');
      const j = world.createJoint(new pl.RevoluteJoint({
        enableLimit: true, lowerAngle, upperAngle, enableMotor, maxMotorTorque, motorSpeed,
      }, a, b, pl.Vec2(x, y)));
      joints.push(j);
      return joints.length - 1;
    },
    setMotorSpeed(id, speed) { joint(id, 'setMotorSpeed').setMotorSpeed(speed); },
    setMaxMotorTorque(id, torque) {
      const j = joint(id, 'setMaxMotorTorque');
      if (!(torque >= 0 && torque < Infinity)) throw new RangeError(`${name} setMaxMotorTorque: torque must be a finite number >= 0, got ${torque}`);
      j.setMaxMotorTorque(torque);
    },
    getJointAngle(id) { return joint(id, 'getJointAngle').getJointAngle(); },
    getJointSpeed(id) { return joint(id, 'getJointSpeed').getJointSpeed(); },
    readPose(id, out, offset) {
      const b = body(id, 'readPose');
      putState(out, offset, b.getPosition(), b.getAngle());
    },
    readVelocity(id, out, offset) {
      const b = body(id, 'readVelocity');
      putState(out, offset, b.getLinearVelocity(), b.getAngularVelocity());
    },
    getMotorTorque(id) {
      // planck reports the motor's impulse over the step; times 1/dt is the torque.
      return joint(id, 'getMotorTorque').getMotorTorque(1 / timeStep);
    },
    isTouchingGround(id) {
      const b = body(id, 'isTouchingGround');
      for (let ce = b.getContactList(); ce; ce = ce.next) {
        if (ce.contact.isTouching() && (ce.other === ground || (obstacles && ce.other === obstacles))) return true;
      }
      return false;
    },
    isTouchingObstacle(id) {
      const b = body(id, 'isTouchingObstacle');
      if (!obstacles) return false;
      for (let ce = b.getContactList(); ce; ce = ce.next) {
        if (ce.contact.isTouching() && ce.other === obstacles) return true;
      }
      return false;
    },
    readGroundContacts(id, out) {
      const b = body(id, 'readGroundContacts');
      const cap = out.length >> 1;
      let k = 0;
      for (let ce = b.getContactList(); ce && k < cap; ce = ce.next) {
        if (!ce.contact.isTouching() || (ce.other !== ground && (!obstacles || ce.other !== obstacles))) continue;
        const count = ce.contact.getManifold().pointCount;
        const wm = ce.contact.getWorldManifold(null);
        for (let i = 0; i < count && k < cap; i++, k++) { out[2 * k] = wm.points[i].x; out[2 * k + 1] = wm.points[i].y; }
      }
      return k;
    },
    applyImpulse(id, ix, iy) {
      const b = body(id, 'applyImpulse');
      checkFinite('applyImpulse', { ix, iy });
      b.applyLinearImpulse(pl.Vec2(ix, iy), b.getWorldCenter(), true);
    },
    step() {
      alive('step');
      world.step(timeStep, velocityIterations, positionIterations);
    },
    destroy() {
      // planck's objects are garbage-collected: dropping every reference is
      // all a world needs.
      if (!ids.destroy()) return;
      world = /** @type {PlanckWorld} */ (/** @type {unknown} */ (null)); // never read again: alive() refuses every call that would
      ground = null;
      obstacles = null;
    },
  };
}

export default { name, createEngine };
