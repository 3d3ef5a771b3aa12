import { describeAdapter } from './conformance.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { describe, it, expect } from 'vitest';

describeAdapter('box2d-wasm', createEngine);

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

  it('leaves no process-wide error handlers behind (emscripten installs some)', async () => {
    await createEngine();
    expect(process.listeners('unhandledRejection').some((l) => /throw/.test(String(l)) && String(l).length < 40)).toBe(false);
  });
});
