// A polyline built left to right, for the generators: the ground is a
// height over x, so x never decreases; equal x is a vertical wall (a step,
// a pit's side). Points closer than MIN_SEGMENT are dropped, because a
// physics engine cannot make a segment out of two points that coincide.

/** m: the shortest segment kept (Box2D's linear slop is 5 mm). */
export const MIN_SEGMENT = 0.005;

/**
 * @typedef {object} Path  a polyline under construction; each method returns the path, to chain
 * @property {number} x  the last point's
 * @property {number} y
 * @property {(nx: number, ny: number) => Path} lineTo
 * @property {(length: number) => Path} flat
 * @property {(dy: number) => Path} wall
 * @property {() => number[]} points
 */

/**
 * @param {number} x
 * @param {number} y
 * @param {{ maxPoints?: number, tooMany?: () => never }} [limit]  a generator asks for at most
 *   this many points (every call counts, kept or not, so that features too small to
 *   advance cannot loop for ever); `tooMany` throws when it asks for more
 * @returns {Path}
 */
export function createPath(x, y, { maxPoints = Infinity, tooMany = () => { throw new RangeError(`a terrain path of more than ${maxPoints} points`); } } = {}) {
  const pts = [x, y];
  let asked = 1;
  const path = {
    get x() { return pts[pts.length - 2]; },
    get y() { return pts[pts.length - 1]; },
    /** Adds a point (x >= the last one's). @param {number} nx @param {number} ny @returns {Path} */
    lineTo(nx, ny) {
      if (++asked > maxPoints) tooMany();
      const lx = pts[pts.length - 2];
      const ly = pts[pts.length - 1];
      if (nx < lx) throw new RangeError(`a terrain path runs left to right: x ${nx} after ${lx}`);
      if (Math.hypot(nx - lx, ny - ly) < MIN_SEGMENT) return path;
      pts.push(nx, ny);
      return path;
    },
    /** A level stretch of `length` m. @param {number} length @returns {Path} */
    flat(length) { return path.lineTo(path.x + length, path.y); },
    /** A vertical wall up (dy > 0) or down. @param {number} dy @returns {Path} */
    wall(dy) { return path.lineTo(path.x, path.y + dy); },
    /** @returns {number[]} x0, y0, x1, y1, … */
    points: () => pts.slice(),
  };
  return path;
}
