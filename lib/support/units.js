// Quantities as a reader sees them: a few significant digits and the unit,
// the same in every command's text ("0.49 kg", not 0.49252912497102563 or
// 0.4925). Files keep the full numbers; only what is printed is rounded.

/**
 * `x` to two significant digits below 1, then to the hundredth, the tenth
 * and the unit as it grows, with its unit.
 * @param {number} x
 * @param {string} unit
 */
export function formatQuantity(x, unit) {
  if (!Number.isFinite(x)) return `— ${unit}`;
  const a = Math.abs(x);
  const digits = a === 0 ? '0' : a < 1 ? x.toPrecision(2) : x.toFixed(a < 10 ? 2 : a < 100 ? 1 : 0);
  return `${digits} ${unit}`;
}

/** A mass, kg. @param {number} kg */
export const formatMass = (kg) => formatQuantity(kg, 'kg');

/** A length, m. @param {number} m */
export const formatLength = (m) => formatQuantity(m, 'm');
