// JSON Schema validation of every file skelevo reads: skeleton, elite,
// config and checkpoint. The schemas ship in schemas/ and document the
// formats; semantic checks (joints on parents, gene ranges, ...) follow in
// the modules that own them. The validators are compiled ahead of time from
// those schemas (scripts/build-validators.js), so that this module, like the
// rest of the core, loads in a browser without ajv or JSON imports.
import * as validators from '../generated/validators.js';
import { FileFormatError } from './errors.js';
import { describeSchemaError } from './schema-errors.js';
import { depthProblem } from './json-depth.js';
import { LIBRARY_LIMITS } from './limits.js';

/**
 * Why a value nests too deep for the walks after its parse, or null
 * (json-depth.js): the message and the path of the first value too deep.
 * @param {unknown} value
 */
export function nestingProblem(value) {
  const deep = depthProblem(value, LIBRARY_LIMITS.jsonDepth);
  return deep && { path: deep.path, message: `nests arrays and objects more than ${LIBRARY_LIMITS.jsonDepth} deep (skelevo's limit): skelevo writes none so deep` };
}

/**
 * The error a user can act on first: an unknown field, when there is one, in
 * place of the "required field missing" it causes (a typo shows as both),
 * with the intended name suggested; otherwise the first error.
 * @param {import('./schema-errors.js').SchemaError[]} errors
 */
function pickError(errors) {
  const unknown = errors.find((e) => e.keyword === 'additionalProperties');
  if (!unknown) return errors[0];
  const missing = errors.find((e) => e.keyword === 'required' && e.instancePath === unknown.instancePath);
  if (missing && close(unknown.params.additionalProperty, missing.params.missingProperty)) {
    return { ...unknown, params: { ...unknown.params, suggestion: missing.params.missingProperty } };
  }
  return unknown;
}

/** Whether two names are within two edits of each other (a typo). @param {string} a @param {string} b */
function close(a, b) {
  const d = Array.from({ length: a.length + 1 }, (_, i) => [i, ...new Array(b.length).fill(0)]);
  for (let j = 1; j <= b.length; j++) d[0][j] = j;
  for (let i = 1; i <= a.length; i++) {
    for (let j = 1; j <= b.length; j++) {
      d[i][j] = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1),
        i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1] ? d[i - 2][j - 2] + 1 : Infinity);
    }
  }
  return d[a.length][b.length] <= 2;
}

/**
 * Throws `ErrorClass` (default FileFormatError) naming the first field that
 * breaks the schema of `kind`.
 * @param {'skeleton' | 'config' | 'elite' | 'checkpoint' | 'animation'} kind
 * @param {unknown} doc
 * @param {{ file?: string, ErrorClass?: typeof FileFormatError }} [options]
 * @returns {unknown} the document
 */
export function checkDocument(kind, doc, { file, ErrorClass = FileFormatError } = {}) {
  checkDocumentDeferring(kind, doc, { file, ErrorClass, defer: () => false });
  return doc;
}

/**
 * checkDocument, except for the errors `defer` picks: the caller reports those
 * itself, after checks of its own, so that they do not hide a fault it would
 * find first. When only such errors break the schema, the first is returned.
 * @param {'skeleton' | 'config' | 'elite' | 'checkpoint' | 'animation'} kind
 * @param {unknown} doc
 * @param {{ file?: string, ErrorClass?: typeof FileFormatError, defer: (e: import('./schema-errors.js').SchemaError) => boolean }} options
 * @returns {{ path: string, message: string } | null}  the deferred error, or null for a valid document
 */
export function checkDocumentDeferring(kind, doc, { file, ErrorClass = FileFormatError, defer }) {
  const deep = nestingProblem(doc);
  if (deep) throw new ErrorClass(deep.message, { file, path: deep.path });
  const validate = validators[kind];
  if (validate(doc)) return null;
  const errors = /** @type {import('./schema-errors.js').SchemaError[]} */ (validate.errors);
  const now = errors.filter((e) => !defer(e));
  const { path, message } = describeSchemaError(pickError(now.length ? now : errors), doc);
  if (now.length) throw new ErrorClass(message, { file, path });
  return { path, message };
}
