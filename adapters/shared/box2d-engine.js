// The box2d-wasm adapter itself, whichever host loaded the WASM: Node reads
// it from node_modules (adapters/box2d-wasm.js), a page fetches it from the
// studio server (adapters/box2d-wasm-browser.js). Both hand the instantiated
// module to engineOf(), so one code path drives the physics everywhere and an
// elite scores the same bits in either.
//
// Every call goes through the binding's raw glue functions
// (`_emscripten_bind_<class>_<method>_<arity>`), which take and return WASM
// pointers, rather than through its JS wrapper classes. A wrapped call looks
// `this.ptr` up and converts each argument, and every object the binding
// returns gets a JS wrapper kept in a per-class cache until someone deletes
// it: for creatures evaluated by the thousand, most of them a few dozen steps
// long, building and pruning those wrappers cost as much as the physics.
// Positions and velocities are read straight from the WASM heap, at the
// addresses b2Body::GetPosition and GetLinearVelocity return (references
// into the body, stable for its life): the same float32s the getters return.
//
// Memory model: the defs and shapes a world is built from are allocated
// once per WASM instance and reused (every field the adapter relies on is
// set on each use); bodies, fixtures and joints belong to the world, which
// destroy() frees; terrain chains are freed as soon as their fixture has
// copied them. No wrapper is made, so none needs pruning.
import {
  checkFinite as check, checkBox, checkCircle, checkJoint, checkTerrainPoints, registry, unknownId,
} from './checks.js';

export const name = 'box2d-wasm';

// The non-SIMD build: it runs on every WebAssembly host, so an elite recorded
// on one machine replays bit-for-bit on another (the SIMD build may differ in
// the last bits, and not every host has SIMD). Both loaders load this file.
export const BUILD = 'Box2D.wasm';

/**
 * Pointers to the objects every world of one WASM instance is built from:
 * allocated once and never freed, a fixed few hundred bytes, not a leak.
 * dynamicDef is a b2BodyDef for bones and heads (dynamic, never asleep; the
 * position and angle set per body), staticDef one left at its defaults (a
 * static body at the origin, for the ground and the obstacles).
 * @param {any} box2d
 */
function makeScratch(box2d) {
  const b = box2d;
  const dynamicDef = b._emscripten_bind_b2BodyDef_b2BodyDef_0();
  b._emscripten_bind_b2BodyDef_set_type_1(dynamicDef, b.b2_dynamicBody);
  // An open-loop controller keeps driving the motors; a sleeping creature
  // would silently stop responding.
  b._emscripten_bind_b2BodyDef_set_allowSleep_1(dynamicDef, false);
  return {
    vecA: b._emscripten_bind_b2Vec2_b2Vec2_0(),
    vecB: b._emscripten_bind_b2Vec2_b2Vec2_0(),
    dynamicDef,
    staticDef: b._emscripten_bind_b2BodyDef_b2BodyDef_0(),
    fixtureDef: b._emscripten_bind_b2FixtureDef_b2FixtureDef_0(),
    filter: b._emscripten_bind_b2Filter_b2Filter_0(),
    polygon: b._emscripten_bind_b2PolygonShape_b2PolygonShape_0(),
    circle: b._emscripten_bind_b2CircleShape_b2CircleShape_0(),
    edge: b._emscripten_bind_b2EdgeShape_b2EdgeShape_0(),
    jointDef: b._emscripten_bind_b2RevoluteJointDef_b2RevoluteJointDef_0(),
    worldManifold: b._emscripten_bind_b2WorldManifold_b2WorldManifold_0(),
  };
}

/** Each WASM instance's scratch objects, made on its first engine. */
const scratches = new WeakMap();

/**
 * The engine on an instantiated box2d-wasm module: a new Engine object per
 * call, every one of them on the instance's one set of scratch objects.
 * @param {any} box2d
 * @param {string} version  box2d-wasm's package version, part of the engine identity elites record
 * @returns {import('../../lib/simulation/physics-adapter.js').Engine}
 */
