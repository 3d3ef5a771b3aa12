// Physics adapter on box2d-wasm (Box2D 2.4 compiled to WebAssembly).
// Contract: lib/physics-adapter.js. Memory model: every object we `new` is
// destroyed right after use, bodies and joints belong to the world, and the
// binding's wrapper caches (one JS object per C++ pointer) are pruned when a
// world is destroyed so that thousands of evaluations keep a flat heap.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { checkFinite as check, checkTerrainPoints, registry } from './shared/checks.js';

const require = createRequire(import.meta.url);

export const name = 'box2d-wasm';

// The non-SIMD build: it runs on every WebAssembly host, so an elite recorded
// on one machine replays bit-for-bit on another (the SIMD build may differ in
// the last bits, and not every host has SIMD).
const BUILD = 'Box2D.wasm';

/** @type {Promise<any> | undefined} */
let loading;

function loadBox2D() {
  if (!loading) {
    /** @type {(options: { wasmBinary: Uint8Array }) => Promise<any>} */
    const factory = require('box2d-wasm/dist/umd/Box2D.js');
    const wasmBinary = readFileSync(require.resolve(`box2d-wasm/dist/umd/${BUILD}`));
    // Emscripten's Node glue installs process-wide handlers that rethrow
    // every uncaught error and unhandled rejection; they are not ours to
    // install, and they would turn a handled rejection elsewhere into a crash.
    const before = {
      uncaughtException: new Set(process.listeners('uncaughtException')),
      unhandledRejection: new Set(process.listeners('unhandledRejection')),
    };
    loading = factory({ wasmBinary }).then((box2d) => {
      for (const [event, had] of Object.entries(before)) {
        /** @type {Function[]} */ (process.listeners(/** @type {any} */ (event)))
          .filter((l) => !/** @type {Set<unknown>} */ (had).has(l)).forEach((l) => process.removeListener(event, /** @type {any} */ (l)));
      }
      return box2d;
    });
  }
  return loading;
}

/**
 * Loads box2d-wasm once per process (later calls share the module).
 * @returns {Promise<import('../lib/physics-adapter.js').Engine>}
 */
export async function createEngine() {
  const box2d = await loadBox2D();
  const version = require('box2d-wasm/package.json').version;
  const caches = ['b2Body', 'b2Fixture', 'b2Joint', 'b2RevoluteJoint', 'b2Vec2', 'b2ContactEdge', 'b2Contact']
    .map((k) => box2d.getCache(box2d[k]));
  return {
    name,
    version,
    build: BUILD,
    createWorld: (def) => createWorld(box2d, def),
    // For leak tests. WebAssembly memory never shrinks, so a leak shows as
    // growth of nativeBytes, but only once the free space is used up; the
    // heap top is sharper: a 1 MB block comes from the top of the malloc
    // heap, so its address moves up as soon as anything below leaks. The
    // wrapper count shows JS objects kept for freed C++ objects.
    memory: () => {
      const probe = box2d._malloc(1 << 20);
      box2d._free(probe);
      return {
        nativeBytes: box2d.HEAPU8.length,
        heapTop: probe,
        wrappers: caches.reduce((n, c) => n + Object.keys(c).length, 0),
      };
    },
  };
}

const checkFinite = (what, values) => check(name, what, values);

