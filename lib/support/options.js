// Options objects everywhere in the library follow one pattern: a frozen
// defaults object, one merge, one validation with exact messages. A key
// whose value is undefined counts as absent (so `{ seed: undefined }` takes
// the default, as spreading optional values produces), and an unknown key
// is an error, so that a misspelt option is never silently ignored.
import { ConfigError } from './errors.js';
import { brief, briefKey } from './brief.js';
import { SEED_MAX } from './random.js';

/**
 * A rule returns null for a good value, else what was expected. It carries
 * `spec`, what it accepts as a JSON-Schema-like object, so that the schemas,
 * the CLI's help and the docs' tables are derived from the rule rather than
 * copied by hand; a rule whose test no spec can state (a bone id, a
 * descriptor checked elsewhere) states one by hand with withSpec().
 * @typedef {((value: unknown) => string | null) & { spec?: RuleSpec }} Rule
 */
/**
 * @typedef {{ type?: string | string[], minimum?: number, maximum?: number, exclusiveMinimum?: number,
 *   enum?: readonly unknown[], default?: unknown, description?: string } & Record<string, unknown>} RuleSpec
 */

/**
 * A rule with its spec: `spec` over whatever the rule carried (a description
 * or a default added to a shared bound keeps the bound).
 * @param {(value: unknown) => string | null} rule
 * @param {RuleSpec} spec
 * @returns {Rule}
 */
export const withSpec = (rule, spec) => Object.assign(/** @param {unknown} v */ (v) => rule(v), { spec: Object.freeze({ .../** @type {Rule} */ (rule).spec, ...spec }) });

/** @param {number} min @param {number} [max] @returns {Rule} */
export const integerIn = (min, max = Number.MAX_SAFE_INTEGER) => withSpec((v) => (typeof v === 'number' && Number.isInteger(v) && v >= min && v <= max
  ? null : `expected an integer in [${min}, ${max}]`),
// an open top is stated as none, as JSON Schema has it, not as 2^53 - 1
{ type: 'integer', minimum: min, ...(max === Number.MAX_SAFE_INTEGER ? {} : { maximum: max }) });

/** @param {number} min @param {number} max @param {{ openMin?: boolean }} [options] @returns {Rule} */
export const numberIn = (min, max, { openMin = false } = {}) => withSpec((v) => (typeof v === 'number' && Number.isFinite(v)
  && (openMin ? v > min : v >= min) && v <= max ? null : `expected a number in ${openMin ? '(' : '['}${min}, ${max}]`),
{ type: 'number', ...(openMin ? { exclusiveMinimum: min } : { minimum: min }), ...(max === Number.MAX_VALUE || max === Infinity ? {} : { maximum: max }) });

/** @type {Rule} */
export const boolean = withSpec((v) => (typeof v === 'boolean' ? null : 'expected true or false'), { type: 'boolean' });

/** @param {readonly unknown[]} values @returns {Rule} */
export const oneOf = (values) => withSpec((v) => (values.includes(v) ? null : `expected one of ${values.map((x) => JSON.stringify(x)).join(', ')}`),
  { enum: Object.freeze([...values]) });

/** @param {unknown} v  @returns {v is Record<string, unknown>} an object, neither null nor an array */
export const isPlainObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/** An object whose own keys some other resolver checks (a kind's settings, weights). */
export const plainObject = withSpec((v) => (isPlainObject(v) ? null : 'expected an object'), { type: 'object' });

/** A seed (lib/support/random.js): the one rule for every seed a config or an option gives. */
export const seedRule = integerIn(0, SEED_MAX);

/**
 * Merges `options` over `defaults` and checks every key against `rules`.
 * @template {object} T
 * @param {Record<string, Rule>} rules  every allowed key
 * @param {T} defaults
 * @param {unknown} options  as given: anything but an object (or undefined) is refused
 * @param {{ required?: string[], prefix?: string, file?: string, ErrorClass?: typeof ConfigError }} [where]
 * @returns {{ -readonly [K in keyof T]: T[K] } & Record<string, any>}
 */
export function checkOptions(rules, defaults, options, { required = [], prefix = '', file, ErrorClass = ConfigError } = {}) {
  if (options !== undefined && (options === null || typeof options !== 'object' || Array.isArray(options))) {
    throw new ErrorClass(`expected an options object, found ${options === null ? 'null' : Array.isArray(options) ? 'an array' : typeof options}`, { path: prefix.replace(/\.$/, '') || 'options', file });
  }
  const out = { .../** @type {any} */ (defaults) };
  for (const [k, v] of Object.entries(options ?? {})) {
    // own keys only: a document's "__proto__" or "constructor" is an unknown option, not Object's
    const rule = Object.hasOwn(rules, k) ? rules[k] : undefined;
    if (!rule) throw new ErrorClass(unknownOption(k, Object.keys(rules)), { path: prefix + briefKey(k), file });
    if (v === undefined) continue;
    const err = rule(v);
    if (err) throw new ErrorClass(`${err}, found ${brief(v)}`, { path: prefix + briefKey(k), file });
    out[k] = v;
  }
  for (const k of required) {
    if (out[k] === undefined) throw new ErrorClass('required option is missing', { path: prefix + k, file });
  }
  return out;
}

/**
 * Refuses a key of `options` that is not in `known`, for options objects
 * whose values are checked where they are used (callbacks, engines, signals).
 * @param {object | undefined} options
 * @param {readonly string[]} known
 * @param {{ prefix?: string, ErrorClass?: typeof ConfigError }} [where]
 */
export function refuseUnknown(options, known, { prefix = '', ErrorClass = ConfigError } = {}) {
  if (options === undefined) return;
  if (options === null || typeof options !== 'object' || Array.isArray(options)) {
    throw new ErrorClass(`expected an options object, found ${options === null ? 'null' : Array.isArray(options) ? 'an array' : typeof options}`, { path: prefix.replace(/\.$/, '') || 'options' });
  }
  for (const k of Object.keys(options)) {
    if (!known.includes(k)) throw new ErrorClass(unknownOption(k, known), { path: prefix + briefKey(k) });
  }
}

/** An unknown key's message: the known ones, and the one it was likely meant to be. @param {string} key @param {readonly string[]} known */
function unknownOption(key, known) {
  const near = closestName(key, known);
  return `unknown option (known: ${known.join(', ')}${near ? `; did you mean "${near}"?` : ''})`;
}

/**
 * The known name closest to a misspelt one, or null when none is close (at
 * most a third of its letters, and at least one, changed, added or removed):
 * what a "did you mean" names.
 * @param {string} name
 * @param {readonly string[]} known
 * @returns {string | null}
 */
export function closestName(name, known) {
  /** @param {string} a @param {string} b */
  const distance = (a, b) => {
    let row = Array.from({ length: b.length + 1 }, (_, j) => j);
    for (let i = 1; i <= a.length; i++) {
      const next = [i];
      for (let j = 1; j <= b.length; j++) next[j] = Math.min(row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
      row = next;
    }
    return row[b.length];
  };
  // a name far longer than any known one is no misspelling (and would cost its length squared)
  if (String(name).length > 2 * Math.max(0, ...known.map((k) => k.length)) + 3) return null;
  const lower = String(name).toLowerCase();
  let best = null;
  let bestDistance = Math.max(1, Math.floor(lower.length / 3));
  for (const k of known) {
    const d = distance(lower, k.toLowerCase());
    if (d <= bestDistance && (best === null || d < bestDistance)) { best = k; bestDistance = d; }
  }
  return best;
}
