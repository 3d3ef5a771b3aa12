import { describeAdapter } from './conformance.js';
import { createEngine } from '../../adapters/box2d-wasm.js';
import { describe, it, expect } from 'vitest';

describeAdapter('box2d-wasm', createEngine);

describe('box2d-wasm adapter', () => {
  it('loads the WASM once per process and records which build it runs', async () => {
    const a = await createEngine();
    const b = await createEngine();
    expect(a.build).toBe('Box2D.wasm');
    expect(a.memory().nativeBytes).toBe(b.memory().nativeBytes);
  });

  it('leaves no process-wide error handlers behind (emscripten installs some)', async () => {
    await createEngine();
    expect(process.listeners('unhandledRejection').some((l) => /throw/.test(String(l)) && String(l).length < 40)).toBe(false);
  });
});
