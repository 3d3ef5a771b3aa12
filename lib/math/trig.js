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
import { high, low, words, withLow, scalbn } from './bits.js';
import { horner5, horner6 } from './poly.js';

// 2/pi in 24-bit chunks, for reducing arguments beyond 2^19 * pi/2.
const two_over_pi = new Int32Array([
  0xA2F983, 0x6E4E44, 0x1529FC, 0x2757D1, 0xF534DD, 0xC0DB62, 0x95993C,
  0x439041, 0xFE5163, 0xABDEBB, 0xC561B7, 0x246E3A, 0x424DD2, 0xE00649,
  0x2EEA09, 0xD1921C, 0xFE1DEB, 0x1CB129, 0xA73EE8, 0x8235F5, 0x2EBB44,
  0x84E99C, 0x7026B4, 0x5F7E41, 0x3991D6, 0x398353, 0x39F49C, 0x845F8B,
  0xBDF928, 0x3B1FF8, 0x97FFDE, 0x05980F, 0xEF2F11, 0x8B5A0A, 0x6D1F6D,
  0x367ECF, 0x27CB09, 0xB74F46, 0x3F669E, 0x5FEA2D, 0x7527BA, 0xC7EBE5,
  0xF17B3D, 0x0739F7, 0x8A5292, 0xEA6BFB, 0x5FB11F, 0x8D5D08, 0x560330,
  0x46FC7B, 0x6BABF0, 0xCFBC20, 0x9AF436, 0x1DA9E3, 0x91615E, 0xE61B08,
  0x659985, 0x5F14A0, 0x68408D, 0xFFD880, 0x4D7327, 0x310606, 0x1556CA,
  0x73A8C9, 0x60E27B, 0xC08C6B,
]);

const npio2_hw = new Int32Array([
  0x3FF921FB, 0x400921FB, 0x4012D97C, 0x401921FB, 0x401F6A7A, 0x4022D97C,
  0x4025FDBB, 0x402921FB, 0x402C463A, 0x402F6A7A, 0x4031475C, 0x4032D97C,
  0x40346B9C, 0x4035FDBB, 0x40378FDB, 0x403921FB, 0x403AB41B, 0x403C463A,
  0x403DD85A, 0x403F6A7A, 0x40407E4C, 0x4041475C, 0x4042106C, 0x4042D97C,
  0x4043A28C, 0x40446B9C, 0x404534AC, 0x4045FDBB, 0x4046C6CB, 0x40478FDB,
  0x404858EB, 0x404921FB,
]);

const two24 = 1.67772160000000000000e+07;
const twon24 = 5.96046447753906250000e-08;
const invpio2 = 6.36619772367581382433e-01;
const pio2_1 = 1.57079632673412561417e+00;
const pio2_1t = 6.07710050650619224932e-11;
const pio2_2 = 6.07710050630396597660e-11;
const pio2_2t = 2.02226624879595063154e-21;
const pio2_3 = 2.02226624871116645580e-21;
const pio2_3t = 8.47842766036889956997e-32;
// The medium reduction's 2nd and 3rd rounds: [pio2_k, pio2_kt, how many bits
// the round before may cancel before this one is needed].
const REFINE = Object.freeze([Object.freeze([pio2_2, pio2_2t, 16]), Object.freeze([pio2_3, pio2_3t, 49])]);

const PIo2 = new Float64Array([
  1.57079625129699707031e+00, 7.54978941586159635335e-08,
  5.39030252995776476554e-15, 3.28200341580791294123e-22,
  1.27065575308067607349e-29, 1.22933308981111328932e-36,
  2.73370053816464559624e-44, 2.16741683877804819444e-51,
]);

// The reduction's outputs (y0 + y1 = x - n*pi/2) and the large-argument
// path's work arrays, allocated once.
const y = new Float64Array(2);
const tx = new Float64Array(3);
const iq = new Int32Array(20);
const f = new Float64Array(20);
const fq = new Float64Array(20);
const q = new Float64Array(20);

