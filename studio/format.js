// @ts-check
// The page's numbers, one way each wherever they are shown: points with one
// decimal and thousands separated, metres with two decimals, masses to two
// significant digits (the CLI's rule), and a duration in words.

/** Fitness points: 60,222.1 */
export const points = (/** @type {number | null | undefined} */ v) => (typeof v === 'number' && Number.isFinite(v) ? v.toLocaleString('en-US', { minimumFractionDigits: 1, maximumFractionDigits: 1 }) : '–');

/** Metres: 6.20 m */
// a walk of -0.004 m is 0.00 m, not "-0.00 m"
export const metres = (/** @type {number | null | undefined} */ v) => `${((typeof v === 'number' && Number.isFinite(v) ? Math.round(v * 100) / 100 : 0) || 0).toFixed(2)} m`;

/** A count: 6,000 */
export const count = (/** @type {number} */ n) => Math.round(n).toLocaleString('en-US');

/**
 * A mass to two significant digits: 52 kg, 0.52 kg, and below 0.1 kg in
 * grams (45 g), so that no human weighs "0.5 kg" and no finger "0.0 kg".
 * @param {number} kg
 */
export function mass(kg) {
  if (!Number.isFinite(kg) || kg <= 0) return '0 kg';
  if (kg < 0.1) return `${Number((kg * 1000).toPrecision(2)).toLocaleString('en-US')} g`;
  return `${Number(kg.toPrecision(2)).toLocaleString('en-US')} kg`;
}

/**
 * A duration in words, rounded as a person would say it: "under a second",
 * "45 s", "1 min 20 s", "2 h 5 min".
 * @param {number} s
 */
export function duration(s) {
  if (!Number.isFinite(s) || s < 1) return 'under a second';
  if (s < 60) return `${Math.round(s)} s`;
  const m = Math.round(s / (s < 600 ? 10 : 60)) * (s < 600 ? 10 : 60); // 10 s steps below ten minutes
  const h = Math.floor(m / 3600);
  const min = Math.floor((m % 3600) / 60);
  const sec = m % 60;
  if (h) return `${h} h${min ? ` ${min} min` : ''}`;
  return `${min} min${sec ? ` ${sec} s` : ''}`;
}
