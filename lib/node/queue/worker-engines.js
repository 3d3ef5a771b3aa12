// The engines a queue worker may load: the built-in adapters, and the adapter
// modules its operator listed on its own command line (--engine). A run names
// its engine by adapter name only, so whatever a worker imports was installed
// on that worker by its operator, never sent through Redis.
import { fileURLToPath } from 'node:url';
import { BUILTIN_ADAPTERS, adapterSpecifier } from '../engines/engine-loader.js';
import { EngineError } from '../../support/errors.js';

/** @param {unknown} text */
const firstLine = (text) => String(text).split('\n')[0];

/**
 * @param {string[]} [allowed]  adapter module paths or file: URLs (or built-in
 *   names); a relative path is resolved against this process's directory, now
 * @returns {Promise<Map<string, string>>} adapter name → module specifier
 */
export async function workerEngines(allowed = []) {
  if (!Array.isArray(allowed)) throw new EngineError(`expected a list of adapter module paths, found ${typeof allowed}`, { path: 'engines' });
  const engines = new Map(Object.entries(BUILTIN_ADAPTERS));
  const listed = new Map(); // name → the spec the operator gave, for the clash message
  for (const spec of allowed) {
    const url = adapterSpecifier(spec);
    let mod;
    try {
      // Importing only reads the adapter's name; the engine starts per run.
      mod = await import(url);
    } catch (e) {
      throw new EngineError(`cannot load engine "${spec}": ${firstLine(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e)}`, { path: 'engine' });
    }
    if (typeof mod.name !== 'string' || typeof mod.createEngine !== 'function') {
      throw new EngineError(`"${spec}" is not a physics adapter: it must export "name" (string) and "createEngine" (function)`, { path: 'engine' });
    }
    const earlier = listed.get(mod.name);
    if (earlier !== undefined && engines.get(mod.name) !== url) {
      throw new EngineError(`"${earlier}" and "${spec}" are both adapter "${mod.name}": runs name their engine by adapter name, so give only one`, { path: 'engine' });
    }
    listed.set(mod.name, spec);
    engines.set(mod.name, url);
  }
  return engines;
}

/**
 * The engines as a worker's log shows them: an adapter the operator added, or
 * one that takes a built-in's name, with its file.
 * @param {Map<string, string>} engines
 */
export function describeEngines(engines) {
  return [...engines].map(([name, url]) => (url === /** @type {Record<string, string | undefined>} */ (BUILTIN_ADAPTERS)[name] ? name : `${name} (${fileURLToPath(url)})`)).join(', ');
}