// __kernel_rem_pio2 as V8 calls it: prec 2, so jk = init_jk[2] = 4 terms.
/** @param {Float64Array} x @param {number} e0 @param {number} nx @returns {number} */
const kernelRemPio2 = (x, e0, nx) => {
  const jk = 4;
  const jp = jk;
  const jx = nx - 1;
  let jv = ((e0 - 3) / 24) | 0;
  if (jv < 0) jv = 0;
  let q0 = e0 - 24 * (jv + 1);
  let i, j, k, fw, z, n, ih, carry;
  j = jv - jx;
  const m = jx + jk;
  for (i = 0; i <= m; i++, j++) f[i] = j < 0 ? 0 : two_over_pi[j];
  for (i = 0; i <= jk; i++) {
    for (j = 0, fw = 0.0; j <= jx; j++) fw += x[j] * f[jx + i - j];
    q[i] = fw;
  }
  let jz = jk;
  for (;;) {
    for (i = 0, j = jz, z = q[jz]; j > 0; i++, j--) {
      fw = (twon24 * z) | 0;
      iq[i] = (z - two24 * fw) | 0;
      z = q[j - 1] + fw;
    }
    z = scalbn(z, q0);
    z -= 8.0 * Math.floor(z * 0.125);
    n = z | 0;
    z -= n;
    ih = 0;
    if (q0 > 0) {
      i = iq[jz - 1] >> (24 - q0);
      n += i;
      iq[jz - 1] -= i << (24 - q0);
      ih = iq[jz - 1] >> (23 - q0);
    } else if (q0 === 0) {
      ih = iq[jz - 1] >> 23;
    } else if (z >= 0.5) {
      ih = 2;
    }
    if (ih > 0) {
      n += 1;
      carry = 0;
      for (i = 0; i < jz; i++) {
        j = iq[i];
        if (carry === 0) {
          if (j !== 0) { carry = 1; iq[i] = 0x1000000 - j; }
        } else {
          iq[i] = 0xffffff - j;
        }
      }
      if (q0 > 0) {
        if (q0 === 1) iq[jz - 1] &= 0x7fffff;
        else if (q0 === 2) iq[jz - 1] &= 0x3fffff;
      }
      if (ih === 2) {
        z = 1 - z;
        if (carry !== 0) z -= scalbn(1, q0);
      }
    }
    if (z === 0) {
      j = 0;
      for (i = jz - 1; i >= jk; i--) j |= iq[i];
      if (j === 0) {
        for (k = 1; jk >= k && iq[jk - k] === 0; k++);
        for (i = jz + 1; i <= jz + k; i++) {
          f[jx + i] = two_over_pi[jv + i];
          for (j = 0, fw = 0.0; j <= jx; j++) fw += x[j] * f[jx + i - j];
          q[i] = fw;
        }
        jz += k;
        continue;
      }
    }
    break;
  }
  if (z === 0.0) {
    jz -= 1;
    q0 -= 24;
    while (iq[jz] === 0) { jz--; q0 -= 24; }
  } else {
    z = scalbn(z, -q0);
    if (z >= two24) {
      fw = (twon24 * z) | 0;
      iq[jz] = (z - two24 * fw) | 0;
      jz += 1;
      q0 += 24;
      iq[jz] = fw;
    } else {
      iq[jz] = z | 0;
    }
  }
  fw = scalbn(1, q0);
  for (i = jz; i >= 0; i--) { q[i] = fw * iq[i]; fw *= twon24; }
  for (i = jz; i >= 0; i--) {
    for (fw = 0.0, k = 0; k <= jp && k <= jz - i; k++) fw += PIo2[k] * q[i + k];
    fq[jz - i] = fw;
  }
  fw = 0.0;
  for (i = jz; i >= 0; i--) fw += fq[i];
  y[0] = ih === 0 ? fw : -fw;
  fw = fq[0] - fw;
  for (i = 1; i <= jz; i++) fw += fq[i];
  y[1] = ih === 0 ? fw : -fw;
  return n & 7;
};

