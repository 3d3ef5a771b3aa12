// The physics adapter conformance suite, as plain functions: physical facts
// and contract rules (lib/simulation/physics-adapter.js) that every adapter must meet.
// skelevo's own tests run it under vitest for each adapter; anyone can run it
// on theirs with `npx skelevo check-adapter ./my-adapter.js` or
// `import { conformanceCases } from 'skelevo/testing'`.
// Tolerances are stated where the integrator makes answers approximate.
import assert from 'node:assert/strict';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { atan2, cos, sin, tan } from '../../math/index.js';

const DT = 1 / 60;
/** @type {import('../../simulation/physics-adapter.js').WorldDef} */
const WORLD = { gravity: [0, -10], timeStep: DT, velocityIterations: 8, positionIterations: 3 };
const BOX = { angle: 0, halfLength: 0.5, halfWidth: 0.1, density: 1, friction: 0.8 };

/** @type {(() => void) | undefined} */
let gc;
/** A real garbage collection, so a heap reading measures live objects only. */
function collect() {
  if (!gc) {
    setFlagsFromString('--expose-gc');
    gc = /** @type {() => void} */ (runInNewContext('gc'));
  }
  gc();
}

/** @param {number} actual @param {number} expected @param {number} tolerance @param {string} what */
const near = (actual, expected, tolerance, what) => assert.ok(Math.abs(actual - expected) <= tolerance,
  `${what}: expected ${expected} ± ${tolerance}, got ${actual}`);

/**
 * @typedef {object} ConformanceCase
 * @property {string} name
 * @property {(engine: import('../../simulation/physics-adapter.js').Engine, world: (def?: object) => import('../../simulation/physics-adapter.js').World) => void} run
 *   `world(def)` makes a world that is destroyed after the case
 */

