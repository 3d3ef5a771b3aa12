// lib/math computes every function to the bit as Node 20's Math does: the
// same results for pseudo-random arguments over every range the algorithms
// branch on (a million and more per function) and for every special case.
// On another runtime Math itself is what differs, so the comparison only
// means something on Node 20 (V8 11.3, fdlibm): elsewhere it is skipped, and
// bench/runtime-math.js shows our functions agreeing across runtimes.
import { describe, it, expect } from 'vitest';
import * as M from '../../lib/math/index.js';

const ON_NODE_20 = typeof process !== 'undefined' && process.versions?.v8?.startsWith('11.3.');

// A linear congruential generator: the same arguments on every run.
const source = (seed) => {
  let s = seed >>> 0;
  return () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 4294967296; };
};
const f64 = new Float64Array(1);
const u32 = new Uint32Array(f64.buffer);

/** A sampler per range: each returns one argument. */
const ranges = (r) => ({
  unit: () => (r() - 0.5) * 2,
  small: () => (r() - 0.5) * 20,
  medium: () => (r() - 0.5) * 2e6, // trig: the medium reduction, up to 2^19 pi/2
  large: () => (r() - 0.5) * 2e20,
  huge: () => (r() - 0.5) * 3.5e308,
  tiny: () => (r() - 0.5) * 1e-7,
  subnormal: () => (r() - 0.5) * 4.4e-308,
  // any bit pattern: every exponent, NaNs and infinities among them
  bits: () => { u32[0] = (r() * 4294967296) >>> 0; u32[1] = (r() * 4294967296) >>> 0; return f64[0]; },
});

const SPECIAL = [0, -0, Infinity, -Infinity, NaN, 1, -1, 0.5, -0.5, 2, -2, 3, 10, 5e-324, -5e-324, 2.2250738585072014e-308,
  2.225073858507201e-308, 1.7976931348623157e308, -1.7976931348623157e308, Math.PI, -Math.PI, Math.PI / 2, Math.PI / 4, 3 * Math.PI / 4,
  1e22, 1e300, 2 ** 19 * Math.PI / 2, 2 ** 20 * Math.PI / 2, 6381956970095103 * 2 ** 797, 5.319372648326541e255, 22, -22, 709.782712893384,
  709.7827128933841, -745.1332191019411, -745.1332191019412, 1e-300, 2 ** -28, 2 ** -27, 2 ** -54, 0.34657359027997264, 1.0397207708399179,
  56 * Math.LN2, 0.6744, 0.4375, 1.1875, 2.4375, 2 ** 66, 1 + 2 ** -52, 1 - 2 ** -53, 0.7853981633974483, 1.5707963267948966];
// near every multiple of pi/2 up to 64: where the reduction cancels most
for (let k = 1; k <= 64; k++) for (const d of [-2, -1, 0, 1, 2]) SPECIAL.push(k * (Math.PI / 2) + d * 2 ** -50 * k);
// near multiples of pi/2 in the medium range whose reduction takes fdlibm's
// third round (pio2_3): without it sin, cos or tan of these is a bit off
SPECIAL.push(46066.74387591393, 65359.26436160885, 130718.5287232177, 183107.7278144811);

// Arguments in typed arrays and one call per function in a tight loop: a
// million comparisons take milliseconds, not seconds.
const fill = (n, gens) => { const a = new Float64Array(n); for (let i = 0; i < n; i++) a[i] = gens[i % gens.length](); return a; };
const sameUnary = (name, ours, ref, xs) => {
  let first = null;
  for (let i = 0; i < xs.length; i++) {
    const o = ours(xs[i]), m = ref(xs[i]);
    if (!Object.is(o, m)) { first = `${name}(${xs[i]}) = ${o}, Math says ${m}`; break; }
  }
  expect(first, name).toBeNull();
};
const sameBinary = (name, ours, ref, xs, ys) => {
  let first = null;
  for (let i = 0; i < xs.length; i++) {
    const o = ours(xs[i], ys[i]), m = ref(xs[i], ys[i]);
    if (!Object.is(o, m)) { first = `${name}(${xs[i]}, ${ys[i]}) = ${o}, Math says ${m}`; break; }
  }
  expect(first, name).toBeNull();
};
const withSpecials = (xs) => Float64Array.from([...xs, ...SPECIAL, ...SPECIAL.map((x) => -x)]);

const N = 1_040_000; // 130,000 from each of the 8 ranges
const unaries = ['sin', 'cos', 'tan', 'atan', 'exp', 'expm1', 'log', 'tanh'];

