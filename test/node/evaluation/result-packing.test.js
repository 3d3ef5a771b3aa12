import { describe, it, expect } from 'vitest';
import { resultLayout } from '../../../lib/node/evaluation/result-packing.js';

describe('result packing', () => {
  it("round-trips a result through the report's layout, bit for bit", () => {
    const layout = resultLayout();
    const r = { fitness: { total: 1 / 3, distance: 99999.123456789, backtrack: -0.25, headContact: -5000, time: -12 }, steps: 1200, goalReached: true, headTouched: false };
    const out = new Float64Array(layout.width * 2);
    layout.pack(r, out, layout.width);
    expect(layout.unpack(out, layout.width)).toEqual(r);
    const walked = { ...r, distance: -0.1234567891 };
    layout.pack(walked, out, 0);
    expect(layout.unpack(out, 0)).toEqual(walked);
  });

  it('carries any fitness terms and a behaviour descriptor, in the width they need', () => {
    const layout = resultLayout({ terms: ['total', 'progress', 'upright'], descriptorLength: 3 });
    expect(layout.width).toBe(3 + 4 + 3);
    const r = { fitness: { total: 2, progress: 1.5, upright: 0.5 }, steps: 7, goalReached: false, headTouched: true, failed: 'physics-explosion', descriptor: [0.25, 1, 0] };
    const out = [];
    layout.pack(r, out, 0);
    expect(out).toHaveLength(layout.width);
    expect(layout.unpack(out, 0)).toEqual(r);
  });

  it('refuses a failure it has no code for, rather than losing its text: it throws that text (an engine\'s error as its own message)', () => {
    const failing = (failed) => () => resultLayout().pack({ fitness: { total: 0, distance: 0, backtrack: 0, headContact: 0, time: 0 }, steps: 0, goalReached: false, headTouched: false, failed }, [], 0);
    expect(failing('engine-error: boom')).toThrow(/^boom$/);
    expect(failing('timeout: evaluation took longer than 5 ms')).toThrow(/^timeout: evaluation took longer than 5 ms$/);
  });
});
