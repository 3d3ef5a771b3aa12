// @ts-check
// Where the page fetches box2d-wasm's glue, WASM and version: beside the
// page's own folder, found from this module's URL rather than the site's
// root, so that the same page works from the studio (/vendor/box2d-wasm/) and
// from a static host's sub-path (/repo/vendor/box2d-wasm/).

/**
 * @param {number} [instance]  0: the page's first engine; n: a WASM of its own (the adapter loads one per base URL)
 * @returns {string}
 */
export function box2dBase(instance = 0) {
  const base = new URL('../vendor/box2d-wasm/', import.meta.url);
  if (instance) base.search = `instance=${instance}`;
  return base.href;
}
