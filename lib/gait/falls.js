// What a fall is, in one place: the locomotion profile ends an evaluation
// at the first one, and the walk verdict (lib/gait/walk.js) times a replay until
// it. A creature has fallen when
//   - its head touches the ground,
//   - its head is below FALL_HEAD of its starting height (above the ground
//     under it), or
//   - its torso has turned more than FALL_TILT from its starting angle.
// A creature whose head starts within one head radius of the ground (a
// snake, a chain: its head rides on the ground as it moves) cannot fall by
// its head, so for it only the torso counts.

/** Below this share of its starting height, the head has fallen. */
export const FALL_HEAD = 0.5;
/** rad: past this rotation from its start, the torso has fallen (60°). */
export const FALL_TILT = Math.PI / 3;

/**
 * Whether a creature's head rides on the ground: its starting clearance
 * (centre height minus radius) is at most one radius. The height is the
 * engine's, in single precision (a head drawn at 0.1 m starts at
 * 0.10000000149 m), so the bar allows for that rounding.
 * @param {number} headY0  the head centre's starting height above the ground, m
 * @param {number} radius  m
 */
export const headRidesLow = (headY0, radius) => headY0 - radius <= radius * (1 + 1e-6);

/**
 * @param {{ headY: number, headY0: number, headTouched: boolean, tilt: number }} m  the probe's measurements
 * @param {boolean} low  headRidesLow for this creature
 */
export function hasFallen(m, low) {
  if (Math.abs(m.tilt) > FALL_TILT) return true;
  if (low) return false;
  return m.headTouched || m.headY < FALL_HEAD * m.headY0;
}