export function engineOf(box2d, version) {
  if (!scratches.has(box2d)) scratches.set(box2d, makeScratch(box2d));
  const scratch = scratches.get(box2d);
  const caches = ['b2Body', 'b2Fixture', 'b2Joint', 'b2RevoluteJoint', 'b2Vec2', 'b2ContactEdge', 'b2Contact']
    .map((k) => box2d.getCache(box2d[k]));
  return {
    name,
    version,
    build: BUILD,
    createWorld: (def) => createWorld(box2d, scratch, def),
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

/** @param {string} what @param {Record<string, unknown>} values */
const checkFinite = (what, values) => check(name, what, values);

/**
 * @param {any} box2d
 * @param {ReturnType<typeof makeScratch>} scratch
 * @param {import('../../lib/simulation/physics-adapter.js').WorldDef} def
 * @returns {import('../../lib/simulation/physics-adapter.js').World}
 */
function createWorld(box2d, scratch, def) {
  // Looked up per world: each is a trampoline until its first call, which
  // replaces the module's property with the WASM export itself.
  const {
    _emscripten_bind_b2World_b2World_1: newWorld, _emscripten_bind_b2World___destroy___0: freeWorld,
    _emscripten_bind_b2World_Step_3: rawStep, _emscripten_bind_b2World_CreateBody_1: createBody,
    _emscripten_bind_b2World_CreateJoint_1: createJoint, _emscripten_bind_b2Body_CreateFixture_1: createFixture,
    _emscripten_bind_b2Body_GetPosition_0: positionOf, _emscripten_bind_b2Body_GetLinearVelocity_0: velocityOf,
    _emscripten_bind_b2Body_GetAngle_0: rawAngle, _emscripten_bind_b2Body_GetAngularVelocity_0: rawAngularVelocity,
    _emscripten_bind_b2Body_ApplyLinearImpulseToCenter_2: rawImpulse,
    _emscripten_bind_b2Vec2_Set_2: setVec,
    _emscripten_bind_b2BodyDef_set_position_1: defPosition, _emscripten_bind_b2BodyDef_set_angle_1: defAngle,
    _emscripten_bind_b2FixtureDef_set_shape_1: fdShape, _emscripten_bind_b2FixtureDef_set_density_1: fdDensity,
    _emscripten_bind_b2FixtureDef_set_friction_1: fdFriction, _emscripten_bind_b2FixtureDef_set_filter_1: fdFilter,
    _emscripten_bind_b2Filter_set_groupIndex_1: filterGroup,
    _emscripten_bind_b2PolygonShape_SetAsBox_2: setAsBox, _emscripten_bind_b2CircleShape_set_m_radius_1: setRadius,
    _emscripten_bind_b2EdgeShape_SetTwoSided_2: setTwoSided,
    _emscripten_bind_b2ChainShape_b2ChainShape_0: newChain, _emscripten_bind_b2ChainShape_CreateChain_4: createChain,
    _emscripten_bind_b2ChainShape___destroy___0: freeChain,
    _emscripten_bind_b2RevoluteJointDef_Initialize_3: jdInitialize, _emscripten_bind_b2RevoluteJointDef_set_enableLimit_1: jdEnableLimit,
    _emscripten_bind_b2RevoluteJointDef_set_lowerAngle_1: jdLower, _emscripten_bind_b2RevoluteJointDef_set_upperAngle_1: jdUpper,
    _emscripten_bind_b2RevoluteJointDef_set_enableMotor_1: jdEnableMotor, _emscripten_bind_b2RevoluteJointDef_set_maxMotorTorque_1: jdMaxTorque,
    _emscripten_bind_b2RevoluteJointDef_set_motorSpeed_1: jdMotorSpeed,
    _emscripten_bind_b2RevoluteJoint_SetMotorSpeed_1: rawSetMotorSpeed, _emscripten_bind_b2RevoluteJoint_GetJointAngle_0: rawJointAngle,
    _emscripten_bind_b2RevoluteJoint_SetMaxMotorTorque_1: rawSetMaxMotorTorque,
    _emscripten_bind_b2RevoluteJoint_GetJointSpeed_0: rawJointSpeed, _emscripten_bind_b2RevoluteJoint_GetMotorTorque_1: rawMotorTorque,
    _emscripten_bind_b2Body_GetContactList_0: rawContactList, _emscripten_bind_b2ContactEdge_get_next_0: rawEdgeNext,
    _emscripten_bind_b2ContactEdge_get_other_0: rawEdgeOther, _emscripten_bind_b2ContactEdge_get_contact_0: rawEdgeContact,
    _emscripten_bind_b2Contact_IsTouching_0: rawIsTouching,
    _emscripten_bind_b2Contact_GetManifold_0: rawManifold, _emscripten_bind_b2Manifold_get_pointCount_0: rawPointCount,
    _emscripten_bind_b2Contact_GetWorldManifold_1: rawWorldManifold, _emscripten_bind_b2WorldManifold_get_points_1: rawManifoldPoint,
  } = box2d;
  checkFinite('createWorld', { gx: def.gravity[0], gy: def.gravity[1], timeStep: def.timeStep });
  const { timeStep, velocityIterations, positionIterations } = def;
  const inverseTimeStep = 1 / timeStep;

  setVec(scratch.vecA, def.gravity[0], def.gravity[1]);
  const world = newWorld(scratch.vecA);

  // Body and joint pointers by id; `alive` refuses calls after destroy().
  const ids = registry(name);
  const { bodies, joints, alive, groundCall } = ids;
  // Each body's position and linear velocity as HEAPF32 indices. The heap
  // view is replaced when WASM memory grows (a step may allocate contacts);
  // the old one is then detached and reads undefined, which is the sign to
  // fetch the new one.
  /** @type {number[]} */ const positions = [];
  /** @type {number[]} */ const velocities = [];
  let heap = box2d.HEAPF32;
  let ground = -1;
  let obstacles = -1;  // the static body holding the obstacle pieces (addTerrain with obstacle: true)

  // Ids index plain arrays of pointers; anything else (an unknown id, a
  // world destroyed and emptied) reads as a non-number.
  /** @param {number} id @param {string} what @returns {number} a b2Body* */
  const body = (id, what) => {
    const b = bodies[id];
    if (typeof b !== 'number') throw unknownId(name, what, 'body', id);
    return b;
  };
  /** @param {number} id @param {string} what @returns {number} a b2Joint* */
  const joint = (id, what) => {
    const j = joints[id];
    if (typeof j !== 'number') throw unknownId(name, what, 'joint', id);
    return j;
  };

  // Creature bodies share a negative group: Box2D then never lets them touch
  // each other, while the ground (group 0) still collides with all of them.
  const CREATURE_GROUP = -1;

  /**
   * @param {number} b  a b2Body*
   * @param {number} shape  a b2Shape*
   * @param {number} density
   * @param {number} friction
   * @param {number} group
   */
  function addFixture(b, shape, density, friction, group) {
    const fd = scratch.fixtureDef;
    fdShape(fd, shape);
    fdDensity(fd, density);
    fdFriction(fd, friction);
    filterGroup(scratch.filter, group);
    fdFilter(fd, scratch.filter);
    createFixture(b, fd);
  }

  /**
   * @param {number} x
   * @param {number} y
   * @param {number} angle
   * @param {number} shape  a b2Shape*
   * @param {number} density
   * @param {number} friction
   * @returns {number} the body's id
   */
  function addDynamic(x, y, angle, shape, density, friction) {
    const bd = scratch.dynamicDef;
    setVec(scratch.vecA, x, y);
    defPosition(bd, scratch.vecA);
    defAngle(bd, angle);
    const b = createBody(world, bd);
    addFixture(b, shape, density, friction, CREATURE_GROUP);
    bodies.push(b);
    positions.push(positionOf(b) >> 2);
    velocities.push(velocityOf(b) >> 2);
    return bodies.length - 1;
  }

  // Walks the body's contact edges: creature bodies make contacts only with
  // static bodies (the ground and the obstacles), never with each other.
  /** @param {number} b  a b2Body* @param {boolean} obstaclesOnly */
  function touching(b, obstaclesOnly) {
    for (let edge = rawContactList(b); edge !== 0; edge = rawEdgeNext(edge)) {
      const other = rawEdgeOther(edge);
      if ((other === obstacles || (!obstaclesOnly && other === ground)) && rawIsTouching(rawEdgeContact(edge))) return true;
    }
    return false;
  }

  // The points where a body touches the ground or an obstacle: each touching
  // contact's world manifold (its points, in the engine's float32), as many
  // as fit in out.
  /** @param {number} b  a b2Body* @param {Float64Array} out @returns {number} */
  function contactPoints(b, out) {
    let k = 0;
    const cap = out.length >> 1;
    for (let edge = rawContactList(b); edge !== 0 && k < cap; edge = rawEdgeNext(edge)) {
      const other = rawEdgeOther(edge);
      const contact = rawEdgeContact(edge);
      if ((other !== ground && other !== obstacles) || !rawIsTouching(contact)) continue;
      const count = rawPointCount(rawManifold(contact));
      rawWorldManifold(contact, scratch.worldManifold);
      for (let i = 0; i < count && k < cap; i++, k++) {
        const p = rawManifoldPoint(scratch.worldManifold, i) >> 2;
        let x = heap[p];
        if (x === undefined) { heap = box2d.HEAPF32; x = heap[p]; }
        out[2 * k] = x;
        out[2 * k + 1] = heap[p + 1];
      }
    }
    return k;
  }

  return {
    addGround({ friction }) {
      groundCall('addGround', friction);
      if (ground === -1) ground = createBody(world, scratch.staticDef);
      setVec(scratch.vecA, -1e4, 0);
      setVec(scratch.vecB, 1e4, 0);
      setTwoSided(scratch.edge, scratch.vecA, scratch.vecB);
      addFixture(ground, scratch.edge, 0, friction, 0);
    },

    addTerrain({ points, friction, obstacle = false }) {
      groundCall('addTerrain', friction);
      checkTerrainPoints(name, points);
      let b;
      if (obstacle) b = obstacles === -1 ? (obstacles = createBody(world, scratch.staticDef)) : obstacles;
      else b = ground === -1 ? (ground = createBody(world, scratch.staticDef)) : ground;
      // Box2D 2.4's chains are one-sided: they collide only on the right of
      // their direction of travel. Given left to right with the solid below,
      // the chain runs right to left. Its ghost vertices continue the end
      // segments, so that a body sliding off an end meets no phantom corner.
      const n = points.length / 2;
      const vertices = box2d._malloc(n * 8);
      const f32 = box2d.HEAPF32; // after the malloc, which may have grown memory
      const at = vertices >> 2;
      for (let i = 0; i < n; i++) {
        f32[at + 2 * i] = points[2 * (n - 1 - i)];
        f32[at + 2 * i + 1] = points[2 * (n - 1 - i) + 1];
      }
      /** @param {number} i @param {number} k */
      const v = (i, k) => f32[at + 2 * i + k];
      setVec(scratch.vecA, 2 * v(0, 0) - v(1, 0), 2 * v(0, 1) - v(1, 1));
      setVec(scratch.vecB, 2 * v(n - 1, 0) - v(n - 2, 0), 2 * v(n - 1, 1) - v(n - 2, 1));
      const chain = newChain();
      createChain(chain, vertices, n, scratch.vecA, scratch.vecB);
      box2d._free(vertices);
      addFixture(b, chain, 0, friction, 0);
      freeChain(chain);
    },

    addBox(def) {
      alive('addBox');
      checkBox(name, def);
      setAsBox(scratch.polygon, def.halfLength, def.halfWidth);
      return addDynamic(def.x, def.y, def.angle, scratch.polygon, def.density, def.friction);
    },

    addCircle(def) {
      alive('addCircle');
      checkCircle(name, def);
      setRadius(scratch.circle, def.radius);
      return addDynamic(def.x, def.y, 0, scratch.circle, def.density, def.friction);
    },

    addRevoluteJoint(def) {
      alive('addRevoluteJoint');
      checkJoint(name, def);
      const a = body(def.bodyA, 'addRevoluteJoint'), b = body(def.bodyB, 'addRevoluteJoint');
      const jd = scratch.jointDef;
      setVec(scratch.vecA, def.x, def.y);
      jdInitialize(jd, a, b, scratch.vecA);
      jdEnableLimit(jd, true);
      jdLower(jd, def.lowerAngle);
      jdUpper(jd, def.upperAngle);
      jdEnableMotor(jd, def.enableMotor);
      jdMaxTorque(jd, def.maxMotorTorque);
      jdMotorSpeed(jd, def.motorSpeed);
      // a b2Joint*; b2RevoluteJoint derives from it alone, so the pointer is the same
      joints.push(createJoint(world, jd));
      return joints.length - 1;
    },

    setMotorSpeed(id, speed) {
      rawSetMotorSpeed(joint(id, 'setMotorSpeed'), speed);
    },
    setMaxMotorTorque(id, torque) {
      const j = joint(id, 'setMaxMotorTorque');
      if (!(torque >= 0 && torque < Infinity)) throw new RangeError(`${name} setMaxMotorTorque: torque must be a finite number >= 0, got ${torque}`);
      rawSetMaxMotorTorque(j, torque);
    },
    getJointAngle(id) {
      return rawJointAngle(joint(id, 'getJointAngle'));
    },
    getJointSpeed(id) {
      return rawJointSpeed(joint(id, 'getJointSpeed'));
    },

    readPose(id, out, offset) {
      const b = body(id, 'readPose');
      const p = positions[id];
      let x = heap[p];
      if (x === undefined) { heap = box2d.HEAPF32; x = heap[p]; }
      out[offset] = x;
      out[offset + 1] = heap[p + 1];
      out[offset + 2] = rawAngle(b);
    },

    readVelocity(id, out, offset) {
      const b = body(id, 'readVelocity');
      const v = velocities[id];
      let x = heap[v];
      if (x === undefined) { heap = box2d.HEAPF32; x = heap[v]; }
      out[offset] = x;
      out[offset + 1] = heap[v + 1];
      out[offset + 2] = rawAngularVelocity(b);
    },

    getMotorTorque(id) {
      // Box2D reports the motor's impulse over the step; times 1/dt is the torque.
      return rawMotorTorque(joint(id, 'getMotorTorque'), inverseTimeStep);
    },

    isTouchingGround(id) {
      return touching(body(id, 'isTouchingGround'), false);
    },

    isTouchingObstacle(id) {
      return touching(body(id, 'isTouchingObstacle'), true);
    },

    readGroundContacts(id, out) {
      return contactPoints(body(id, 'readGroundContacts'), out);
    },

    applyImpulse(id, ix, iy) {
      const b = body(id, 'applyImpulse');
      checkFinite('applyImpulse', { ix, iy });
      setVec(scratch.vecA, ix, iy);
      rawImpulse(b, scratch.vecA, true);
    },

    step() {
      alive('step');
      rawStep(world, timeStep, velocityIterations, positionIterations);
    },

    destroy() {
      if (!ids.destroy()) return;
      freeWorld(world);
      positions.length = 0;
      velocities.length = 0;
    },
  };
}

