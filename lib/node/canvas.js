// node-canvas is an optional dependency (a native addon): the GA runs
// without it, and only rendering and plotting load it, here.
import { SkelevoError } from '../errors.js';

/** node-canvas is not installed: this machine's problem (exit 1), not the input's. */
export class CanvasMissingError extends SkelevoError {
  static exitCode = 1;
}

let loaded;

/** @returns {Promise<typeof import('canvas')>} */
export async function loadCanvas() {
  if (!loaded) {
    loaded = import('canvas').then((m) => m.default ?? m).catch((e) => {
      loaded = undefined;
      throw new CanvasMissingError(
        'rendering needs node-canvas, which is not installed or did not build: on Debian/Ubuntu run '
        + '"sudo apt-get install libcairo2-dev libpango1.0-dev libjpeg-dev libgif-dev librsvg2-dev", then "npm install canvas"'
        + ` (${String(e.message).split('\n')[0]})`, { path: 'canvas', cause: e });
    });
  }
  return loaded;
}
