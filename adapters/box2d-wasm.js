// Physics adapter on box2d-wasm (Box2D 2.4 compiled to WebAssembly), as
// Node loads it. Contract: lib/simulation/physics-adapter.js. The adapter's
// code is adapters/shared/box2d-engine.js; this file only finds and
// instantiates the WASM (a page does the same in box2d-wasm-browser.js).
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { name, BUILD, engineOf } from './shared/box2d-engine.js';

const require = createRequire(import.meta.url);

export { name };

/** @type {Promise<any> | undefined} */
let loading;
const version = require('box2d-wasm/package.json').version;

/**
 * Loads box2d-wasm once per process (later calls share the module).
 * @returns {Promise<import('../lib/simulation/physics-adapter.js').Engine>}
 */
export async function createEngine() {
  return engineOf(await loadBox2D(), version);
}

function loadBox2D() {
  if (!loading) {
    /** @type {(options: { wasmBinary: Uint8Array }) => Promise<any>} */
    const factory = require('box2d-wasm/dist/umd/Box2D.js');
    const wasmBinary = readFileSync(require.resolve(`box2d-wasm/dist/umd/${BUILD}`));
    // Emscripten's Node glue installs process-wide handlers that rethrow
    // every uncaught error and unhandled rejection; they are not ours to
    // install, and they would turn a handled rejection elsewhere into a crash.
    const before = {
      uncaughtException: new Set(process.listeners('uncaughtException')),
      unhandledRejection: new Set(process.listeners('unhandledRejection')),
    };
    loading = factory({ wasmBinary }).then((box2d) => {
      for (const [event, had] of Object.entries(before)) {
        /** @type {Function[]} */ (process.listeners(/** @type {any} */ (event)))
          .filter((l) => !/** @type {Set<unknown>} */ (had).has(l)).forEach((l) => process.removeListener(event, /** @type {any} */ (l)));
      }
      return box2d;
    });
  }
  return loading;
}

export default { name, createEngine };
