// scalbn below is ported from fdlibm's s_scalbn.c (http://www.netlib.org/fdlibm).
//
// ====================================================
// Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//
// Developed at SunSoft, a Sun Microsystems, Inc. business.
// Permission to use, copy, modify, and distribute this
// software is freely granted, provided that this notice
// is preserved.
// ====================================================
//
// One shared scratch double and its two 32-bit halves: fdlibm reads and
// writes a double's high and low words, and doing it through one buffer keeps
// every call free of allocation.
const f64 = new Float64Array(1);
const u32 = new Uint32Array(f64.buffer);
const i32 = new Int32Array(f64.buffer);
// The word order follows the platform's byte order, so the code is right on a
// big-endian engine too (none of ours is, but the check costs nothing).
const HI = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1 ? 1 : 0;
const LO = 1 - HI;

/** The high word, signed, as fdlibm's int32_t. @param {number} x @returns {number} */
export const high = (x) => { f64[0] = x; return i32[HI]; };
/** The low word, unsigned, as fdlibm's uint32_t. @param {number} x @returns {number} */
export const low = (x) => { f64[0] = x; return u32[LO]; };
/** The double whose words are hi and lo (each taken mod 2^32). @param {number} hi @param {number} lo @returns {number} */
export const words = (hi, lo) => { u32[HI] = hi; u32[LO] = lo; return f64[0]; };
/** x with its low word replaced. @param {number} x @param {number} lo @returns {number} */
export const withLow = (x, lo) => { f64[0] = x; u32[LO] = lo; return f64[0]; };
/** x with its high word replaced. @param {number} x @param {number} hi @returns {number} */
export const withHigh = (x, hi) => { f64[0] = x; u32[HI] = hi; return f64[0]; };

const two54 = 1.80143985094819840000e+16;
const twom54 = 5.55111512312578270212e-17;
const huge = 1.0e+300;
const tiny = 1.0e-300;

/** x * 2^n, rounded once (C's scalbn), without Math.pow. @param {number} x @param {number} n @returns {number} */
export const scalbn = (x, n) => {
  let hx = high(x);
  const lx = low(x);
  let k = (hx & 0x7ff00000) >> 20;
  if (k === 0) {
    if ((lx | (hx & 0x7fffffff)) === 0) return x;
    x *= two54;
    hx = high(x);
    k = ((hx & 0x7ff00000) >> 20) - 54;
    if (n < -50000) return tiny * x;
  }
  if (k === 0x7ff) return x + x;
  k += n;
  if (k > 0x7fe) return huge * (x < 0 ? -huge : huge);
  if (k > 0) return withHigh(x, (hx & 0x800fffff) | (k << 20));
  if (k <= -54) {
    if (n > 50000) return huge * (x < 0 ? -huge : huge);
    return tiny * (x < 0 ? -tiny : tiny);
  }
  k += 54;
  return withHigh(x, (hx & 0x800fffff) | (k << 20)) * twom54;
};
