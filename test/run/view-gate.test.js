import { describe, it, expect } from 'vitest';
import { createViewGate } from '../../lib/run/view-gate.js';

/** 'waiting' while the gate holds, else 'released' (after the microtasks that release it). */
const stateOf = async (p) => Promise.race([p.then(() => 'released'), new Promise((r) => setTimeout(() => r('waiting'), 20))]);

describe('watch mode\'s gate', () => {
  it('never holds a run no page watches', async () => {
    expect(await stateOf(createViewGate().wait(0))).toBe('released');
  });

  it('holds a watched run until the page has shown that generation (an older one does not release it)', async () => {
    const gate = createViewGate();
    gate.watch(true);
    const w = gate.wait(3);
    gate.shown(2);
    expect(await stateOf(w)).toBe('waiting');
    gate.shown(3);
    expect(await stateOf(w)).toBe('released');
    // shown already: no wait
    expect(await stateOf(gate.wait(3))).toBe('released');
  });

  it('lets go when the page stops watching or the run is stopped', async () => {
    const gate = createViewGate();
    gate.watch(true);
    const a = gate.wait(0);
    gate.watch(false);
    expect(await stateOf(a)).toBe('released');
    gate.watch(true);
    const stop = new AbortController();
    const b = gate.wait(1, stop.signal);
    stop.abort();
    expect(await stateOf(b)).toBe('released');
  });

  it('waits a bounded time for a page that has gone, then not again until the page catches up', async () => {
    const gate = createViewGate({ timeoutMs: 30 });
    gate.watch(true);
    const w = gate.wait(5);
    expect(await stateOf(w)).toBe('waiting');
    await new Promise((r) => setTimeout(r, 40));
    expect(await stateOf(w)).toBe('released');
    expect(gate.timeouts).toBe(1);
    // gone quiet: the next generations are not held
    expect(await stateOf(gate.wait(6))).toBe('released');
    gate.shown(4);
    expect(await stateOf(gate.wait(7))).toBe('released');
    // back, and caught up: held again
    gate.shown(6);
    expect(await stateOf(gate.wait(7))).toBe('waiting');
  });
});
