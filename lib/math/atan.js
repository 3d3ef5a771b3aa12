// Ported to JavaScript from fdlibm (http://www.netlib.org/fdlibm) as V8 11
// (Node 20) compiles it in src/base/ieee754.cc, so that every engine computes
// these functions to the bit as Node 20 does.
//
// ====================================================
// Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//
// Developed at SunSoft, a Sun Microsystems, Inc. business.
// Permission to use, copy, modify, and distribute this
// software is freely granted, provided that this notice
// is preserved.
// ====================================================
import { high, low } from './bits.js';
import { horner5, horner6 } from './poly.js';

const atanhi = new Float64Array([
  4.63647609000806093515e-01, 7.85398163397448278999e-01,
  9.82793723247329054082e-01, 1.57079632679489655800e+00,
]);
const atanlo = new Float64Array([
  2.26987774529616870924e-17, 3.06161699786838301793e-17,
  1.39033110312309984516e-17, 6.12323399573676603587e-17,
]);
// s_atan.c's aT[0], aT[2] … aT[10] and aT[1], aT[3] … aT[9]: the two
// polynomials in x^4 it splits the series into.
const aT_EVEN = new Float64Array([
  3.33333333333329318027e-01, 1.42857142725034663711e-01, 9.09088713343650656196e-02,
  6.66107313738753120669e-02, 4.97687799461593236017e-02, 1.62858201153657823623e-02,
]);
const aT_ODD = new Float64Array([
  -1.99999999998764832476e-01, -1.11111104054623557880e-01, -7.69187620504482999495e-02,
  -5.83357013379057348645e-02, -3.65315727442169155270e-02,
]);
const huge = 1.0e300;

/** The arctangent, as Node 20's Math.atan. @param {number} x @returns {number} */
export const atan = (x) => {
  let id;
  const hx = high(x);
  const ix = hx & 0x7fffffff;
  if (ix >= 0x44100000) {
    if (ix > 0x7ff00000 || (ix === 0x7ff00000 && low(x) !== 0)) return x + x;
    return hx > 0 ? atanhi[3] + atanlo[3] : -atanhi[3] - atanlo[3];
  }
  if (ix < 0x3fdc0000) {
    if (ix < 0x3e400000) {
      if (huge + x > 1) return x;
    }
    id = -1;
  } else {
    x = Math.abs(x);
    if (ix < 0x3ff30000) {
      if (ix < 0x3fe60000) { id = 0; x = (2.0 * x - 1) / (2.0 + x); } else { id = 1; x = (x - 1) / (x + 1); }
    } else if (ix < 0x40038000) {
      id = 2; x = (x - 1.5) / (1 + 1.5 * x);
    } else {
      id = 3; x = -1.0 / x;
    }
  }
  let z = x * x;
  const w = z * z;
  const s1 = z * horner6(w, aT_EVEN);
  const s2 = w * horner5(w, aT_ODD);
  if (id < 0) return x - x * (s1 + s2);
  z = atanhi[id] - ((x * (s1 + s2) - atanlo[id]) - x);
  return hx < 0 ? -z : z;
};

const tiny = 1.0e-300;
const pi_o_4 = 7.8539816339744827900E-01;
const pi_o_2 = 1.5707963267948965580E+00;
const pi = 3.1415926535897931160E+00;
const pi_lo = 1.2246467991473531772E-16;

/** The angle of the point (x, y), as Node 20's Math.atan2(y, x). @param {number} y @param {number} x @returns {number} */
export const atan2 = (y, x) => {
  let z;
  const hx = high(x);
  const lx = low(x);
  const ix = hx & 0x7fffffff;
  const hy = high(y);
  const ly = low(y);
  const iy = hy & 0x7fffffff;
  if ((ix | ((lx | -lx) >>> 31)) > 0x7ff00000 || (iy | ((ly | -ly) >>> 31)) > 0x7ff00000) return x + y;
  if (((hx - 0x3ff00000) | lx) === 0) return atan(y);
  let m = ((hy >> 31) & 1) | ((hx >> 30) & 2);
  if ((iy | ly) === 0) {
    switch (m) {
      case 0: case 1: return y;
      case 2: return pi + tiny;
      default: return -pi - tiny;
    }
  }
  if ((ix | lx) === 0) return hy < 0 ? -pi_o_2 - tiny : pi_o_2 + tiny;
  if (ix === 0x7ff00000) {
    if (iy === 0x7ff00000) {
      switch (m) {
        case 0: return pi_o_4 + tiny;
        case 1: return -pi_o_4 - tiny;
        case 2: return 3.0 * pi_o_4 + tiny;
        default: return -3.0 * pi_o_4 - tiny;
      }
    }
    switch (m) {
      case 0: return 0;
      case 1: return -0;
      case 2: return pi + tiny;
      default: return -pi - tiny;
    }
  }
  if (iy === 0x7ff00000) return hy < 0 ? -pi_o_2 - tiny : pi_o_2 + tiny;
  const k = (iy - ix) >> 20;
  if (k > 60) {
    z = pi_o_2 + 0.5 * pi_lo;
    m &= 1;
  } else if (hx < 0 && k < -60) {
    z = 0.0;
  } else {
    z = atan(Math.abs(y / x));
  }
  switch (m) {
    case 0: return z;
    case 1: return -z;
    case 2: return pi - (z - pi_lo);
    default: return (z - pi_lo) - pi;
  }
};
