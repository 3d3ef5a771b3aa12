// What the page's type check (tsconfig.studio.json) must know beyond the
// DOM's types. Only declarations: the page never loads this file.

// lib/run/evolve.js yields with Node's setImmediate where there is one and a
// zero timeout in a page: to the page it may be missing.
declare var setImmediate: ((callback: (value?: unknown) => void) => unknown) | undefined;

// gifenc as the server (lib/node/studio/server.js) and the static site serve
// it at /vendor/gifenc.esm.js; the package ships no types, and the page uses
// only its encoder, which lib/render/gif.js drives.
declare module '*/vendor/gifenc.esm.js' {
  export function GIFEncoder(options: { auto: boolean }): unknown;
}
