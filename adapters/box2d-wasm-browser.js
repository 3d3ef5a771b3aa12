// Physics adapter on box2d-wasm, as a web page loads it: the same adapter
// code as Node's (adapters/shared/box2d-engine.js) on the same non-SIMD
// WASM file, so that a creature scores the same bits in the page as in Node.
// Only the loading differs: Emscripten's ES glue and the WASM are fetched
// from `base` (the studio serves node_modules/box2d-wasm's files read-only
// under /vendor/box2d-wasm/), and the version comes with them.
import { name, BUILD, engineOf } from './shared/box2d-engine.js';

export { name };

/** @type {Map<string, Promise<{ box2d: any, version: string }>>} */
const loading = new Map();

function loadBox2D(base) {
  if (!loading.has(base)) {
    loading.set(base, (async () => {
      const [{ default: factory }, wasm, pkg] = await Promise.all([
        import(new URL('Box2D.js', base).href),
        fetch(new URL(BUILD, base)).then((r) => (r.ok ? r.arrayBuffer() : Promise.reject(new Error(`box2d-wasm: ${BUILD}: HTTP ${r.status}`)))),
        fetch(new URL('package.json', base)).then((r) => (r.ok ? r.json() : Promise.reject(new Error(`box2d-wasm: package.json: HTTP ${r.status}`)))),
      ]);
      // the binary is handed over: the glue would otherwise look for it beside itself, under its own name
      const box2d = await factory({ wasmBinary: new Uint8Array(wasm) });
      return { box2d, version: pkg.version };
    })());
    // a failed load (the server away) may be tried again
    loading.get(base).catch(() => loading.delete(base));
  }
  return loading.get(base);
}

/**
 * Loads box2d-wasm once per page and base (later calls share the module).
 * @param {{ base?: string | URL }} [options]  where Box2D.js, Box2D.wasm and package.json are served
 * @returns {Promise<import('../lib/simulation/physics-adapter.js').Engine>}
 */
export async function createEngine({ base = '/vendor/box2d-wasm/' } = {}) {
  const { box2d, version } = await loadBox2D(new URL(base, globalThis.location?.href).href);
  return engineOf(box2d, version);
}

export default { name, createEngine };
