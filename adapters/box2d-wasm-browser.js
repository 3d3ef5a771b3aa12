// Physics adapter on box2d-wasm, as a web page loads it: the same adapter
// code as Node's (adapters/shared/box2d-engine.js) on the same non-SIMD
// WASM file, so that a creature scores the same bits in the page as in Node.
// Only the loading differs: Emscripten's ES glue and the WASM are fetched
// from `base` (the studio serves node_modules/box2d-wasm's files read-only
// under /vendor/box2d-wasm/), and the version comes with them.
//
// The WASM is compiled once per page and shared: every instance of a realm
// (the page's engines, one made afresh after a trap) is made from one
// WebAssembly.Module, and a page hands that module to its Web Workers
// (createEngine's `module`). Chromium compiles a module lazily, each function
// on its first call with its baseline compiler (Liftoff), and optimises
// (TurboFan) the functions that turn out hot; that work belongs to the
// module, so a worker given the page's module runs code the page and the
// other workers have already optimised, where a worker compiling its own
// copy starts cold and pays for it in its first few hundred simulations.
import { name, BUILD, engineOf } from './shared/box2d-engine.js';

export { name };

/** @type {Map<string, Promise<WebAssembly.Module>>} */
const compiling = new Map();
/** @type {Map<string, Promise<{ box2d: any, version: string }>>} */
const loading = new Map();
/** @type {WeakMap<WebAssembly.Module, number>} */
const moduleIds = new WeakMap();
let modulesSeen = 0;

/** @param {string} url */
const fetchOk = (url) => fetch(url).then((r) => (r.ok ? r : Promise.reject(new Error(`box2d-wasm: ${new URL(url).pathname.split('/').pop()}: HTTP ${r.status}`))));

/**
 * The compiled WASM at `base`, once per realm and URL (an instance's query, `?instance=n`, is not part of it).
 * @param {string | URL} [base]
 * @returns {Promise<WebAssembly.Module>}
 */
export function compileBox2D(base = '/vendor/box2d-wasm/') {
  const url = new URL(BUILD, new URL(base, globalThis.location?.href));
  url.search = '';
  const key = url.href;
  if (!compiling.has(key)) {
    compiling.set(key, (async () => {
      const response = await fetchOk(key);
      // streaming compiles while the bytes arrive; a host that serves .wasm under another type gets the buffered compile
      if (typeof WebAssembly.compileStreaming === 'function' && /^application\/wasm\b/.test(response.headers.get('content-type') ?? '')) {
        return WebAssembly.compileStreaming(response);
      }
      return WebAssembly.compile(await response.arrayBuffer());
    })());
    /** @type {Promise<WebAssembly.Module>} */ (compiling.get(key)).catch(() => compiling.delete(key));
  }
  return /** @type {Promise<WebAssembly.Module>} */ (compiling.get(key)); // set just above, if it was not already
}

/**
 * @param {string} base  the URL Box2D.js, Box2D.wasm and package.json are served under
 * @param {WebAssembly.Module} [given]  Box2D.wasm compiled already
 * @returns {Promise<{ box2d: any, version: string }>}
 */
function loadBox2D(base, given) {
  // one instance per base and module: a module handed in is its own key, for a worker may be handed a fresh one
  if (given && !moduleIds.has(given)) moduleIds.set(given, ++modulesSeen);
  const key = given ? `${base}#module=${moduleIds.get(given)}` : base;
  if (!loading.has(key)) {
    loading.set(key, (async () => {
      const [{ default: factory }, module, pkg] = await Promise.all([
        import(new URL('Box2D.js', base).href),
        given ?? compileBox2D(base),
        fetchOk(new URL('package.json', base).href).then((r) => r.json()),
      ]);
      // the glue is handed the compiled module: it would otherwise fetch and compile the WASM itself, beside its own URL
      // (and one that fails to instantiate fails the load, where the glue would wait on it for ever)
      /** @type {(reason: unknown) => void} */
      let refuse;
      const refused = new Promise((_, reject) => { refuse = reject; });
      const box2d = await Promise.race([refused, factory({
        /** @param {WebAssembly.Imports} imports @param {(instance: WebAssembly.Instance) => void} receive */
        instantiateWasm(imports, receive) {
          WebAssembly.instantiate(module, imports).then((instance) => receive(instance), refuse);
          return {};
        },
      })]);
      return { box2d, version: pkg.version };
    })());
    // a failed load (the server away) may be tried again
    /** @type {Promise<{ box2d: any, version: string }>} */ (loading.get(key)).catch(() => loading.delete(key));
  }
  return /** @type {Promise<{ box2d: any, version: string }>} */ (loading.get(key)); // set just above, if it was not already
}

/**
 * Loads box2d-wasm once per page and base (later calls share the module).
 * @param {{ base?: string | URL, module?: WebAssembly.Module }} [options]
 *   base: where Box2D.js, Box2D.wasm and package.json are served; module: Box2D.wasm compiled already (compileBox2D), as a page posts it to a worker
 * @returns {Promise<import('../lib/simulation/physics-adapter.js').Engine>}
 */
export async function createEngine({ base = '/vendor/box2d-wasm/', module } = {}) {
  const { box2d, version } = await loadBox2D(new URL(base, globalThis.location?.href).href, module);
  return engineOf(box2d, version);
}

export default { name, createEngine };