function createWorld(box2d, def) {
  const {
    b2World, b2Vec2, b2BodyDef, b2FixtureDef, b2PolygonShape, b2CircleShape, b2EdgeShape, b2ChainShape,
    b2RevoluteJointDef, b2_dynamicBody, getPointer, getCache, castObject, b2RevoluteJoint,
  } = box2d;
  const {
    _emscripten_bind_b2Body_GetContactList_0: rawContactList, _emscripten_bind_b2ContactEdge_get_next_0: rawEdgeNext,
    _emscripten_bind_b2ContactEdge_get_other_0: rawEdgeOther, _emscripten_bind_b2ContactEdge_get_contact_0: rawEdgeContact,
    _emscripten_bind_b2Contact_IsTouching_0: rawIsTouching,
  } = box2d;
  checkFinite('createWorld', { gx: def.gravity[0], gy: def.gravity[1], timeStep: def.timeStep });
  const { timeStep, velocityIterations, positionIterations } = def;

  const g = new b2Vec2(def.gravity[0], def.gravity[1]);
  const world = new b2World(g);
  box2d.destroy(g);

  const ids = registry(name);
  const { bodies, joints, body, joint, alive } = ids;
  /** @type {any[]} */ const positions = [];  // b2Vec2 views into each body's transform
  /** @type {any[]} */ const velocities = [];  // and into its linear velocity
  let ground = null;
  let obstacles = null;  // the static body holding the obstacle pieces (addTerrain with obstacle: true)
  // Every wrapper the binding caches for this world's objects, so destroy()
  // can drop them: [cache, pointer] pairs.
  const wrapped = [];
  const track = (obj) => { wrapped.push([getCache(obj.__class__ ?? Object.getPrototypeOf(obj).constructor), getPointer(obj)]); return obj; };

  // Creature bodies share a negative group: Box2D then never lets them touch
  // each other, while the ground (group 0) still collides with all of them.
  const CREATURE_GROUP = -1;

  function addFixture(body, shape, density, friction, group) {
    const fd = new b2FixtureDef();
    fd.set_shape(shape);
    fd.set_density(density);
    fd.set_friction(friction);
    const filter = fd.get_filter();
    filter.set_groupIndex(group);
    fd.set_filter(filter);
    track(body.CreateFixture(fd));
    box2d.destroy(fd);
  }

  function addDynamic(x, y, angle, shape, density, friction) {
    const bd = new b2BodyDef();
    bd.set_type(b2_dynamicBody);
    const p = new b2Vec2(x, y);
    bd.set_position(p);
    bd.set_angle(angle);
    // An open-loop controller keeps driving the motors; a sleeping creature
    // would silently stop responding.
    bd.set_allowSleep(false);
    const body = track(world.CreateBody(bd));
    box2d.destroy(p);
    box2d.destroy(bd);
    addFixture(body, shape, density, friction, CREATURE_GROUP);
    box2d.destroy(shape);
    bodies.push(body);
    positions.push(track(body.GetPosition()));
    velocities.push(track(body.GetLinearVelocity()));
    return bodies.length - 1;
  }

  // Walks the body's contact edges: creature bodies make contacts only with
  // static bodies (the ground and the obstacles), never with each other.
  // Through the binding's raw glue functions, which take and return
  // pointers: the wrapped methods build a JS object per edge and per
  // contact, and the closed-loop controllers read every bone, every step.
  function touching(b, obstaclesOnly) {
    const g = ground ? getPointer(ground) : -1;
    const o = obstacles ? getPointer(obstacles) : -1;
    for (let edge = rawContactList(getPointer(b)); edge !== 0; edge = rawEdgeNext(edge)) {
      const other = rawEdgeOther(edge);
      if ((other === o || (!obstaclesOnly && other === g)) && rawIsTouching(rawEdgeContact(edge))) return true;
    }
    return false;
  }

  return {
    addGround({ friction }) {
      alive('addGround');
      checkFinite('addGround', { friction });
      if (!ground) {
        const bd = new b2BodyDef();
        ground = track(world.CreateBody(bd));
        box2d.destroy(bd);
      }
      const edge = new b2EdgeShape();
      const a = new b2Vec2(-1e4, 0);
      const b = new b2Vec2(1e4, 0);
      edge.SetTwoSided(a, b);
      addFixture(ground, edge, 0, friction, 0);
      box2d.destroy(a); box2d.destroy(b); box2d.destroy(edge);
    },

    addTerrain({ points, friction, obstacle = false }) {
      alive('addTerrain');
      checkFinite('addTerrain', { friction });
      checkTerrainPoints(name, points);
      const staticBody = () => { const bd = new b2BodyDef(); const b = track(world.CreateBody(bd)); box2d.destroy(bd); return b; };
      const body = obstacle ? (obstacles ??= staticBody()) : (ground ??= staticBody());
      // Box2D 2.4's chains are one-sided: they collide only on the right of
      // their direction of travel. Given left to right with the solid below,
      // the chain runs right to left. Its ghost vertices continue the end
      // segments, so that a body sliding off an end meets no phantom corner.
      const n = points.length / 2;
      const vertices = box2d._malloc(n * 8);
      const f32 = vertices >> 2;
      for (let i = 0; i < n; i++) {
        box2d.HEAPF32[f32 + 2 * i] = points[2 * (n - 1 - i)];
        box2d.HEAPF32[f32 + 2 * i + 1] = points[2 * (n - 1 - i) + 1];
      }
      const at = (i) => [box2d.HEAPF32[f32 + 2 * i], box2d.HEAPF32[f32 + 2 * i + 1]];
      const [ax, ay] = at(0), [bx, by] = at(1), [yx, yy] = at(n - 2), [zx, zy] = at(n - 1);
      const prev = new b2Vec2(2 * ax - bx, 2 * ay - by);
      const next = new b2Vec2(2 * zx - yx, 2 * zy - yy);
      const chain = new b2ChainShape();
      const view = box2d.wrapPointer(vertices, b2Vec2);
      chain.CreateChain(view, n, prev, next);
      delete getCache(b2Vec2)[vertices];
      box2d._free(vertices);
      addFixture(body, chain, 0, friction, 0);
      box2d.destroy(chain); box2d.destroy(prev); box2d.destroy(next);
    },

    addBox({ x, y, angle, halfLength, halfWidth, density, friction }) {
      alive('addBox');
      checkFinite('addBox', { x, y, angle, halfLength, halfWidth, density, friction });
      const shape = new b2PolygonShape();
      shape.SetAsBox(halfLength, halfWidth);
      return addDynamic(x, y, angle, shape, density, friction);
    },

    addCircle({ x, y, radius, density, friction }) {
      alive('addCircle');
      checkFinite('addCircle', { x, y, radius, density, friction });
      const shape = new b2CircleShape();
      shape.set_m_radius(radius);
      return addDynamic(x, y, 0, shape, density, friction);
    },

    addRevoluteJoint({ bodyA, bodyB, x, y, lowerAngle, upperAngle, enableMotor, maxMotorTorque, motorSpeed }) {
      alive('addRevoluteJoint');
      checkFinite('addRevoluteJoint', { x, y, lowerAngle, upperAngle, maxMotorTorque, motorSpeed });
      const a = body(bodyA, 'addRevoluteJoint'), b = body(bodyB, 'addRevoluteJoint');
      const jd = new b2RevoluteJointDef();
      const anchor = new b2Vec2(x, y);
      jd.Initialize(a, b, anchor);
      jd.set_enableLimit(true);
      jd.set_lowerAngle(lowerAngle);
      jd.set_upperAngle(upperAngle);
      jd.set_enableMotor(enableMotor);
      jd.set_maxMotorTorque(maxMotorTorque);
      jd.set_motorSpeed(motorSpeed);
      const j = castObject(world.CreateJoint(jd), b2RevoluteJoint);
      wrapped.push([getCache(box2d.b2Joint), getPointer(j)], [getCache(b2RevoluteJoint), getPointer(j)]);
      box2d.destroy(anchor);
      box2d.destroy(jd);
      joints.push(j);
      return joints.length - 1;
    },

    setMotorSpeed(id, speed) {
      joint(id, 'setMotorSpeed').SetMotorSpeed(speed);
    },
    getJointAngle(id) {
      return joint(id, 'getJointAngle').GetJointAngle();
    },
    getJointSpeed(id) {
      return joint(id, 'getJointSpeed').GetJointSpeed();
    },

    readPose(id, out, offset) {
      const b = body(id, 'readPose');
      const p = positions[id];
      out[offset] = p.get_x();
      out[offset + 1] = p.get_y();
      out[offset + 2] = b.GetAngle();
    },

    readVelocity(id, out, offset) {
      const b = body(id, 'readVelocity');
      const v = velocities[id];
      out[offset] = v.get_x();
      out[offset + 1] = v.get_y();
      out[offset + 2] = b.GetAngularVelocity();
    },

    getMotorTorque(id) {
      // Box2D reports the motor's impulse over the step; times 1/dt is the torque.
      return joint(id, 'getMotorTorque').GetMotorTorque(1 / timeStep);
    },

    isTouchingGround(id) {
      return touching(body(id, 'isTouchingGround'), false);
    },

    isTouchingObstacle(id) {
      return touching(body(id, 'isTouchingObstacle'), true);
    },

    applyImpulse(id, ix, iy) {
      const b = body(id, 'applyImpulse');
      checkFinite('applyImpulse', { ix, iy });
      const v = new b2Vec2(ix, iy);
      b.ApplyLinearImpulseToCenter(v, true);
      box2d.destroy(v);
    },

    step() {
      alive('step');
      world.Step(timeStep, velocityIterations, positionIterations);
    },

    destroy() {
      if (!ids.destroy()) return;
      box2d.destroy(world);
      for (const [cache, ptr] of wrapped) delete cache[ptr];
      wrapped.length = 0;
      positions.length = 0;
      velocities.length = 0;
    },
  };
}

export default { name, createEngine };
