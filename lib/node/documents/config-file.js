// Run settings from a file: a run's own config.json ({ "config": {…} }, so
// that a run's settings can be reused as they are) or a bare settings object.
import { readJsonFile } from '../io/files.js';
import { checkDocument } from '../../support/documents.js';
import { resolveConfig } from '../../run/config.js';
import { ConfigError } from '../../support/errors.js';
import { recordedConfig } from '../../run/versions.js';

/**
 * Reads and checks a settings file; returns the settings as written (not
 * merged over the defaults), so that other options can still be laid over it.
 * @param {string} file
 * @returns {Partial<import('../../run/config.js').RunConfig>}
 */
export function readConfigFile(file) {
  return parseConfigDocument(readJsonFile(file), { file });
}

/**
 * A settings document as readConfigFile checks it.
 * @param {unknown} value
 * @param {{ file?: string }} [where]
 * @returns {Partial<import('../../run/config.js').RunConfig>}
 */
export function parseConfigDocument(value, { file } = {}) {
  const doc = /** @type {any} */ (value);
  if (doc === null || typeof doc !== 'object' || Array.isArray(doc)) throw new ConfigError('expected a settings object', { file });
  // a run's own config.json names its profiles as its version did (lib/run/versions.js)
  const settings = 'config' in doc && typeof doc.config === 'object' ? recordedConfig(doc.config, 'config', doc.version) : doc;
  checkDocument('config', settings, { file, ErrorClass: ConfigError });
  // the creature comes later: what a recipe picks from it is checked when the run is prepared
  resolveConfig(settings, { file, model: null });
  return settings;
}
