/**
 * Roulette-wheel weights from raw fitness. The report normalises fitness over
 * the population; ours is often negative (a head that hits the ground scores
 * about -5,000), so weights are shifted: w = f - min + floor, where the floor
 * is 1% of the population's spread. The worst individual thus keeps a small
 * chance (the report's "rarely reproducing", not never), and the weights stay
 * proportional to how much better than the worst each one is. When every
 * fitness is equal the wheel is uniform.
 * @param {ArrayLike<number>} fitness
 * @returns {number[]} weights summing to 1
 */
export function rouletteWeights(fitness) {
  const n = fitness.length;
  if (n === 0) throw new RangeError('roulette needs at least one individual');
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < n; i++) {
    const f = fitness[i];
    if (!Number.isFinite(f)) throw new RangeError(`roulette fitness[${i}] is not finite (${f})`);
    if (f < min) min = f;
    if (f > max) max = f;
  }
  const spread = max - min;
  if (spread === 0) return new Array(n).fill(1 / n);
  const floor = spread * 0.01;
  const w = new Array(n);
  let sum = 0;
  for (let i = 0; i < n; i++) { w[i] = fitness[i] - min + floor; sum += w[i]; }
  for (let i = 0; i < n; i++) w[i] /= sum;
  return w;
}

/**
 * Picks one index with probability proportional to its weight.
 * @param {ArrayLike<number>} weights  non-negative, summing to 1
 * @param {import('../../support/random.js').Random} random
 * @returns {number}
 */
export function spin(weights, random) {
  const r = random.next();
  let acc = 0;
  for (let i = 0; i < weights.length; i++) {
    acc += weights[i];
    if (r < acc) return i;
  }
  // Rounding can leave the sum a hair below 1; the last slot takes the rest.
  return weights.length - 1;
}

/**
 * Roulette selection of `count` indices (with replacement).
 * @param {ArrayLike<number>} fitness
 * @param {number} count
 * @param {import('../../support/random.js').Random} random
 * @returns {number[]}
 */
export function rouletteSelect(fitness, count, random) {
  const w = rouletteWeights(fitness);
  const picks = new Array(count);
  for (let i = 0; i < count; i++) picks[i] = spin(w, random);
  return picks;
}
