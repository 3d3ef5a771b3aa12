// A small, fast, seedable random source with a serialisable state.
// sfc32 (Chris Doty-Humphrey's Small Fast Counting generator, from PractRand)
// passes PractRand and BigCrush; its state is four 32-bit words, which
// checkpoints can save and restore exactly. Seeds are expanded with a
// splitmix-style Weyl sequence finished by MurmurHash3's fmix32 (splitmix32)
// so that nearby seeds give unrelated streams. Nothing in the core calls
// Math.random: every operator takes one of these.

/**
 * @typedef {object} Random
 * @property {() => number} next      uniform in [0, 1), 32 bits of randomness
 * @property {(lo: number, hi: number) => number} uniform  uniform in [lo, hi)
 * @property {(n: number) => number} int  uniform integer in [0, n)
 * @property {() => number[]} getState  four uint32 words
 */

/** @param {number} seed @returns {() => number} */
function splitmix32(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x9e3779b9) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
    return (z ^ (z >>> 16)) >>> 0;
  };
}

/** The largest seed: every seed a run, a terrain or a random source takes is an integer in [0, SEED_MAX]. */
export const SEED_MAX = 0xffffffff;

/** @param {unknown} v */
export const isSeed = (v) => Number.isInteger(v) && /** @type {number} */ (v) >= 0 && /** @type {number} */ (v) <= SEED_MAX;

/**
 * @param {number} seed  an integer in [0, 2^32)
 * @returns {Random}
 */
export function createRandom(seed) {
  if (!isSeed(seed)) {
    throw new RangeError(`seed must be an integer in [0, 4294967295], got ${seed}`);
  }
  const sm = splitmix32(seed);
  const r = fromState([sm(), sm(), sm(), sm()]);
  // Discard the first outputs, as sfc32's authors recommend, to mix the state.
  for (let i = 0; i < 12; i++) r.next();
  return r;
}

/**
 * Rebuilds a random source from a saved state.
 * @param {number[]} state  four uint32 words from getState()
 * @returns {Random}
 */
export function fromState(state) {
  if (!Array.isArray(state) || state.length !== 4 || !state.every(isSeed)) {
    throw new RangeError('random state must be four unsigned 32-bit integers');
  }
  let [a, b, c, d] = state;
  const next32 = () => {
    const t = (((a + b) | 0) + d) | 0;
    d = (d + 1) | 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) | 0;
    c = (c << 21) | (c >>> 11);
    c = (c + t) | 0;
    return t >>> 0;
  };
  const next = () => next32() / 4294967296;
  return {
    next,
    uniform: (lo, hi) => lo + (hi - lo) * next(),
    int: (n) => Math.floor(next() * n),
    getState: () => [a >>> 0, b >>> 0, c >>> 0, d >>> 0],
  };
}
