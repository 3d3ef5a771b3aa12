// Resolves an engine from what a user names: a built-in adapter's name, a
// path or URL of an adapter module, an adapter module object, or an engine
// that is already loaded. Adapters are imported only here, on demand, so the
// core never depends on a physics engine.
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import { checkAdapterModule, checkWorld } from '../physics-adapter.js';
import { EngineError } from '../errors.js';

/** Built-in adapters by name. */
export const BUILTIN_ADAPTERS = Object.freeze({
  'box2d-wasm': new URL('../../adapters/box2d-wasm.js', import.meta.url).href,
  planck: new URL('../../adapters/planck.js', import.meta.url).href,
});

export const DEFAULT_ENGINE = 'box2d-wasm';

/**
 * The module specifier an engine name or path stands for (what a worker
 * thread would import to get the same engine).
 * @param {string} spec
 */
export function adapterSpecifier(spec) {
  if (BUILTIN_ADAPTERS[spec]) return BUILTIN_ADAPTERS[spec];
  if (/^[a-z]+:/.test(spec)) return spec;
  if (spec.startsWith('.') || spec.startsWith('/') || spec.endsWith('.js') || spec.endsWith('.mjs')) {
    return pathToFileURL(resolve(spec)).href;
  }
  throw new EngineError(`unknown engine "${spec}" (built in: ${Object.keys(BUILTIN_ADAPTERS).join(', ')}; or give a path to an adapter module)`, { path: 'engine' });
}

/**
 * @param {string | import('../physics-adapter.js').AdapterModule | import('../physics-adapter.js').Engine} [spec]
 * @returns {Promise<import('../physics-adapter.js').Engine & { specifier?: string }>}
 *   `specifier` (when loaded by name or path) is the module worker threads import
 */
export async function loadEngine(spec = DEFAULT_ENGINE) {
  if (spec && typeof spec === 'object' && typeof spec.createWorld === 'function') return spec;
  let mod = spec;
  if (typeof spec === 'string') {
    const url = adapterSpecifier(spec);
    try {
      mod = await import(url);
    } catch (e) {
      throw new EngineError(`cannot load engine "${spec}": ${e.message}`, { path: 'engine', cause: e });
    }
  }
  checkAdapterModule(mod, typeof spec === 'string' ? spec : 'engine');
  let engine;
  try {
    engine = await mod.createEngine();
  } catch (e) {
    throw new EngineError(`engine "${mod.name}" failed to start: ${e.message}`, { path: 'engine', cause: e });
  }
  // Worker threads import the adapter themselves; remember what to import.
  if (typeof spec === 'string' && !engine.specifier) engine = { ...engine, specifier: adapterSpecifier(spec) };
  const probe = engine.createWorld({ gravity: [0, -10], timeStep: 1 / 60, velocityIterations: 8, positionIterations: 3 });
  try { checkWorld(probe, mod.name); } finally { probe.destroy?.(); }
  return engine;
}
