// The shape of a behaviour space, as the archive needs it: dimension names,
// a range and a bin count for each. What a name measures is the caller's
// (pyribs' archive likewise takes ranges and dims, never the measures): a
// catalogue of known measures, when given, is checked against and fills
// the ranges left out.
import { ConfigError } from '../../support/errors.js';
import { brief } from '../../support/brief.js';

/** Largest archive a spec may ask for (cells). */
export const MAX_CELLS = 1_000_000;

/**
 * @typedef {Readonly<Record<string, { range: [number, number] }>>} MeasureCatalogue  the names a spec may use, each
 *   with its natural span (the range a spec that leaves ranges out gets)
 */

/**
 * Checks a descriptor spec. Throws a ConfigError naming the field.
 * @param {unknown} spec
 * @param {{ prefix?: string, file?: string, measures?: MeasureCatalogue }} [where]  measures: without it, any
 *   name is taken and the ranges are required
 * @returns {import('./archive.js').DescriptorSpec}
 */
export function checkDescriptorSpec(spec, { prefix = 'descriptor', file, measures } = {}) {
  const s = /** @type {any} */ (spec);
  /** @param {string} path @param {string} message @returns {never} */
  const fail = (path, message) => { throw new ConfigError(message, { path: `${prefix}${path}`, file }); };
  if (!s || typeof s !== 'object' || Array.isArray(s)) fail('', 'expected an object { names, ranges, bins }');
  for (const k of Object.keys(s)) if (!['names', 'ranges', 'bins'].includes(k)) fail(`.${k}`, 'unknown option (known: names, ranges, bins)');
  const { names } = s;
  if (!Array.isArray(names) || names.length === 0 || names.length > 8) fail('.names', 'expected 1 to 8 measure names');
  names.forEach(/** @param {unknown} name @param {number} k */ (name, k) => {
    if (typeof name !== 'string' || (measures && !Object.hasOwn(measures, name))) {
      fail(`.names[${k}]`, measures ? `unknown measure ${brief(name)} (known: ${Object.keys(measures).join(', ')})` : `expected a measure name, found ${brief(name)}`);
    }
  });
  const ranges = s.ranges ?? (measures ? names.map(/** @param {string} name */ (name) => measures[name].range) : undefined);
  if (!Array.isArray(ranges) || ranges.length !== names.length) fail('.ranges', `expected ${names.length} ranges, one per name`);
  ranges.forEach(/** @param {unknown} r @param {number} k */ (r, k) => {
    if (!Array.isArray(r) || r.length !== 2 || !r.every(Number.isFinite) || !(r[0] < r[1])) fail(`.ranges[${k}]`, `expected [low, high] with low < high, found ${brief(r)}`);
  });
  const { bins } = s;
  if (!Array.isArray(bins) || bins.length !== names.length) fail('.bins', `expected ${names.length} bin counts, one per name`);
  bins.forEach(/** @param {any} b  as given, checked here @param {number} k */ (b, k) => { if (!Number.isInteger(b) || b < 1 || b > 10_000) fail(`.bins[${k}]`, `expected an integer in [1, 10000], found ${brief(b)}`); });
  const cells = bins.reduce(/** @param {number} a @param {number} b */ (a, b) => a * b, 1);
  if (cells > MAX_CELLS) fail('.bins', `expected at most ${MAX_CELLS} cells in all, found ${cells}`);
  return { names: names.slice(), ranges: ranges.map(/** @param {[number, number]} r */ (r) => [r[0], r[1]]), bins: bins.slice() };
}
