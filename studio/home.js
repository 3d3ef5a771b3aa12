// @ts-check
// Which of its two homes the page is in: served by `skelevo studio` (runs on
// the server, in its runs folder), or built by `npm run build:site` into a
// folder of static files (runs in this browser: Web Workers and IndexedDB).
// The build writes the flag into the page's HTML, so the page never has to
// probe a server to find out, and the static page never asks one anything.

/** @typedef {'studio' | 'browser'} Home */

/** @type {Home} */
export const HOME = globalThis.document?.querySelector('meta[name="skelevo-home"]')?.getAttribute('content') === 'browser' ? 'browser' : 'studio';

/** The page's own words for where it runs, shown under its title. */
export const HOME_WORDS = Object.freeze({
  studio: 'served by skelevo studio: runs evolve on its server, in its runs folder',
  browser: 'static page: runs evolve in this browser, on Web Workers, and are kept in its storage (IndexedDB); nothing is sent anywhere',
});
