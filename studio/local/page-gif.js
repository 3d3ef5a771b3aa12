// @ts-check
// The studio's GIF of an elite, made in the static page (gif-worker.js): the
// server's /api/gif reply, a GIF file, with nothing sent anywhere. One
// worker per GIF, ended when it is done: its engine and its 16 MiB colour
// cache are not worth keeping between downloads.
import { STUDIO_GIF } from '../../lib/render/gif.js';
import { compileBox2D } from '../../adapters/box2d-wasm-browser.js';
import { box2dBase } from '../box2d-base.js';

/**
 * @param {unknown} elite  an elite document (checked by the worker's replay)
 * @param {{ width: number, height: number, fps: number }} [options]
 * @returns {Promise<Blob>}  image/gif
 */
export async function pageGif(elite, options = STUDIO_GIF) {
  const base = box2dBase();
  const module = await compileBox2D(base);
  const worker = new Worker(new URL('./gif-worker.js', import.meta.url), { type: 'module' });
  try {
    const bytes = await new Promise((resolve, reject) => {
      worker.onmessage = ({ data }) => (data.error ? reject(new Error(data.error)) : resolve(data.bytes));
      worker.onerror = (e) => { e.preventDefault?.(); reject(new Error(`the GIF worker failed: ${e.message || 'its module did not load'}`)); };
      worker.postMessage({ elite, base, module, options });
    });
    return new Blob([bytes], { type: 'image/gif' });
  } finally {
    worker.terminate();
  }
}
