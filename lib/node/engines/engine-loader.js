// Resolves an engine from what a user names: a built-in adapter's name, a
// file path or file: URL of an adapter module, an adapter module object, or an
// engine that is already loaded. Adapters are imported only here, on demand,
// so the core never depends on a physics engine. Only local files are ever
// imported: a data: or http: URL would run code that nobody installed.
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import { checkAdapterModule, checkWorld } from '../../simulation/physics-adapter.js';
import { EngineError, ConfigError } from '../../support/errors.js';

/** Built-in adapters by name. */
export const BUILTIN_ADAPTERS = Object.freeze({
  'box2d-wasm': new URL('../../../adapters/box2d-wasm.js', import.meta.url).href,
  planck: new URL('../../../adapters/planck.js', import.meta.url).href,
});

export const DEFAULT_ENGINE = 'box2d-wasm';

// How a spec is shown in an error: on one line, and short, since a data: URL
// can hold a whole program.
/** @param {unknown} spec */
const shown = (spec) => {
  const line = String(spec).replace(/\s+/g, ' ');
  return line.length > 60 ? `${line.slice(0, 57)}...` : line;
};

/**
 * The module specifier an engine name or path stands for (what a worker
 * thread would import to get the same engine): a built-in's URL, or the
 * file: URL of a path (resolved against the current directory) or of a file:
 * URL. Every other URL scheme is refused, as a name typed wrong is: the
 * user's input, not this machine's engine failing (ConfigError, exit 2).
 * @param {string} spec
 */
export function adapterSpecifier(spec) {
  if (typeof spec !== 'string' || spec === '') throw new ConfigError(`expected an engine name or a module path, found ${shown(spec)}`, { path: 'engine' });
  if (Object.hasOwn(BUILTIN_ADAPTERS, spec)) return /** @type {Record<string, string>} */ (BUILTIN_ADAPTERS)[spec];
  // two letters at least, so that a Windows drive (C:\…) is a path
  const scheme = /^([a-z][a-z0-9+.-]+):/i.exec(spec)?.[1].toLowerCase();
  if (scheme === 'file') {
    try {
      return new URL(spec).href;
    } catch {
      throw new ConfigError(`"${shown(spec)}" is not a valid file: URL`, { path: 'engine' });
    }
  }
  if (scheme) {
    throw new ConfigError(`refusing engine "${shown(spec)}": a ${scheme}: URL is not a local file (give a built-in name, a file path or a file: URL)`, { path: 'engine' });
  }
  if (spec.startsWith('.') || spec.startsWith('/') || spec.endsWith('.js') || spec.endsWith('.mjs')) {
    return pathToFileURL(resolve(spec)).href;
  }
  throw new ConfigError(`unknown engine "${shown(spec)}" (built in: ${Object.keys(BUILTIN_ADAPTERS).join(', ')}; or give a path to an adapter module)`, { path: 'engine' });
}

/**
 * @param {string | import('../../simulation/physics-adapter.js').AdapterModule | import('../../simulation/physics-adapter.js').Engine} [spec]
 * @returns {Promise<import('../../simulation/physics-adapter.js').Engine & { specifier?: string, adapter?: string }>}
 *   `specifier` (when loaded by name or path) is the module worker threads import;
 *   `adapter` (unless given a loaded engine) is the adapter module's `name`
 */
export async function loadEngine(spec = DEFAULT_ENGINE) {
  if (spec && typeof spec === 'object' && 'createWorld' in spec && typeof spec.createWorld === 'function') return spec;
  /** @type {any} */
  let mod = spec;
  if (typeof spec === 'string') {
    const url = adapterSpecifier(spec);
    try {
      mod = await import(url);
    } catch (e) {
      throw new EngineError(`cannot load engine "${shown(spec)}": ${String(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e).split('\n')[0]}`, { path: 'engine', cause: e });
    }
  }
  checkAdapterModule(mod, typeof spec === 'string' ? spec : 'engine');
  let engine;
  try {
    engine = await mod.createEngine();
  } catch (e) {
    throw new EngineError(`engine "${mod.name}" failed to start: ${/** @type {{ message?: unknown }} */ (e).message}`, { path: 'engine', cause: e });
  }
  // Worker threads import the adapter themselves; remember what to import.
  if (typeof spec === 'string' && !engine.specifier) engine = { ...engine, specifier: adapterSpecifier(spec) };
  // Queue workers find the engine by its adapter's name, which may differ
  // from the engine's own (a wrapper around box2d-wasm keeps its identity).
  if (!engine.adapter) engine = { ...engine, adapter: mod.name };
  const probe = engine.createWorld({ gravity: [0, -10], timeStep: 1 / 60, velocityIterations: 8, positionIterations: 3 });
  try { checkWorld(probe, mod.name); } finally { probe.destroy?.(); }
  return engine;
}
