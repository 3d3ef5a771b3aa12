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

const ajv = new Ajv({ allErrors: false, strict: true });
for (const s of [skeleton, config, engine, elite, checkpoint]) ajv.addSchema(s);
const validators = {
  skeleton: ajv.getSchema(skeleton.$id),
  config: ajv.getSchema(config.$id),
  elite: ajv.getSchema(elite.$id),
  checkpoint: ajv.getSchema(checkpoint.$id),
};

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
    const { path, message } = describeSchemaError(validate.errors[0], doc);
    throw new ErrorClass(message, { file, path });
  }
  return doc;
}