// __ieee754_rem_pio2: n with y[0] + y[1] = x - n*pi/2.
/** @param {number} x @returns {number} */
const remPio2 = (x) => {
  const hx = high(x);
  const ix = hx & 0x7fffffff;
  let z, w, t, r, fn, n, i, j;
  if (ix <= 0x3fe921fb) { y[0] = x; y[1] = 0; return 0; }
  if (ix < 0x4002d97c) {
    if (hx > 0) {
      z = x - pio2_1;
      if (ix !== 0x3ff921fb) { y[0] = z - pio2_1t; y[1] = (z - y[0]) - pio2_1t; } else { z -= pio2_2; y[0] = z - pio2_2t; y[1] = (z - y[0]) - pio2_2t; }
      return 1;
    }
    z = x + pio2_1;
    if (ix !== 0x3ff921fb) { y[0] = z + pio2_1t; y[1] = (z - y[0]) + pio2_1t; } else { z += pio2_2; y[0] = z + pio2_2t; y[1] = (z - y[0]) + pio2_2t; }
    return -1;
  }
  if (ix <= 0x413921fb) {
    t = Math.abs(x);
    n = (t * invpio2 + 0.5) | 0;
    fn = n;
    r = t - fn * pio2_1;
    w = fn * pio2_1t;
    if (n < 32 && ix !== npio2_hw[n - 1]) {
      y[0] = r - w;
    } else {
      j = ix >> 20;
      y[0] = r - w;
      i = j - ((high(y[0]) >> 20) & 0x7ff);
      // fdlibm's 2nd and 3rd iterations: each is taken only when the one
      // before cancelled so many bits that y[0] is short of precision.
      for (const [hi, lo, bits] of REFINE) {
        if (i <= bits) break;
        t = r;
        w = fn * hi;
        r = t - w;
        w = fn * lo - ((t - r) - w);
        y[0] = r - w;
        i = j - ((high(y[0]) >> 20) & 0x7ff);
      }
    }
    y[1] = (r - y[0]) - w;
    if (hx < 0) { y[0] = -y[0]; y[1] = -y[1]; return -n; }
    return n;
  }
  if (ix >= 0x7ff00000) { y[0] = y[1] = x - x; return 0; }
  // z = scalbn(|x|, ilogb(x) - 23), split into three 24-bit pieces.
  const e0 = (ix >> 20) - 1046;
  z = words(ix - (e0 << 20), low(x));
  for (i = 0; i < 2; i++) { tx[i] = z | 0; z = (z - tx[i]) * two24; }
  tx[2] = z;
  let nx = 3;
  while (tx[nx - 1] === 0) nx--;
  n = kernelRemPio2(tx, e0, nx);
  if (hx < 0) { y[0] = -y[0]; y[1] = -y[1]; return -n; }
  return n;
};

// __kernel_cos (k_cos.c): its C1 … C6.
const C = new Float64Array([
  4.16666666666666019037e-02, -1.38888888888741095749e-03,
  2.48015872894767294178e-05, -2.75573143513906633035e-07,
  2.08757232129817482790e-09, -1.13596475577881948265e-11,
]);

/** @param {number} x @param {number} yy @returns {number} */
const kernelCos = (x, yy) => {
  const ix = high(x) & 0x7fffffff;
  if (ix < 0x3e400000) {
    if ((x | 0) === 0) return 1;
  }
  const z = x * x;
  const r = z * horner6(z, C);
  if (ix < 0x3fd33333) return 1 - (0.5 * z - (z * r - x * yy));
  const qx = ix > 0x3fe90000 ? 0.28125 : words(ix - 0x00200000, 0);
  const iz = 0.5 * z - qx;
  const a = 1 - qx;
  return a - (iz - (z * r - x * yy));
};

// __kernel_sin (k_sin.c): its S1, and S2 … S6 as one polynomial.
const S1 = -1.66666666666666324348e-01;
const S = new Float64Array([
  8.33333333332248946124e-03, -1.98412698298579493134e-04, 2.75573137070700676789e-06,
  -2.50507602534068634195e-08, 1.58969099521155010221e-10,
]);

/** @param {number} x @param {number} yy @param {number} iy @returns {number} */
const kernelSin = (x, yy, iy) => {
  const ix = high(x) & 0x7fffffff;
  if (ix < 0x3e400000) {
    if ((x | 0) === 0) return x;
  }
  const z = x * x;
  const v = z * x;
  const r = horner5(z, S);
  if (iy === 0) return x + v * (S1 + z * r);
  return x - ((z * (0.5 * yy - v * r) - yy) - v * S1);
};

