// What a world costs the physics to build, estimated before it is built. Both
// engines (Box2D 2.4 and planck) keep every shape's box in a broad phase,
// fattened by BOX_MARGIN on each side, and on a world's first step pair every
// two boxes that overlap: a terrain of N walls stacked at one x has N²/2 such
// pairs, which took box2d 3 s at 9,001 points and trapped it (its pair buffer
// out of memory, its heap left corrupt) at 20,000. Counting the pairs whose
// fattened boxes overlap in x alone (an upper bound of those that overlap in
// both) is a sweep over the boxes' left and right edges, each list sorted,
// which the ground's polyline gives already sorted: linear in its points.

/** m: how far both engines fatten a shape's box (Box2D's b2_aabbExtension, planck's aabbExtension). */
export const BOX_MARGIN = 0.1;

/**
 * @typedef {object} Boxes  intervals in x: their left edges sorted, and their right edges sorted
 * @property {Float64Array} lefts
 * @property {Float64Array} rights
 */

/**
 * The fattened x-intervals of a polyline's segments (x0, y0, x1, y1, …, x
 * never decreasing): sorted as they come.
 * @param {ArrayLike<number>} p
 * @returns {Boxes}
 */
export function segmentBoxes(p) {
  const n = Math.max(0, (p.length >> 1) - 1);
  const lefts = new Float64Array(n);
  const rights = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    lefts[i] = p[2 * i] - BOX_MARGIN;
    rights[i] = p[2 * i + 2] + BOX_MARGIN;
  }
  return { lefts, rights };
}

/**
 * The fattened x-intervals of any boxes, as [left, right] pairs (a creature's
 * bodies): sorted here.
 * @param {[number, number][]} extents
 * @returns {Boxes}
 */
export function extentBoxes(extents) {
  const lefts = Float64Array.from(extents, (e) => e[0] - BOX_MARGIN).sort();
  const rights = Float64Array.from(extents, (e) => e[1] + BOX_MARGIN).sort();
  return { lefts, rights };
}

/** Two sorted lists as one, in linear time. @param {Float64Array} a @param {Float64Array} b */
function merged(a, b) {
  if (!a.length) return b;
  if (!b.length) return a;
  const out = new Float64Array(a.length + b.length);
  let i = 0;
  let j = 0;
  for (let k = 0; k < out.length; k++) out[k] = j >= b.length || (i < a.length && a[i] <= b[j]) ? a[i++] : b[j++];
  return out;
}

/** Whether a list is sorted (the obstacles of a generator are left to right; a check costs one pass). @param {Float64Array} a */
const isSorted = (a) => {
  for (let i = 1; i < a.length; i++) if (a[i] < a[i - 1]) return false;
  return true;
};

/**
 * Several sets of boxes as one.
 * @param {Boxes[]} sets
 * @returns {Boxes}
 */
export function allBoxes(sets) {
  /** @type {Float64Array} */
  let lefts = new Float64Array(0);
  /** @type {Float64Array} */
  let rights = new Float64Array(0);
  for (const s of sets) {
    lefts = merged(lefts, isSorted(s.lefts) ? s.lefts : Float64Array.from(s.lefts).sort());
    rights = merged(rights, isSorted(s.rights) ? s.rights : Float64Array.from(s.rights).sort());
  }
  return { lefts, rights };
}

/**
 * How many pairs of the boxes overlap in x, and where most of them overlap
 * at once. A pair is counted at the later left edge of the two: the boxes
 * before it (in left-edge order) that have not ended by then overlap it, and
 * those that have ended are counted by a second pointer over the right edges.
 * @param {Boxes} boxes
 * @returns {{ boxes: number, pairs: number, deepest: number, at: number }}  deepest: the most boxes over one x, at x = `at`
 */
export function overlaps({ lefts, rights }) {
  let pairs = 0;
  let deepest = 0;
  let at = 0;
  let ended = 0;
  for (let k = 0; k < lefts.length; k++) {
    const x = lefts[k];
    while (ended < rights.length && rights[ended] < x) ended += 1;
    const open = k - ended;
    pairs += open;
    if (open + 1 > deepest) { deepest = open + 1; at = x + BOX_MARGIN; }
  }
  return { boxes: lefts.length, pairs, deepest, at };
}
