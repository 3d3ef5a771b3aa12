// Box constraints as a transformation, after pycma's BoundTransform
// (cma/transformations.py, BoxConstraintsLinQuadTransformation): the search
// runs in unbounded coordinates (the genotype) and each coordinate is mapped
// into [lb, ub] before it is evaluated. The map is the identity inside
// [lb + al, ub − au], quadratic (and so C¹) across each bound, and periodic
// beyond, so that two different genotypes outside the box stay different
// phenotypes. Clipping would map them all onto the bound, and a search whose
// samples share one value there gets no ranking signal from them.

/**
 * Width of the quadratic part at a bound (pycma's margin_width2).
 * @param {number} bound
 */
const marginWidth = (bound) => Math.max(1, Math.abs(bound)) / 20;

/**
 * @typedef {object} BoundTransform
 * @property {(x: number, i: number) => number} transform  genotype coordinate i → [lb_i, ub_i]
 * @property {(y: number, i: number) => number} inverse    a value in [lb_i, ub_i] → the genotype inside the invertible domain
 */

/**
 * @param {ArrayLike<number>} lower  finite lower bounds
 * @param {ArrayLike<number>} upper  finite upper bounds, each above its lower bound
 * @returns {BoundTransform}
 */
export function createBoundTransform(lower, upper) {
  const n = lower.length;
  const lb = Float64Array.from(lower);
  const ub = Float64Array.from(upper);
  const al = new Float64Array(n);
  const au = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    if (!(Number.isFinite(lb[i]) && Number.isFinite(ub[i]) && lb[i] < ub[i])) {
      throw new RangeError(`bounds ${i}: expected finite lower < upper, found [${lb[i]}, ${ub[i]}]`);
    }
    al[i] = Math.min((ub[i] - lb[i]) / 2, marginWidth(lb[i]));
    au[i] = Math.min((ub[i] - lb[i]) / 2, marginWidth(ub[i]));
  }
  return {
    transform(x, i) {
      const l = lb[i], u = ub[i], a = al[i], b = au[i];
      let y = x;
      // Far away: shift by whole periods (the map repeats every r).
      if (y < l - 2 * a - (u - l) / 2 || y > u + 2 * b + (u - l) / 2) {
        const r = 2 * (u - l + a + b);
        const s = l - 2 * a - (u - l) / 2;
        y -= r * Math.floor((y - s) / r);
      }
      // Beyond the invertible domain [l − a, u + b]: mirror back into it.
      if (y > u + b) y -= 2 * (y - u - b);
      if (y < l - a) y += 2 * (l - a - y);
      if (y < l + a) return l + (y - (l - a)) ** 2 / 4 / a;
      if (y > u - b) return u - (y - (u + b)) ** 2 / 4 / b;
      return y;
    },
    inverse(y, i) {
      const l = lb[i], u = ub[i], a = al[i], b = au[i];
      if (!(y >= l && y <= u)) throw new RangeError(`inverse ${i}: expected a value in [${l}, ${u}], found ${y}`);
      if (y < l + a) return (l - a) + 2 * Math.sqrt(a * (y - l));
      if (y > u - b) return (u + b) - 2 * Math.sqrt(b * (u - y));
      return y;
    },
  };
}