// __kernel_tan (k_tan.c): pi/4 in two parts, for folding |x| > 0.6744 onto
// pi/4 - |x|; then its T[0], and T[1], T[3] … T[11] and T[2], T[4] … T[12],
// the two polynomials in x^4 it splits the rest of the series into.
const pio4 = 7.85398163397448278999e-01;
const pio4lo = 3.06161699786838301793e-17;
const T0 = 3.33333333333334091986e-01;
const T_ODD = new Float64Array([
  1.33333333333201242699e-01, 2.18694882948595424599e-02, 3.59207910759131235356e-03,
  5.88041240820264096874e-04, 7.81794442939557092300e-05, -1.85586374855275456654e-05,
]);
const T_EVEN = new Float64Array([
  5.39682539762260521377e-02, 8.86323982359930005737e-03, 1.45620945432529025516e-03,
  2.46463134818469906812e-04, 7.14072491382608190305e-05, 2.59073051863633712884e-05,
]);

// -1/(x + tail) to more than a double's precision, as __kernel_tan computes
// -1/tan near odd multiples of pi/2: w and -1/w are cut to their high words,
// whose products are exact, and the low parts corrected for.
/** @param {number} x @param {number} tail @returns {number} */
const minusReciprocal = (x, tail) => {
  const w = x + tail;
  const z = withLow(w, 0);
  const v = tail - (z - x);
  const a = -1 / w;
  const t = withLow(a, 0);
  const s = 1 + t * z;
  return t + a * (s + t * v);
};

/** @param {number} x @param {number} yy @param {number} iy @returns {number} */
const kernelTan = (x, yy, iy) => {
  let z, r, v, w, s;
  const hx = high(x);
  const ix = hx & 0x7fffffff;
  if (ix < 0x3e300000) {
    if ((x | 0) === 0) {
      if (((ix | low(x)) | (iy + 1)) === 0) return 1 / Math.abs(x);
      if (iy === 1) return x;
      return minusReciprocal(x, yy);
    }
  }
  if (ix >= 0x3fe59428) {
    if (hx < 0) { x = -x; yy = -yy; }
    z = pio4 - x;
    w = pio4lo - yy;
    x = z + w;
    yy = 0.0;
  }
  z = x * x;
  w = z * z;
  r = horner6(w, T_ODD);
  v = z * horner6(w, T_EVEN);
  s = z * x;
  r = yy + z * (s * (r + v) + yy);
  r += T0 * s;
  w = x + r;
  if (ix >= 0x3fe59428) {
    v = iy;
    return (1 - ((hx >> 30) & 2)) * (v - 2.0 * (x - (w * w / (w + v) - r)));
  }
  if (iy === 1) return w;
  return minusReciprocal(x, r);
};

/** The sine, as Node 20's Math.sin. @param {number} x @returns {number} */
export const sin = (x) => {
  const ix = high(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return kernelSin(x, 0, 0);
  if (ix >= 0x7ff00000) return x - x;
  const n = remPio2(x);
  switch (n & 3) {
    case 0: return kernelSin(y[0], y[1], 1);
    case 1: return kernelCos(y[0], y[1]);
    case 2: return -kernelSin(y[0], y[1], 1);
    default: return -kernelCos(y[0], y[1]);
  }
};

/** The cosine, as Node 20's Math.cos. @param {number} x @returns {number} */
export const cos = (x) => {
  const ix = high(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return kernelCos(x, 0);
  if (ix >= 0x7ff00000) return x - x;
  const n = remPio2(x);
  switch (n & 3) {
    case 0: return kernelCos(y[0], y[1]);
    case 1: return -kernelSin(y[0], y[1], 1);
    case 2: return -kernelCos(y[0], y[1]);
    default: return kernelSin(y[0], y[1], 1);
  }
};

/** The tangent, as Node 20's Math.tan. @param {number} x @returns {number} */
export const tan = (x) => {
  const ix = high(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return kernelTan(x, 0, 1);
  if (ix >= 0x7ff00000) return x - x;
  const n = remPio2(x);
  return kernelTan(y[0], y[1], 1 - ((n & 1) << 1));
};