describe.runIf(ON_NODE_20)('lib/math is Math as Node 20 computes it, to the bit', () => {
  for (const name of unaries) {
    it(`${name}: ${N.toLocaleString('en-US')} pseudo-random arguments over every range, and the special cases`, () => {
      sameUnary(name, M[name], Math[name], withSpecials(fill(N, Object.values(ranges(source(name.length * 7919))))));
    });
  }

  it(`atan2: ${N.toLocaleString('en-US')} pseudo-random pairs, and every pair of special values`, () => {
    const r = source(31337);
    const gs = Object.values(ranges(r));
    const pairs = [];
    for (const a of SPECIAL.slice(0, 30)) for (const b of SPECIAL.slice(0, 30)) pairs.push([a, b], [-a, b], [a, -b]);
    const xs = Float64Array.from([...fill(N, gs), ...pairs.map((p) => p[0])]);
    // the second argument's range cycles more slowly, so every range meets every other
    const ys = Float64Array.from([...fill(N, gs.flatMap((g) => Array(9).fill(g))), ...pairs.map((p) => p[1])]);
    sameBinary('atan2', M.atan2, Math.atan2, xs, ys);
  });

  it('pow and **: over a million pseudo-random pairs (real, integer and half-integer exponents), and the special cases', () => {
    const r = source(4242);
    const gs = Object.values(ranges(r));
    const pairs = [];
    for (let i = 0; i < N; i++) {
      const x = gs[i % 8]();
      switch ((i >> 3) % 5) {
        case 0: pairs.push([Math.abs(x), (r() - 0.5) * 8]); break;
        case 1: pairs.push([x, Math.round((r() - 0.5) * 64)]); break; // integer exponents, negative bases
        case 2: pairs.push([x, gs[(i >> 5) % 8]()]); break;
        case 3: pairs.push([1 + (r() - 0.5) * 2e-6, (r() - 0.5) * 1e11]); break; // |y| > 2^31 near x = 1
        default: pairs.push([Math.abs(x), Math.round((r() - 0.5) * 16) / 2]); break;
      }
    }
    const ys = [0, -0, 0.5, -0.5, 1, -1, 2, -2, 3, -3, 1 / 3, 2 ** 31, 2 ** 31 + 1, 2 ** 53, 2 ** 53 + 2, 2 ** 64, 2 ** 65, 1024, -1074, -1075, 1e-20,
      Infinity, -Infinity, NaN, 0.37, 7.5];
    for (const x of SPECIAL) for (const y of ys) pairs.push([x, y], [-x, y]);
    pairs.push([-8, 1 / 3], [0, -1], [-0, -1], [-0, -3], [-0, 3], [-Infinity, 3], [-Infinity, -3], [-Infinity, 2], [1, Infinity], [-1, Infinity],
      [-1, -Infinity], [2, 1023.9999999999999], [2, -1074.5], [0.5, 1075], [10, 308.25471555991675], [10, -323.3062153431158]);
    const xs = Float64Array.from(pairs, (p) => p[0]);
    const ps = Float64Array.from(pairs, (p) => p[1]);
    sameBinary('pow', M.pow, Math.pow, xs, ps);
    sameBinary('**', M.pow, (x, y) => x ** y, xs, ps);
    // x * x in place of x ** 2 is exact: V8's pow returns x * x for y = 2
    sameUnary('x*x', (x) => x * x, (x) => M.pow(x, 2), xs);
  });
});

describe('lib/math, on any runtime', () => {
  it('matches the values Node 20 gave, recorded (so a browser or another Node can check itself)', () => {
    // Arguments where Chromium 156's Math (LLVM-libc) and Node 20's round
    // apart: a lib/math that fell back to the runtime's Math fails here in
    // a browser or on a newer Node. [function, arguments, Node 20's value]
    const RECORDED = [
      ['log', [1.6630000000000007], 0.5086232002107911], ['exp', [-10], 0.00004539992976248485],
      ['pow', [4.981999999999999, 0.37], 1.8115043347033226], ['sin', [3.952], -0.7245679789829991],
      ['cos', [5.683999999999999], 0.8257953511302925], ['tan', [-2.5140000000000002], 0.7254340708242846],
      ['atan2', [-0.07000000000000028, 3.1], -0.022576808486861236], ['tanh', [-0.1899999999999995], -0.18774620586828497],
      ['atan', [-3.38], -1.2831438617897546],
    ];
    for (const [name, args, value] of RECORDED) expect(M[name](...args), `${name}(${args})`).toBe(value);
    // CMA-ES's third recombination weight for lambda = 20 (Chromium: 1.2527629684953678)
    expect(M.log(21 / 2) - M.log(3)).toBe(1.252762968495368);
  });
});
