// Horner's rule over a coefficient table, for the fdlibm ports' polynomials.
// fdlibm writes each as a nested chain, c0 + t*(c1 + t*(c2 + … + t*cn)); these
// do the same multiplies and adds in the same order, so every step rounds to
// the same double and the ports stay bit-exact.
//
// One function per degree, unrolled, rather than one loop over c.length:
// V8 does not unroll the loop (sin and tan ran 10-15% slower with it), and
// nesting these in one another spends the inlining budget sin and cos need
// for their kernels (6% slower).

/** c[0] + t*(c[1] + t*c[2]). @param {number} t @param {Float64Array} c @returns {number} */
export const horner3 = (t, c) => c[0] + t * (c[1] + t * c[2]);
/** c[0] + t*(… + t*c[3]). @param {number} t @param {Float64Array} c @returns {number} */
export const horner4 = (t, c) => c[0] + t * (c[1] + t * (c[2] + t * c[3]));
/** c[0] + t*(… + t*c[4]). @param {number} t @param {Float64Array} c @returns {number} */
export const horner5 = (t, c) => c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])));
/** c[0] + t*(… + t*c[5]). @param {number} t @param {Float64Array} c @returns {number} */
export const horner6 = (t, c) => c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
