// What a worker thread needs of an engine: the module to load it from. Each
// thread builds its own engine from the specifier loadEngine remembered; an
// engine made in this thread (an object given to the library) cannot cross.
import { ConfigError } from '../../support/errors.js';

/**
 * The module worker threads import to load this engine; an engine without one (given as an
 * object) is refused at `engine`, saying what to pass instead.
 * @param {{ specifier?: string } | null | undefined} engine
 * @param {string} [otherwise]  what else the caller may do, appended to the message (", or workers: 1 to evaluate inline")
 * @returns {string}
 */
export function threadSpecifier(engine, otherwise = '') {
  if (engine?.specifier) return engine.specifier;
  throw new ConfigError('worker threads load the engine themselves, so they need its name or module path: pass engine: "box2d-wasm" '
    + `(or a path, or the result of loadEngine(name or path)) instead of an engine object${otherwise}`, { path: 'engine' });
}
