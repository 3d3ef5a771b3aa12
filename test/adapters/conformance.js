// The physics adapter conformance suite: facts of physics and of the
// contract (lib/physics-adapter.js) that every adapter must satisfy. It is
// parametrised over adapters, so a new engine (or a user's own) runs the same
// cases. Tolerances are stated where the integrator makes answers approximate.
import { describe, it, expect, beforeAll, afterEach } from 'vitest';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';

// A real garbage collection before each heap reading, so that the leak check
// measures live objects, not garbage that has not been collected yet.
setFlagsFromString('--expose-gc');
const gc = runInNewContext('gc');

const DT = 1 / 60;
const WORLD = { gravity: [0, -10], timeStep: DT, velocityIterations: 8, positionIterations: 3 };
const BOX = { angle: 0, halfLength: 0.5, halfWidth: 0.1, density: 1, friction: 0.8 };

/**
 * @param {string} label
 * @param {() => Promise<import('../../lib/physics-adapter.js').Engine>} load
 */
export function describeAdapter(label, load) {
  describe(`physics adapter: ${label}`, () => {
    let engine;
    const worlds = [];
    const world = (def = {}) => {
      const w = engine.createWorld({ ...WORLD, ...def });
      worlds.push(w);
      return w;
    };
    const pose = (w, id) => { const o = new Float64Array(3); w.readPose(id, o, 0); return [...o]; };
    beforeAll(async () => { engine = await load(); });
    afterEach(() => { for (const w of worlds.splice(0)) w.destroy(); });

    it('names itself and its version', () => {
      expect(typeof engine.name).toBe('string');
      expect(engine.version).toMatch(/^\d+\.\d+/);
    });

    it('drops a free body by ½gt² (within one step of semi-implicit Euler error)', () => {
      const w = world();
      const b = w.addBox({ ...BOX, x: 0, y: 100 });
      const n = 60;
      for (let i = 0; i < n; i++) w.step();
      const t = n * DT;
      const fallen = 100 - pose(w, b)[1];
      expect(Math.abs(fallen - 0.5 * 10 * t * t)).toBeLessThanOrEqual(10 * DT * t + 1e-4);
      expect(fallen).toBeGreaterThan(4.8);
    });

    it('lands bodies on the ground and holds them there', () => {
      const w = world();
      w.addGround({ friction: 0.8 });
      const b = w.addBox({ ...BOX, x: 0, y: 1 });
      for (let i = 0; i < 180; i++) w.step();
      const [x, y, a] = pose(w, b);
      expect(y).toBeCloseTo(BOX.halfWidth, 1);
      expect(Math.abs(x)).toBeLessThan(1e-3);
      expect(Math.abs(a)).toBeLessThan(1e-3);
    });

    it('never lets bodies of the creature collide with each other', () => {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1 });
      const b = w.addBox({ ...BOX, x: 0.2, y: 1.05 }); // overlapping a
      for (let i = 0; i < 60; i++) w.step();
      expect(pose(w, a)[0]).toBeCloseTo(0, 6);
      expect(pose(w, b)[0]).toBeCloseTo(0.2, 6);
      expect(pose(w, b)[1]).toBeCloseTo(1.05, 6);
    });

    it('holds joint limits under a motor pushing against them', () => {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1, density: 20 });
      const b = w.addBox({ ...BOX, x: 1, y: 1 });
      const j = w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 1, lowerAngle: -0.5, upperAngle: 0.5,
        enableMotor: true, maxMotorTorque: 50, motorSpeed: 4 });
      let max = -Infinity;
      for (let i = 0; i < 180; i++) { w.step(); max = Math.max(max, w.getJointAngle(j)); }
      expect(max).toBeGreaterThan(0.45);
      expect(max).toBeLessThan(0.5 + 0.035); // Box2D's angular slop is 2°
      w.setMotorSpeed(j, -4);
      let min = Infinity;
      for (let i = 0; i < 180; i++) { w.step(); min = Math.min(min, w.getJointAngle(j)); }
      expect(min).toBeGreaterThan(-0.5 - 0.035);
      expect(min).toBeLessThan(-0.45);
    });

    it('drives a motor to its commanded speed within its torque limit, and not beyond', () => {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1, density: 50 });
      const b = w.addBox({ ...BOX, x: 1, y: 1 });
      const j = w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 1, lowerAngle: -3, upperAngle: 3,
        enableMotor: true, maxMotorTorque: 10, motorSpeed: 1.5 });
      for (let i = 0; i < 30; i++) w.step();
      expect(w.getJointSpeed(j)).toBeCloseTo(1.5, 3);
      expect(w.getJointAngle(j)).toBeGreaterThan(0);
      // a torque too small for the load accelerates slower than a strong one
      const w2 = world({ gravity: [0, 0] });
      const a2 = w2.addBox({ ...BOX, x: 0, y: 1, density: 50 });
      const b2 = w2.addBox({ ...BOX, x: 1, y: 1 });
      const j2 = w2.addRevoluteJoint({ bodyA: a2, bodyB: b2, x: 0.5, y: 1, lowerAngle: -3, upperAngle: 3,
        enableMotor: true, maxMotorTorque: 0.001, motorSpeed: 1.5 });
      w2.step();
      expect(w2.getJointSpeed(j2)).toBeLessThan(0.5);
    });

    it('reports the joint angle relative to the pose at creation', () => {
      const w = world({ gravity: [0, 0] });
      const a = w.addBox({ ...BOX, x: 0, y: 1 });
      const b = w.addBox({ ...BOX, x: 0.5, y: 1.5, angle: Math.PI / 2 });
      const j = w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 1, lowerAngle: -1, upperAngle: 1,
        enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
      w.step();
      expect(w.getJointAngle(j)).toBeCloseTo(0, 6);
    });

    it('reports head–ground contact on the step it happens and not before', () => {
      const w = world();
      w.addGround({ friction: 0.8 });
      const r = 0.2;
      const h = w.addCircle({ x: 0, y: 1, radius: r, density: 1, friction: 0.8 });
      let first = -1;
      let bottomAtFirst = NaN;
      let bottomBefore = NaN;
      for (let i = 1; i <= 120 && first < 0; i++) {
        const before = pose(w, h)[1] - r;
        w.step();
        if (w.isTouchingGround(h)) { first = i; bottomAtFirst = pose(w, h)[1] - r; bottomBefore = before; }
      }
      expect(first).toBeGreaterThan(0);
      // it was clear of the ground before that step and within one step's travel of it after
      expect(bottomBefore).toBeGreaterThan(0);
      expect(bottomAtFirst).toBeLessThan(0.01 + 10 * first * DT * DT);
    });

    it('keeps a locked revolute joint (both limits 0) from rotating', () => {
      const w = world();
      w.addGround({ friction: 0.8 });
      const torso = w.addBox({ ...BOX, x: 0, y: 2, angle: 0.3 });
      const head = w.addCircle({ x: 0.5, y: 2.2, radius: 0.15, density: 1, friction: 0.8 });
      const j = w.addRevoluteJoint({ bodyA: torso, bodyB: head, x: 0.5, y: 2.2, lowerAngle: 0, upperAngle: 0,
        enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
      let worst = 0;
      for (let i = 0; i < 240; i++) { w.step(); worst = Math.max(worst, Math.abs(w.getJointAngle(j))); }
      expect(worst).toBeLessThan(0.035);
    });

    it('gives the same trajectory for the same inputs, bit for bit', () => {
      const run = () => {
        const w = world();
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
        w.destroy();
        return out;
      };
      expect(run()).toEqual(run());
    });

    it('frees what a world made: 10,000 create/destroy cycles keep memory flat', () => {
      const cycle = () => {
        const w = engine.createWorld(WORLD);
        w.addGround({ friction: 0.8 });
        const a = w.addBox({ ...BOX, x: 0, y: 0.2 });
        const b = w.addBox({ ...BOX, x: 1, y: 0.2 });
        const h = w.addCircle({ x: 1.5, y: 0.3, radius: 0.1, density: 1, friction: 0.8 });
        w.addRevoluteJoint({ bodyA: a, bodyB: b, x: 0.5, y: 0.2, lowerAngle: -1, upperAngle: 1, enableMotor: true, maxMotorTorque: 1, motorSpeed: 1 });
        w.addRevoluteJoint({ bodyA: b, bodyB: h, x: 1.5, y: 0.3, lowerAngle: 0, upperAngle: 0, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
        for (let i = 0; i < 3; i++) { w.step(); w.isTouchingGround(h); w.readPose(a, new Float64Array(3), 0); }
        w.destroy();
      };
      for (let i = 0; i < 500; i++) cycle();
      gc();
      const before = engine.memory?.();
      const heapBefore = process.memoryUsage().heapUsed;
      for (let i = 0; i < 10000; i++) cycle();
      gc();
      const after = engine.memory?.();
      if (before) {
        expect(after.nativeBytes).toBe(before.nativeBytes);
        if (before.heapTop !== undefined) expect(after.heapTop).toBe(before.heapTop);
        if (before.wrappers !== undefined) expect(after.wrappers).toBeLessThanOrEqual(before.wrappers);
      }
      // A leak of 100 bytes of JS per cycle would pass 1 MB.
      gc();
      expect(process.memoryUsage().heapUsed - heapBefore).toBeLessThan(1024 * 1024);
    });

    it('rejects bad calls with a clear error instead of corrupting the world', () => {
      const w = world();
      const a = w.addBox({ ...BOX, x: 0, y: 1 });
      expect(() => w.readPose(42, new Float64Array(3), 0)).toThrow(/unknown body 42/);
      expect(() => w.setMotorSpeed(7, 1)).toThrow(/unknown joint 7/);
      expect(() => w.addBox({ ...BOX, x: NaN, y: 1 })).toThrow(/x must be a finite number/);
      expect(() => w.addRevoluteJoint({ bodyA: a, bodyB: 9, x: 0, y: 1, lowerAngle: 0, upperAngle: 0, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 }))
        .toThrow(/unknown body 9/);
      // the world still works
      w.step();
      expect(pose(w, a)[1]).toBeLessThan(1);
    });

    it('refuses use after destroy', () => {
      const w = engine.createWorld(WORLD);
      w.destroy();
      expect(() => w.step()).toThrow(/destroyed/);
      expect(() => w.destroy()).not.toThrow();
    });
  });
}
