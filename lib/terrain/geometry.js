// Geometry of a terrain polyline (x0, y0, x1, y1, …, x never decreasing,
// the solid side below it): its height under a point, and whether a
// creature's shapes would start inside it. Pure functions, no engine.

/**
 * The height of the polyline at x (its first or last height beyond its
 * ends). At a vertical wall it is the height on the wall's right: a body
 * standing exactly there stands on what follows. Binary search: the probe
 * calls this every step.
 * @param {ArrayLike<number>} p
 * @param {number} x
 */
export function heightAt(p, x) {
  const n = p.length >> 1;
  if (x <= p[0]) return p[1];
  if (x >= p[2 * (n - 1)]) return p[2 * n - 1];
  // the last vertex i with x_i <= x; then x < x_{i+1}
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (p[2 * mid] <= x) lo = mid; else hi = mid - 1;
  }
  const x0 = p[2 * lo], y0 = p[2 * lo + 1], x1 = p[2 * lo + 2], y1 = p[2 * lo + 3];
  return y0 + (y1 - y0) * ((x - x0) / (x1 - x0));
}

/**
 * The lowest height of the polyline at x: where a vertical wall stands at
 * x, its foot. A point above this is not inside the solid.
 * @param {ArrayLike<number>} p
 * @param {number} x
 */
export function lowestAt(p, x) {
  let h = heightAt(p, x);
  for (let i = 2 * firstAtOrAfter(p, x); i < p.length && p[i] === x; i += 2) if (p[i + 1] < h) h = p[i + 1];
  return h;
}

/**
 * The first vertex whose x is at least x (the vertex count if none): the
 * polyline's x never decreases, so a binary search finds it, and a check
 * near a point reads only the vertices near it.
 * @param {ArrayLike<number>} p
 * @param {number} x
 */
function firstAtOrAfter(p, x) {
  let lo = 0;
  let hi = p.length >> 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (p[2 * mid] < x) lo = mid + 1; else hi = mid;
  }
  return lo;
}

/**
 * The highest point of the polyline over [x0, x1].
 * @param {ArrayLike<number>} p
 * @param {number} x0
 * @param {number} x1
 */
export function highestOver(p, x0, x1) {
  let h = Math.max(heightAt(p, x0), heightAt(p, x1));
  for (let i = 0; i < p.length; i += 2) if (p[i] >= x0 && p[i] <= x1 && p[i + 1] > h) h = p[i + 1];
  return h;
}

const EPS = 1e-6;

/**
 * Whether a point lies strictly inside a convex polygon (corners in order).
 * @param {number[][]} poly
 * @param {number} x
 * @param {number} y
 */
function insideConvex(poly, x, y) {
  let sign = 0;
  for (let i = 0; i < poly.length; i++) {
    const [ax, ay] = poly[i];
    const [bx, by] = poly[(i + 1) % poly.length];
    const c = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
    if (Math.abs(c) <= EPS * Math.hypot(bx - ax, by - ay)) return false;
    const s = Math.sign(c);
    if (sign === 0) sign = s; else if (s !== sign) return false;
  }
  return true;
}

/** The distance from (px, py) to the segment from (ax, ay) to (bx, by). @param {number} px @param {number} py @param {number} ax @param {number} ay @param {number} bx @param {number} by */
function segmentDistance(px, py, ax, ay, bx, by) {
  const dx = bx - ax, dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/**
 * Where a box (its corners) overlaps the solid below the polyline, or null:
 * a corner below the ground, or a vertex of the ground inside the box (a
 * spike or a step's edge poking into it between its corners).
 * @param {ArrayLike<number>} p
 * @param {number[][]} corners
 * @returns {{ x: number, y: number, ground: number } | null}
 */
export function boxOverlap(p, corners) {
  for (const [x, y] of corners) {
    const ground = lowestAt(p, x);
    if (y < ground - EPS) return { x, y, ground };
  }
  // only vertices within the box's x range can be inside it
  const xs = corners.map((c) => c[0]);
  const right = Math.max(...xs);
  for (let i = 2 * firstAtOrAfter(p, Math.min(...xs)); i < p.length && p[i] <= right; i += 2) {
    if (insideConvex(corners, p[i], p[i + 1])) return { x: p[i], y: p[i + 1], ground: p[i + 1] };
  }
  return null;
}

/**
 * Whether a circle overlaps or touches the solid below the polyline: its
 * centre below it, or a segment closer than its radius.
 * @param {ArrayLike<number>} p
 * @param {number} x
 * @param {number} y
 * @param {number} r
 */
export function circleOverlaps(p, x, y, r) {
  if (y < lowestAt(p, x)) return true;
  const n = p.length >> 1;
  // only segments reaching into [x - r, x + r] can come within r of the centre
  for (let i = Math.max(0, firstAtOrAfter(p, x - r) - 1); i + 1 < n && p[2 * i] <= x + r; i++) {
    if (segmentDistance(x, y, p[2 * i], p[2 * i + 1], p[2 * i + 2], p[2 * i + 3]) <= r) return true;
  }
  return false;
}
