// JSON Schema validation of every file skelevo reads: skeleton, elite,
// config and checkpoint. The schemas ship in schemas/ and document the
// formats; semantic checks (joints on parents, gene ranges, ...) follow in
// the modules that own them. The validators are compiled ahead of time from
// those schemas (scripts/build-validators.js), so that this module, like the
// rest of the core, loads in a browser without ajv or JSON imports.
import * as validators from './generated/validators.js';
import { FileFormatError } from './errors.js';
import { describeSchemaError } from './schema-errors.js';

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

/** Whether two names are within two edits of each other (a typo). */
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
 * @param {'skeleton' | 'config' | 'elite' | 'checkpoint'} kind
 * @param {unknown} doc
 * @param {{ file?: string, ErrorClass?: typeof FileFormatError }} [options]
 */
export function checkDocument(kind, doc, { file, ErrorClass = FileFormatError } = {}) {
  const validate = validators[kind];
  if (!validate(doc)) {
    const { path, message } = describeSchemaError(pickError(validate.errors), doc);
    throw new ErrorClass(message, { file, path });
  }
  return doc;
}
