// node-canvas is an optional dependency (a native addon): the GA runs
// without it, and only rendering and plotting load it, here.
import { SkelevoError } from '../../support/errors.js';

/** node-canvas is not installed: this machine's problem (exit 1), not the input's. */
export class CanvasMissingError extends SkelevoError {
  static exitCode = 1;
}

/**
 * The parts of a node-canvas canvas that skelevo's renderers hand out. Typed
 * here rather than as node-canvas's own types, so that the declarations of a
 * package whose node-canvas did not build still compile.
 * @typedef {object} Canvas
 * @property {number} width
 * @property {number} height
 * @property {(kind: '2d') => any} getContext  a CanvasRenderingContext2D
 * @property {(mime?: string, config?: object) => Uint8Array} toBuffer  the encoded image
 */

/**
 * node-canvas's module, as far as skelevo uses it.
 * @typedef {object} CanvasModule
 * @property {(width: number, height: number, type?: 'svg' | 'pdf') => Canvas} createCanvas
 * @property {(source: string | Uint8Array) => Promise<any>} loadImage
 */

/** @type {Promise<CanvasModule> | undefined} */
let loaded;

/** @returns {Promise<CanvasModule>} */
export async function loadCanvas() {
  if (!loaded) {
    // The name is a variable so that type-checking (and `npm pack`, which
    // emits declarations) does not need node-canvas installed: it is optional.
    const name = 'canvas';
    loaded = import(name).then((m) => m.default ?? m).catch((e) => {
      loaded = undefined;
      throw new CanvasMissingError(
        'rendering needs node-canvas, which is not installed or did not build: on Debian/Ubuntu run '
        + '"sudo apt-get install libcairo2-dev libpango1.0-dev libjpeg-dev libgif-dev librsvg2-dev", then "npm ci" again (in your own project, "npm install"); '
        + '"skelevo doctor" checks the rest of what skelevo uses'
        + ` (${String(e.message).split('\n')[0]})`, { path: 'canvas', cause: e });
    });
  }
  return loaded;
}