/** @type {ConformanceCase[]} */
export const conformanceCases = [
  {
    name: 'names itself and its version',
    run(engine) {
      assert.equal(typeof engine.name, 'string');
      assert.match(String(engine.version), /^\d+\.\d+/);
    },
  },
  {
    name: 'drops a free body by ½gt² (within one step of semi-implicit Euler error)',
    run(engine, world) {
      const w = world();
      const b = w.addBox({ ...BOX, x: 0, y: 100 });
      const n = 60;
      for (let i = 0; i < n; i++) w.step();
      const t = n * DT;
      const fallen = 100 - pose(w, b)[1];
      near(fallen, 0.5 * 10 * t * t, 10 * DT * t + 1e-4, 'distance fallen in 1 s');
    },
  },
  {
    name: 'swings a pendulum with the small-angle period 2π√(I/(m g d)) (within 3%)',
    run(engine, world) {
      // The contract has no static bodies but the ground, so the pivot is a
      // stand: a heavy base lying on the ground with a heavy post locked to
      // it. A slender rod hangs from the post's top, released 0.1 rad out.
      const w = world();
      w.addGround({ friction: 1 });
      const base = w.addBox({ ...BOX, x: 0, y: 0.1, halfLength: 5, halfWidth: 0.1, density: 1e4 });
      const post = w.addBox({ ...BOX, x: 0, y: 1.6, angle: Math.PI / 2, halfLength: 1.4, halfWidth: 0.05, density: 1e4 });
      const L = 1;
      const bob = w.addBox({ ...BOX, x: (L / 2) * sin(0.1), y: 3 - (L / 2) * cos(0.1), angle: 0.1 - Math.PI / 2,
        halfLength: L / 2, halfWidth: 0.02, density: 1 });
      w.addRevoluteJoint({ bodyA: base, bodyB: post, x: 0, y: 0.2, lowerAngle: 0, upperAngle: 0, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
      w.addRevoluteJoint({ bodyA: post, bodyB: bob, x: 0, y: 3, lowerAngle: -3, upperAngle: 3, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
      for (let i = 0; i < 30; i++) w.step(); // settle the stand
      // period from successive upward zero crossings of the bob's angle
      const crossings = [];
      let prev = pose(w, bob)[2] + Math.PI / 2;
      for (let i = 1; i <= 60 * 12 && crossings.length < 4; i++) {
        w.step();
        const a = pose(w, bob)[2] + Math.PI / 2;
        if (prev < 0 && a >= 0) crossings.push(i - a / (a - prev));
        prev = a;
      }
      assert.ok(crossings.length >= 3, 'the pendulum swings');
      const period = (/** @type {number} */ (crossings.at(-1)) - crossings[0]) / (crossings.length - 1) * DT;
      // slender rod pivoting at one end: I = m L²/3, d = L/2  →  T = 2π √(2L / 3g)
      const expected = 2 * Math.PI * Math.sqrt((2 * L) / (3 * 10));
      near(period, expected, 0.03 * expected, 'pendulum period (s)');
    },
  },
  {
    name: 'lands bodies on the ground and holds them there',
    run(engine, world) {
      const w = world();
      w.addGround({ friction: 0.8 });
      const b = w.addBox({ ...BOX, x: 0, y: 1 });
      for (let i = 0; i < 180; i++) w.step();
      const [x, y, a] = pose(w, b);
      near(y, BOX.halfWidth, 0.02, 'resting height');
      near(x, 0, 1e-3, 'x');
      near(a, 0, 1e-3, 'angle');
    },
  },
  {
    name: 'never lets bodies of the creature collide with each other',
    run(engine, world) {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1 });
      const b = w.addBox({ ...BOX, x: 0.2, y: 1.05 }); // overlapping a
      for (let i = 0; i < 60; i++) w.step();
      near(pose(w, a)[0], 0, 1e-6, 'a.x');
      near(pose(w, b)[0], 0.2, 1e-6, 'b.x');
      near(pose(w, b)[1], 1.05, 1e-6, 'b.y');
    },
  },
  {
    name: 'holds joint limits under a motor pushing against them (within 2°)',
    run(engine, world) {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1, density: 20 });
      const b = w.addBox({ ...BOX, x: 1, y: 1 });
      const j = w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 1, lowerAngle: -0.5, upperAngle: 0.5,
        enableMotor: true, maxMotorTorque: 50, motorSpeed: 4 });
      let max = -Infinity;
      for (let i = 0; i < 180; i++) { w.step(); max = Math.max(max, w.getJointAngle(j)); }
      assert.ok(max > 0.45 && max < 0.5 + 0.035, `upper limit 0.5 held, got ${max}`);
      w.setMotorSpeed(j, -4);
      let min = Infinity;
      for (let i = 0; i < 180; i++) { w.step(); min = Math.min(min, w.getJointAngle(j)); }
      assert.ok(min < -0.45 && min > -0.5 - 0.035, `lower limit -0.5 held, got ${min}`);
    },
  },
  {
    name: 'drives a motor to its commanded speed within its torque limit, and not beyond it',
    run(engine, world) {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1, density: 50 });
      const b = w.addBox({ ...BOX, x: 1, y: 1 });
      const j = w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 1, lowerAngle: -3, upperAngle: 3,
        enableMotor: true, maxMotorTorque: 10, motorSpeed: 1.5 });
      for (let i = 0; i < 30; i++) w.step();
      near(w.getJointSpeed(j), 1.5, 1e-3, 'joint speed');
      assert.ok(w.getJointAngle(j) > 0, 'the joint turned');
      const w2 = world({ gravity: [0, 0] });
      const a2 = w2.addBox({ ...BOX, x: 0, y: 1, density: 50 });
      const b2 = w2.addBox({ ...BOX, x: 1, y: 1 });
      const j2 = w2.addRevoluteJoint({ bodyA: a2, bodyB: b2, x: 0.5, y: 1, lowerAngle: -3, upperAngle: 3,
        enableMotor: true, maxMotorTorque: 0.001, motorSpeed: 1.5 });
      w2.step();
      assert.ok(w2.getJointSpeed(j2) < 0.5, 'a weak motor accelerates slowly');
    },
  },
  {
    name: 'measures the joint angle from the pose at creation',
    run(engine, world) {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1 });
      const b = w.addBox({ ...BOX, x: 0.5, y: 1.5, angle: Math.PI / 2 });
      const j = w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 1, lowerAngle: -1, upperAngle: 1,
        enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
      w.step();
      near(w.getJointAngle(j), 0, 1e-6, 'joint angle');
    },
  },
  {
    name: 'reports velocity: v = −g t for a falling body, and none with contact for a body at rest',
    run(engine, world) {
      const w = world();
      w.addGround({ friction: 0.8 });
      const falling = w.addBox({ ...BOX, x: 0, y: 100 });
      const resting = w.addBox({ ...BOX, x: 5, y: BOX.halfWidth });
      for (let i = 0; i < 60; i++) w.step();
      const v = new Float64Array(3);
      w.readVelocity(falling, v, 0);
      near(v[0], 0, 1e-9, 'falling vx');
      near(v[1], -10 * 60 * DT, 1e-6, 'falling vy after 1 s (m/s)');
      near(v[2], 0, 1e-9, 'falling ω');
      assert.equal(w.isTouchingGround(falling), false, 'a body in the air touches nothing');
      w.readVelocity(resting, v, 0);
      for (const [k, what] of /** @type {[number, string][]} */ ([[0, 'vx'], [1, 'vy'], [2, 'ω']])) near(v[k], 0, 1e-6, `resting ${what}`);
      assert.equal(w.isTouchingGround(resting), true, 'a body at rest on the ground reports contact');
    },
  },
  {
    name: 'reports the torque a motor holds a weight with: m g L/2 for a cantilevered bar (within 1%)',
    run(engine, world) {
      // A bar of mass m and length L held level by a motor at one end, on a
      // heavy base resting on the ground. Gravity's moment about the joint
      // is m g (L/2) cos θ, counter-clockwise on the bar to hold it up.
      const w = world();
      w.addGround({ friction: 1 });
      const base = w.addBox({ ...BOX, x: 0, y: 0.1, halfLength: 2, halfWidth: 0.1, density: 1e4, friction: 1 });
      const L = 1;
      const bar = w.addBox({ ...BOX, x: 2 + L / 2, y: 0.4, halfLength: L / 2, halfWidth: 0.05, density: 1 });
      const j = w.addRevoluteJoint({ bodyA: base, bodyB: bar, x: 2, y: 0.4, lowerAngle: -3, upperAngle: 3,
        enableMotor: true, maxMotorTorque: 100, motorSpeed: 0 });
      for (let i = 0; i < 120; i++) w.step();
      const m = 1 * L * 0.1;
      const expected = m * 10 * (L / 2) * cos(w.getJointAngle(j));
      near(w.getMotorTorque(j), expected, 0.01 * expected, 'holding torque (N·m)');
      // a joint without a motor applies none
      const free = w.addRevoluteJoint({ bodyA: base, bodyB: w.addBox({ ...BOX, x: -1, y: 1 }), x: -1, y: 1, lowerAngle: -3, upperAngle: 3,
        enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
      w.step();
      near(w.getMotorTorque(free), 0, 1e-12, 'torque without a motor');
    },
  },
  {
    name: 'applies exactly the torque limit it is given once the motor cannot reach its speed: α = τ / I for a bar spun about its end (within 1%)',
    run(engine, world) {
      // No gravity: a bar of mass m and length L on a heavy hub, its motor asked for a speed it never
      // reaches, its limit lowered to τ: the bar turns with α = τ / I, I = m L² / 3 about the joint.
      const w = world({ gravity: [0, 0] });
      const hub = w.addBox({ ...BOX, x: 0, y: 0, halfLength: 0.2, halfWidth: 0.2, density: 1e6 });
      const L = 1;
      const bar = w.addBox({ ...BOX, x: L / 2, y: 0, halfLength: L / 2, halfWidth: 0.02, density: 1 });
      const j = w.addRevoluteJoint({ bodyA: hub, bodyB: bar, x: 0, y: 0, lowerAngle: -3, upperAngle: 3,
        enableMotor: true, maxMotorTorque: 100, motorSpeed: 0 });
      const tau = 0.002;
      w.setMaxMotorTorque(j, tau);
      w.setMotorSpeed(j, 1e3);
      const n = 30;
      for (let i = 0; i < n; i++) w.step();
      const m = 1 * L * 0.04;
      // boxes of finite width: I about the end = m (L² + w²) / 3
      const I = (m * (L * L + 0.04 * 0.04)) / 3;
      near(w.getJointSpeed(j), (tau / I) * n * DT, 0.01 * (tau / I) * n * DT, 'joint speed after 0.5 s (rad/s)');
      near(w.getMotorTorque(j), tau, 1e-3 * tau, 'the motor\'s torque (N·m)');
      assert.throws(() => w.setMaxMotorTorque(j, -1), /torque must be a finite number >= 0/);
      assert.throws(() => w.setMaxMotorTorque(9, 1), /unknown joint 9/);
    },
  },
  {
    name: 'reports where a body touches the ground: a box resting flat at its two lower corners, a tilted one at one, none in the air',
    run(engine, world) {
      const w = world();
      w.addGround({ friction: 0.8 });
      const flat = w.addBox({ ...BOX, x: 0, y: BOX.halfWidth });
      // a box standing on its corner, leaning on nothing: read it on the first step, before it falls flat
      const corner = w.addBox({ ...BOX, x: 3, y: 0.5 * Math.SQRT1_2 + 0.1 * Math.SQRT1_2, angle: Math.PI / 4 });
      const high = w.addBox({ ...BOX, x: 6, y: 5 });
      w.step();
      const pts = new Float64Array(16);
      const k = w.readGroundContacts(flat, pts);
      assert.equal(k, 2, 'a box resting flat touches at two points');
      const xs = [pts[0], pts[2]].sort((a, b) => a - b);
      near(xs[0], -BOX.halfLength, 0.02, 'the left corner (x)');
      near(xs[1], BOX.halfLength, 0.02, 'the right corner (x)');
      for (const y of [pts[1], pts[3]]) near(y, 0, 0.02, 'on the ground (y)');
      const c = w.readGroundContacts(corner, pts);
      assert.equal(c, 1, 'a box on its corner touches at one point');
      near(pts[0], 3 - 0.4 * Math.SQRT1_2, 0.02, 'at its lowest corner (x)');
      assert.equal(w.readGroundContacts(high, pts), 0, 'a body in the air touches nothing');
      assert.equal(w.readGroundContacts(flat, new Float64Array(2)), 1, 'no more points than fit in out');
      assert.throws(() => w.readGroundContacts(42, pts), /unknown body 42/);
    },
  },
  {
    name: 'applies an impulse at the centre: Δv = J / m at once, no spin; a pushed box slides v²/(2 μ g) (within 10%)',
    run(engine, world) {
      const w = world();
      w.addGround({ friction: 0.5 });
      const free = w.addBox({ ...BOX, x: 0, y: 100 });
      const m = BOX.density * 4 * BOX.halfLength * BOX.halfWidth;
      w.applyImpulse(free, 0.3 * m, 0.1 * m);
      const v = new Float64Array(3);
      w.readVelocity(free, v, 0);
      near(v[0], 0.3, 1e-6, 'vx right after the impulse (m/s), float32');
      near(v[1], 0.1, 1e-6, 'vy right after the impulse (m/s)');
      near(v[2], 0, 1e-12, 'ω after an impulse at the centre');
      // A box at rest on the ground, pushed sideways, slides until friction
      // stops it. The contact friction is √(0.5 × 0.8) (both engines' mix).
      const box = w.addBox({ ...BOX, x: 10, y: BOX.halfWidth });
      for (let i = 0; i < 30; i++) w.step();
      const x0 = pose(w, box)[0];
      const v0 = 2;
      w.applyImpulse(box, v0 * m, 0);
      for (let i = 0; i < 120; i++) w.step();
      const mu = Math.sqrt(0.5 * BOX.friction);
      const expected = (v0 * v0) / (2 * mu * 10);
      near(pose(w, box)[0] - x0, expected, 0.1 * expected, 'slide (m)');
      w.readVelocity(box, v, 0);
      near(v[0], 0, 1e-6, 'at rest again');
    },
  },
  {
    name: 'reports head–ground contact on the step it happens and not before',
    run(engine, world) {
      const w = world();
      w.addGround({ friction: 0.8 });
      const r = 0.2;
      const h = w.addCircle({ x: 0, y: 1, radius: r, density: 1, friction: 0.8 });
      let first = -1;
      let before = NaN;
      let after = NaN;
      for (let i = 1; i <= 120 && first < 0; i++) {
        const b = pose(w, h)[1] - r;
        assert.equal(w.isTouchingGround(h), false, `no contact reported at step ${i - 1}, ${b} m up`);
        w.step();
        if (w.isTouchingGround(h)) { first = i; before = b; after = pose(w, h)[1] - r; }
      }
      assert.ok(first > 0, 'contact is reported');
      assert.ok(before > 0, 'it was clear of the ground the step before');
      assert.ok(after < 0.01 + 10 * first * DT * DT, `within one step's travel of the ground, got ${after}`);
    },
  },
  {
    name: 'keeps a locked revolute joint (both limits 0) from rotating (within 2°)',
    run(engine, world) {
      const w = world();
      w.addGround({ friction: 0.8 });
      const torso = w.addBox({ ...BOX, x: 0, y: 2, angle: 0.3 });
      const head = w.addCircle({ x: 0.5, y: 2.2, radius: 0.15, density: 1, friction: 0.8 });
      const j = w.addRevoluteJoint({ bodyA: torso, bodyB: head, x: 0.5, y: 2.2, lowerAngle: 0, upperAngle: 0,
        enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
      let worst = 0;
      for (let i = 0; i < 240; i++) { w.step(); worst = Math.max(worst, Math.abs(w.getJointAngle(j))); }
      assert.ok(worst < 0.035, `locked joint turned ${worst} rad`);
    },
  },
  {
    name: 'rolls a ball down a terrain slope with a rolling disc\'s acceleration, a = (2/3) g sin θ (within 3%)',
    run(engine, world) {
      // A solid disc (I = m r²/2) that rolls without slipping accelerates
      // along the slope at g sin θ / (1 + I/(m r²)). Over n steps of
      // semi-implicit Euler it covers a Δt² n(n+1)/2.
      const w = world();
      const th = 0.3;
      w.addTerrain({ points: [-20, 20 * tan(th), 20, -20 * tan(th)], friction: 1 });
      const r = 0.5;
      const ball = w.addCircle({ x: r * sin(th), y: r * cos(th), radius: r, density: 1, friction: 1 });
      const [x0, y0] = pose(w, ball);
      const n = 60;
      for (let i = 0; i < n; i++) w.step();
      const [x, y] = pose(w, ball);
      const a = (2 / 3) * 10 * sin(th);
      const expected = a * DT * DT * n * (n + 1) / 2;
      near(Math.hypot(x - x0, y - y0), expected, 0.03 * expected, 'distance rolled down the slope in 1 s (m)');
      near(atan2(y0 - y, x - x0), th, 0.01, 'direction of travel: along the slope (rad)');
      const v = new Float64Array(3);
      w.readVelocity(ball, v, 0);
      near(-v[2] * r, Math.hypot(v[0], v[1]), 0.03 * Math.hypot(v[0], v[1]), 'rolling, not sliding: ω r = v (m/s)');
    },
  },
  {
    name: 'rests a box on a step of terrain, and stops one that slides into the step\'s wall',
    run(engine, world) {
      const w = world();
      // a step 0.3 m high at x = 0: lower ground to its left, the tread to its right
      w.addTerrain({ points: [-5, 0, 0, 0, 0, 0.3, 5, 0.3], friction: 0.8 });
      const onTread = w.addBox({ ...BOX, x: 0.6, y: 0.6 });
      for (let i = 0; i < 180; i++) w.step();
      const [x, y, a] = pose(w, onTread);
      near(y, 0.3 + BOX.halfWidth, 0.02, 'resting height on the tread');
      near(x, 0.6, 1e-3, 'x on the tread');
      near(a, 0, 1e-3, 'angle on the tread');
      assert.equal(w.isTouchingGround(onTread), true, 'a box resting on a step reports contact');
      // a box pushed along the lower ground at 3 m/s (frictionless) stops at the wall
      const w2 = world({ gravity: [4, -10] });
      w2.addTerrain({ points: [-5, 0, 0, 0, 0, 0.3, 5, 0.3], friction: 0 });
      const b = w2.addBox({ ...BOX, x: -2, y: BOX.halfWidth, friction: 0 });
      for (let i = 0; i < 180; i++) w2.step();
      near(pose(w2, b)[0], -BOX.halfLength, 0.02, 'a box pushed into the wall stops against it (x of its centre)');
      assert.ok(pose(w2, b)[1] < 0.3, 'and stays below the tread');
    },
  },
  {
    name: 'reports contact on terrain as on the ground, and contact with obstacles on its own',
    run(engine, world) {
      const w = world();
      const th = 0.2;
      w.addTerrain({ points: [-10, 10 * tan(th), 10, -10 * tan(th)], friction: 0.8 });
      // a stump: an obstacle piece standing on the slope's line at x = 4..4.5
      /** @param {number} x */
      const foot = (x) => -x * tan(th);
      w.addTerrain({ points: [4, foot(4), 4, foot(4) + 0.5, 4.5, foot(4) + 0.5, 4.5, foot(4.5)], friction: 0.8, obstacle: true });
      const r = 0.2;
      const ball = w.addCircle({ x: 0, y: 1, radius: r, density: 1, friction: 0.8 });
      const onStump = w.addBox({ ...BOX, x: 4.25, y: foot(4) + 0.5 + BOX.halfWidth + 0.05, halfLength: 0.2 });
      let first = -1;
      for (let i = 1; i <= 120 && first < 0; i++) {
        const clear = pose(w, ball)[1] - r - foot(pose(w, ball)[0]);
        assert.equal(w.isTouchingGround(ball), false, `no contact reported at step ${i - 1}, ${clear} m above the slope`);
        w.step();
        if (w.isTouchingGround(ball)) first = i;
      }
      assert.ok(first > 0, 'contact with the slope is reported');
      assert.equal(w.isTouchingObstacle(ball), false, 'the slope is ground, not an obstacle');
      for (let i = 0; i < 30; i++) w.step();
      assert.equal(w.isTouchingObstacle(onStump), true, 'a box on a stump touches an obstacle');
      assert.equal(w.isTouchingGround(onStump), true, 'and that counts as touching the ground');
      const w2 = world();
      w2.addGround({ friction: 0.8 });
      const plain = w2.addBox({ ...BOX, x: 0, y: BOX.halfWidth });
      w2.step();
      assert.equal(w2.isTouchingObstacle(plain), false, 'a world without obstacles reports none');
    },
  },
  {
    name: 'gives the same trajectory for the same inputs, bit for bit',
    run(engine) {
      const run = () => {
        const w = engine.createWorld(WORLD);
        try {
          w.addGround({ friction: 0.8 });
          const a = w.addBox({ ...BOX, x: 0, y: 1, angle: 0.2 });
          const b = w.addBox({ ...BOX, x: 1, y: 1.2 });
          const j = w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 1.1, lowerAngle: -1, upperAngle: 1,
            enableMotor: true, maxMotorTorque: 5, motorSpeed: 2 });
          const out = [];
          for (let i = 0; i < 200; i++) {
            w.setMotorSpeed(j, i % 40 < 20 ? 2 : -2);
            w.step();
            out.push(...pose(w, a), ...pose(w, b), w.getJointAngle(j));
          }
          return out;
        } finally {
          w.destroy();
        }
      };
      assert.deepEqual(run(), run());
    },
  },
  {
    name: 'frees what a world made: 10,000 create/destroy cycles keep memory flat',
    run(engine) {
      const cycle = () => {
        const w = engine.createWorld(WORLD);
        w.addGround({ friction: 0.8 });
        w.addTerrain({ points: [-3, 0, 1, 0, 1, 0.05, 3, 0.05], friction: 0.8 });
        w.addTerrain({ points: [3, 0.05, 3, 0.3, 3.3, 0.3, 3.3, 0.05], friction: 0.8, obstacle: true });
        const a = w.addBox({ ...BOX, x: 0, y: 0.2 });
        const b = w.addBox({ ...BOX, x: 1, y: 0.2 });
        const h = w.addCircle({ x: 1.5, y: 0.3, radius: 0.1, density: 1, friction: 0.8 });
        w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 0.2, lowerAngle: -1, upperAngle: 1, enableMotor: true, maxMotorTorque: 1, motorSpeed: 1 });
        w.addRevoluteJoint({ bodyA: b, bodyB: h, x: 1.5, y: 0.3, lowerAngle: 0, upperAngle: 0, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
        for (let i = 0; i < 3; i++) {
          w.step(); w.isTouchingGround(h); w.isTouchingObstacle(a); w.readPose(a, new Float64Array(3), 0); w.readVelocity(b, new Float64Array(3), 0); w.getMotorTorque(0); w.applyImpulse(b, 0, 1e-6);
        }
        w.destroy();
      };
      for (let i = 0; i < 500; i++) cycle();
      collect();
      const before = engine.memory?.();
      const heapBefore = process.memoryUsage().heapUsed;
      for (let i = 0; i < 10000; i++) cycle();
      collect();
      const after = engine.memory?.();
      if (before) {
        const now = /** @type {NonNullable<typeof after>} */ (after); // the same engine's memory(), as before's
        assert.equal(now.nativeBytes, before.nativeBytes, 'native memory grew');
        if (before.heapTop !== undefined) assert.equal(now.heapTop, before.heapTop, 'the native heap top moved: something leaked');
        if (before.wrappers !== undefined) assert.ok(/** @type {number} */ (now.wrappers) <= before.wrappers, 'binding wrappers piled up');
      }
      // a leak of 100 bytes of JS per cycle would pass 1 MB
      const grown = process.memoryUsage().heapUsed - heapBefore;
      assert.ok(grown < 1024 * 1024, `JS heap grew ${grown} bytes over 10,000 cycles`);
    },
  },
  {
    name: 'rejects bad calls with a clear error instead of corrupting the world',
    run(engine, world) {
      const w = world();
      const a = w.addBox({ ...BOX, x: 0, y: 1 });
      assert.throws(() => w.readPose(42, new Float64Array(3), 0), /unknown body 42/);
      assert.throws(() => w.setMotorSpeed(7, 1), /unknown joint 7/);
      assert.throws(() => w.readVelocity(42, new Float64Array(3), 0), /unknown body 42/);
      assert.throws(() => w.getMotorTorque(7), /unknown joint 7/);
      assert.throws(() => w.applyImpulse(42, 1, 0), /unknown body 42/);
      assert.throws(() => w.applyImpulse(a, NaN, 0), /ix must be a finite number/);
      assert.throws(() => w.addBox({ ...BOX, x: NaN, y: 1 }), /x must be a finite number/);
      assert.throws(() => w.addTerrain({ points: [0, 0, -1, 0], friction: 1 }), /x must not decrease/);
      assert.throws(() => w.addTerrain({ points: [0, 0, 1, NaN], friction: 1 }), /points\[3\] must be a finite number/);
      assert.throws(() => w.addTerrain({ points: [0, 0], friction: 1 }), /at least two/);
      assert.throws(() => w.addTerrain({ points: [0, 0, 0.001, 0], friction: 1 }), /within 0.005 m/);
      assert.throws(() => w.addRevoluteJoint({ bodyA: a, bodyB: 9, x: 0, y: 1, lowerAngle: 0, upperAngle: 0, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 }),
        /unknown body 9/);
      w.step();
      assert.ok(pose(w, a)[1] < 1, 'the world still works');
    },
  },
  {
    name: 'refuses use after destroy, and destroys twice harmlessly',
    run(engine) {
      const w = engine.createWorld(WORLD);
      w.destroy();
      assert.throws(() => w.step(), /destroyed/);
      w.destroy();
    },
  },
];

/**
 * @param {import('../../simulation/physics-adapter.js').World} w
 * @param {number} id  a body
 */
function pose(w, id) {
  const o = new Float64Array(3);
  w.readPose(id, o, 0);
  return [...o];
}

/**
 * Runs one case with worlds that are destroyed afterwards.
 * @param {ConformanceCase} c
 * @param {import('../../simulation/physics-adapter.js').Engine} engine
 */
export function runCase(c, engine) {
  /** @type {import('../../simulation/physics-adapter.js').World[]} */
  const worlds = [];
  try {
    c.run(engine, (def = {}) => {
      const w = engine.createWorld({ ...WORLD, ...def });
      worlds.push(w);
      return w;
    });
  } finally {
    for (const w of worlds) w.destroy();
  }
}

/**
 * Runs the whole suite; never throws for a failed case.
 * @param {import('../../simulation/physics-adapter.js').Engine} engine
 * @returns {{ name: string, ok: boolean, error?: string, ms: number }[]}
 */
export function checkAdapter(engine) {
  return conformanceCases.map((c) => {
    const t = performance.now();
    try {
      runCase(c, engine);
      return { name: c.name, ok: true, ms: performance.now() - t };
    } catch (e) {
      return { name: c.name, ok: false, error: String(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e).split('\n')[0], ms: performance.now() - t };
    }
  });
}
