// Turns an ajv error into the one line a user reads: a field path in
// JavaScript notation (`bones[3].width`) and what was expected versus found.
import { brief, briefKey } from './brief.js';

/**
 * One error of a compiled JSON Schema validator (the fields of ajv's
 * ErrorObject that skelevo reads).
 * @typedef {object} SchemaError
 * @property {string} instancePath  JSON pointer of the bad value, e.g. `/bones/3/width`
 * @property {string} keyword       the schema keyword that failed
 * @property {Record<string, any>} params
 * @property {string} [message]
 */

/**
 * A compiled validator (lib/generated/validators.js): true for a valid
 * document; after a false, `errors` lists why.
 * @typedef {((data: unknown) => boolean) & { errors?: SchemaError[] | null }} Validator
 */

/** `/bones/3/width` → `bones[3].width` @param {string} pointer @returns {string} */
export function pointerToPath(pointer) {
  return pointer.split('/').slice(1).map((s) => briefKey(s.replace(/~1/g, '/').replace(/~0/g, '~')))
    .reduce((acc, seg) => (/^\d+$/.test(seg) ? `${acc}[${seg}]` : acc ? `${acc}.${seg}` : seg), '');
}

/** @param {unknown} value */
function found(value) {
  if (value === undefined) return 'nothing';
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of ${value.length}`;
  if (typeof value === 'object') return 'an object';
  return `${typeof value} ${brief(value)}`;
}

/** @param {unknown} doc @param {string} pointer @returns {unknown} */
function valueAt(doc, pointer) {
  // a document of any shape, walked wherever its pointer leads
  let v = /** @type {any} */ (doc);
  for (const seg of pointer.split('/').slice(1)) v = v?.[seg.replace(/~1/g, '/').replace(/~0/g, '~')];
  return v;
}

/**
 * @param {SchemaError} e
 * @param {unknown} doc  the document that was validated
 * @returns {{ path: string, message: string }}
 */
export function describeSchemaError(e, doc) {
  const path = pointerToPath(e.instancePath);
  const v = valueAt(doc, e.instancePath);
  /** @param {string} p @param {string} k */
  const join = (p, k) => (p ? `${p}.${k}` : k);
  switch (e.keyword) {
    case 'required':
      return { path: join(path, briefKey(e.params.missingProperty)), message: 'required field is missing' };
    case 'additionalProperties':
      return {
        path: join(path, briefKey(e.params.additionalProperty)),
        message: e.params.suggestion ? `unknown field (did you mean "${e.params.suggestion}"?)` : 'unknown field (check its spelling)',
      };
    case 'type':
      if (typeof v === 'number' && !Number.isFinite(v)) {
        return { path, message: `expected ${e.params.type}, found ${v} (a number too large for a double, such as 1e999)` };
      }
      return { path, message: `expected ${e.params.type}, found ${found(v)}` };
    case 'const':
      return { path, message: `expected ${JSON.stringify(e.params.allowedValue)}, found ${found(v)}` };
    case 'enum':
      return { path, message: `expected one of ${e.params.allowedValues.map(/** @param {unknown} x */ (x) => JSON.stringify(x)).join(', ')}, found ${found(v)}` };
    case 'exclusiveMinimum':
      return { path, message: `expected a number > ${e.params.limit}, found ${found(v)}` };
    case 'minimum':
      return { path, message: `expected a number >= ${e.params.limit}, found ${found(v)}` };
    case 'maximum':
      return { path, message: `expected a number <= ${e.params.limit}, found ${found(v)}` };
    case 'minItems':
    case 'maxItems':
      return { path, message: `expected ${e.keyword === 'minItems' ? 'at least' : 'at most'} ${e.params.limit} items, found ${found(v)}` };
    case 'minLength':
      return { path, message: `expected a non-empty string, found ${found(v)}` };
    default:
      return { path, message: `${e.message}, found ${found(v)}` };
  }
}
