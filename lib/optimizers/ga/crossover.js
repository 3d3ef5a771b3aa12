/**
 * Two-point crossover on the flat gene array. Cut points a <= b are drawn in
 * [0, n]; child one takes parent one's genes outside [a, b) and parent two's
 * inside, child two the reverse. Every gene keeps its position, so a gene of
 * joint 3 is never moved to joint 4.
 * @param {ArrayLike<number>} p1
 * @param {ArrayLike<number>} p2
 * @param {import('../../support/random.js').Random} random
 * @returns {[number[], number[]]}
 */
export function twoPointCrossover(p1, p2, random) {
  const n = p1.length;
  if (p2.length !== n) throw new RangeError(`crossover parents differ in length (${n} and ${p2.length})`);
  let a = random.int(n + 1);
  let b = random.int(n + 1);
  if (a > b) [a, b] = [b, a];
  const c1 = new Array(n);
  const c2 = new Array(n);
  for (let i = 0; i < n; i++) {
    const inside = i >= a && i < b;
    c1[i] = inside ? p2[i] : p1[i];
    c2[i] = inside ? p1[i] : p2[i];
  }
  return [c1, c2];
}
