// JSON Schema validation of every file skelevo reads: skeleton, elite,
// config and checkpoint. The schemas ship in schemas/ and document the
// formats; semantic checks (joints on parents, gene ranges, ...) follow in
// the modules that own them.
import Ajv from 'ajv';
import skeleton from '../schemas/skeleton.schema.json' with { type: 'json' };
import config from '../schemas/config.schema.json' with { type: 'json' };
import engine from '../schemas/engine.schema.json' with { type: 'json' };
import elite from '../schemas/elite.schema.json' with { type: 'json' };
import checkpoint from '../schemas/checkpoint.schema.json' with { type: 'json' };
import { FileFormatError } from './errors.js';
import { describeSchemaError } from './schema-errors.js';

// allErrors, so that a misspelt field can be reported as such rather than
// as the required field it was meant to be (see pickError).
const ajv = new Ajv({ allErrors: true, strict: true });
for (const s of [skeleton, config, engine, elite, checkpoint]) ajv.addSchema(s);
const validators = {
  skeleton: ajv.getSchema(skeleton.$id),
  config: ajv.getSchema(config.$id),
  elite: ajv.getSchema(elite.$id),
  checkpoint: ajv.getSchema(checkpoint.$id),
};

/**
 * The error a user can act on first: an unknown field, when there is one, in
 * place of the "required field missing" it causes (a typo shows as both),
 * with the intended name suggested; otherwise the first error.
 * @param {import('ajv').ErrorObject[]} errors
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
