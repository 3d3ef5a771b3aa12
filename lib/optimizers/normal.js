// Normal deviates and quantiles from an explicit random source. Box–Muller
// rather than a rejection method: it takes exactly two uniforms per pair, so
// the number of draws (and so every later draw) depends only on how many
// deviates were asked for, never on their values.

import { cos, log, sin } from '../math/index.js';

/**
 * Fills `out` with standard normal deviates.
 * @param {import('../support/random.js').Random} random
 * @param {number[] | Float64Array} out
 */
export function fillNormal(random, out) {
  for (let i = 0; i < out.length; i += 2) {
    // 1 − u is in (0, 1], so the logarithm is finite.
    const r = Math.sqrt(-2 * log(1 - random.next()));
    const t = 2 * Math.PI * random.next();
    out[i] = r * cos(t);
    if (i + 1 < out.length) out[i + 1] = r * sin(t);
  }
  return out;
}

/**
 * The standard normal quantile function (inverse CDF), by Acklam's rational
 * approximation (relative error below 1.2e-9), which is ample for the
 * step-size floors it sets.
 * @param {number} p  in (0, 1)
 * @returns {number}
 */
export function normalQuantile(p) {
  if (!(p > 0 && p < 1)) throw new RangeError(`expected a probability in (0, 1), found ${p}`);
  const a = [-39.69683028665376, 220.9460984245205, -275.9285104469687, 138.3577518672690, -30.66479806614716, 2.506628277459239];
  const b = [-54.47609879822406, 161.5858368580409, -155.6989798598866, 66.80131188771972, -13.28068155288572];
  const c = [-0.007784894002430293, -0.3223964580411365, -2.400758277161838, -2.549732539343734, 4.374664141464968, 2.938163982698783];
  const d = [0.007784695709041462, 0.3224671290700398, 2.445134137142996, 3.754408661907416];
  const low = 0.02425;
  if (p < low) {
    const q = Math.sqrt(-2 * log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - low) return -normalQuantile(1 - p);
  const q = p - 0.5;
  const r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q / (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}
