import { describeAdapter } from './conformance.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { describe, it, expect } from 'vitest';

describeAdapter('box2d-wasm', createEngine);

const WORLD = { gravity: [0, -10], timeStep: 1 / 60, velocityIterations: 8, positionIterations: 3 };
const BOX = { angle: 0, halfLength: 0.5, halfWidth: 0.1, density: 1, friction: 0.8 };

describe('box2d-wasm adapter', () => {
  it('loads the WASM once per process and records which build it runs', async () => {
    const a = await createEngine();
    expect(a.build).toBe('Box2D.wasm');
    const top = a.memory().heapTop;
    // A world made by the first engine and still alive occupies the heap...
    const world = a.createWorld({ gravity: [0, -10], timeStep: 1 / 60, velocityIterations: 8, positionIterations: 3 });
    for (let i = 0; i < 50; i++) world.addBox({ x: i, y: 1, angle: 0, halfLength: 0.5, halfWidth: 0.1, density: 1, friction: 0.8 });
    // ...which a second engine sees only if it shares the same WASM instance.
    const b = await createEngine();
    expect(b.memory().heapTop).toBeGreaterThan(top);
    world.destroy();
  });

  // The adapter reads positions and velocities straight from the WASM heap
  // through a Float32Array view, which memory growth replaces.
  it('reads poses and velocities right after WASM memory grows under a live world', async () => {
    const engine = await createEngine();
    const read = (w, id) => { const p = new Float64Array(3), v = new Float64Array(3); w.readPose(id, p, 0); w.readVelocity(id, v, 0); return [...p, ...v]; };
    const world = engine.createWorld(WORLD);
    const other = engine.createWorld(WORLD);
    try {
      world.addGround({ friction: 0.8 });
      const box = world.addBox({ ...BOX, x: 0, y: 1, angle: 0.3 });
      for (let i = 0; i < 10; i++) world.step();
      const before = read(world, box);
      const bytes = engine.memory().nativeBytes;
      while (engine.memory().nativeBytes === bytes) {
        for (let i = 0; i < 1000; i++) other.addBox({ ...BOX, x: i, y: 1 });
      }
      expect(read(world, box)).toEqual(before);
      world.step();
      const after = read(world, box);
      expect(after.every(Number.isFinite)).toBe(true);
      expect(after).not.toEqual(before);
    } finally {
      world.destroy();
      other.destroy();
    }
  });

  // The defs and shapes a world is built from are reused across worlds, so
  // a field one world set must never carry over into the next.
  it('builds a world the same whatever was built before it', async () => {
    const engine = await createEngine();
    const run = () => {
      const w = engine.createWorld(WORLD);
      try {
        w.addGround({ friction: 0.8 });
        const head = w.addCircle({ x: 0.5, y: 0.6, radius: 0.1, density: 1, friction: 0.8 });
        const a = w.addBox({ ...BOX, x: 0, y: 0.5 });
        w.addRevoluteJoint({ bodyA: a, bodyB: head, x: 0.5, y: 0.6, lowerAngle: 0, upperAngle: 0, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0 });
        const out = [];
        for (let i = 0; i < 120; i++) { w.step(); out.push(...read(w, head), ...read(w, a)); }
        return out;
      } finally {
        w.destroy();
      }
    };
    const read = (w, id) => { const p = new Float64Array(3); w.readPose(id, p, 0); return [...p]; };
    const first = run();
    // Everything set differently: angles, sizes, densities, frictions,
    // collision groups, terrain, a motor and limits.
    const w = engine.createWorld({ ...WORLD, gravity: [1, -3] });
    w.addTerrain({ points: [-5, 0.2, 0, 0, 5, 0.3], friction: 0.1 });
    w.addTerrain({ points: [1, 0, 1, 0.5, 1.2, 0.5], friction: 0.3, obstacle: true });
    const b = w.addBox({ x: 0, y: 2, angle: 1.1, halfLength: 0.9, halfWidth: 0.4, density: 7, friction: 0.05 });
    const c = w.addCircle({ x: 0.2, y: 2.1, radius: 0.7, density: 3, friction: 0.1 });
    w.addRevoluteJoint({ bodyA: b, bodyB: c, x: 0.1, y: 2, lowerAngle: -2, upperAngle: 2, enableMotor: true, maxMotorTorque: 50, motorSpeed: 3 });
    w.applyImpulse(b, 2, 1);
    w.step();
    w.destroy();
    expect(run()).toEqual(first);
  });

  it('leaves no process-wide error handlers behind (emscripten installs some)', async () => {
    await createEngine();
    expect(process.listeners('unhandledRejection').some((l) => /throw/.test(String(l)) && String(l).length < 40)).toBe(false);
  });
});
