// The creature's own length and time scales, so that closed-loop genes and
// inputs mean the same on a 20 cm mudfish and a 1.8 m human: no setting is
// tuned per preset.

/**
 * The creature's size: the larger side of the box around its drawn pose
 * (bones and head), m.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 */
export function creatureSize(model) {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const b of model.bones) {
    for (const [x, y] of [b.from, b.to]) {
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
  }
  const h = model.head;
  x0 = Math.min(x0, h.x - h.radius); x1 = Math.max(x1, h.x + h.radius);
  y0 = Math.min(y0, h.y - h.radius); y1 = Math.max(y1, h.y + h.radius);
  return Math.max(x1 - x0, y1 - y0);
}

/** Gravity's magnitude in the creature's world, m/s² (10 in a world without gravity, so times stay finite). */
export function gravityOf(model) {
  const g = Math.hypot(model.world.gravity[0], model.world.gravity[1]);
  return g > 0 ? g : 10;
}

/**
 * The creature's natural time, √(size / g), s: a pendulum of its size swings
 * with a period of 2π of these.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 */
export function naturalTime(model) {
  return Math.sqrt(creatureSize(model) / gravityOf(model));
}
