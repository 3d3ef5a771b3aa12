// Sprite sheets: every frame of a replay (or of one pass of its gait loop)
// packed into one PNG atlas, row by row, with a JSON atlas in TexturePacker's
// "JSON hash" format, the one Phaser and PixiJS load as they are:
// `frames` keyed by name, each with `frame {x, y, w, h}`, `rotated`,
// `trimmed`, `spriteSourceSize`, `sourceSize` and `duration` (ms), plus
// `animations` (PixiJS's list of frame names per animation) and `meta`
// (`image`, `size`, `format`, `scale`). Frames are neither trimmed nor
// rotated, so a frame's rectangle is its whole image.
import { basename, dirname, extname, join } from 'node:path';
import { loadCanvas } from './canvas.js';
import { drawFrames, framePlan, frameDuration, RENDER_DEFAULTS } from './render-chunks.js';
import { loopPlaySeconds } from '../../gait/loop.js';
import { writeFileAtomic, writeJsonAtomic, ensureDirectory } from '../io/files.js';
import { ConfigError } from '../../support/errors.js';
import { refuseUnknown } from '../../support/options.js';
import { VERSION } from '../../support/version.js';

/** Atlas side limit, px: what WebGL guarantees on phones (and TexturePacker's default). */
export const MAX_ATLAS_SIDE = 8192;

/**
 * The style of a transparent sprite: the creature alone, no scenery, no
 * text, framed as close as holds the whole creature in every frame (the
 * frame's foot just under its lowest point).
 */
/** A sprite's frame unless told otherwise: square, as game engines' atlases want, and small. */
export const SPRITE_FRAME = Object.freeze({ width: 256, height: 256 });

export const SPRITE_STYLE = Object.freeze({ scenery: false, background: 'rgba(0, 0, 0, 0)', labels: false, viewHeight: 0, creatureViews: 1.5, groundShare: 0.06, fitMotion: true });

/**
 * @typedef {import('./render.js').DrawOptions & { columns?: number, transparent?: boolean, animation?: string }} SpriteSheetOptions
 *   columns: frames per row (default: as near a square atlas as fits); transparent: the creature alone on
 *   a transparent background (default true); animation: the animation's name in the atlas (default the creature's)
 */

/**
 * Writes `file` (a .png) and its atlas (the same name, .json).
 * @param {import('./render.js').Replay} replay
 * @param {string} file
 * @param {SpriteSheetOptions} [options]
 * @returns {Promise<{ frames: number, image: string, atlas: string, size: { w: number, h: number }, columns: number }>}
 */
export async function renderSpriteSheet(replay, file, options = {}) {
  refuseUnknown(options, ['width', 'height', 'fps', 'holdEnd', 'style', 'loop', 'columns', 'transparent', 'animation']);
  const { columns: givenColumns, transparent = true, animation = replay.name, ...drawing } = options;
  if (extname(file) !== '.png') throw new ConfigError(`expected a .png file name, found "${file}"`, { path: 'file' });
  // an opaque sheet's frames must hold the whole creature too
  const style = { labels: false, fitMotion: true, ...(transparent ? SPRITE_STYLE : {}), ...drawing.style };
  const o = { ...RENDER_DEFAULTS, ...SPRITE_FRAME, ...drawing, style };
  for (const k of /** @type {const} */ (['width', 'height', 'fps'])) {
    if (!Number.isInteger(o[k]) || o[k] < 1 || o[k] > MAX_ATLAS_SIDE) throw new ConfigError(`expected an integer in [1, ${MAX_ATLAS_SIDE}], found ${o[k]}`, { path: k });
  }
  const { plan } = framePlan(replay, o);
  const n = plan.frameCount;
  const columns = givenColumns ?? Math.max(1, Math.min(n, Math.ceil(Math.sqrt((n * o.height) / o.width))));
  if (!Number.isInteger(columns) || columns < 1) throw new ConfigError(`expected an integer >= 1, found ${columns}`, { path: 'columns' });
  const rows = Math.ceil(n / columns);
  const size = { w: Math.min(columns, n) * o.width, h: rows * o.height };
  if (size.w > MAX_ATLAS_SIDE || size.h > MAX_ATLAS_SIDE) {
    throw new ConfigError(`the atlas would be ${size.w}×${size.h} px, over ${MAX_ATLAS_SIDE} px a side: use smaller frames, fewer frames per second, or --loop`, { path: 'width' });
  }
  const canvasLib = await loadCanvas();
  const atlas = canvasLib.createCanvas(size.w, size.h);
  const actx = atlas.getContext('2d');
  const image = basename(file);
  const stem = image.slice(0, -4);
  /** @param {number} i */
  const name = (i) => `${animation}-${String(i).padStart(String(n - 1).length, '0')}`;
  /** @type {Record<string, object>} */
  const frames = {};
  for (const { index, canvas } of drawFrames(canvasLib, replay, o)) {
    const x = (index % columns) * o.width;
    const y = Math.floor(index / columns) * o.height;
    actx.drawImage(canvas, x, y);
    frames[name(index)] = {
      frame: { x, y, w: o.width, h: o.height }, rotated: false, trimmed: false,
      spriteSourceSize: { x: 0, y: 0, w: o.width, h: o.height }, sourceSize: { w: o.width, h: o.height },
      // whole ms adding up to the animation's length (a loop's: its played length, as its GIF's centiseconds)
      duration: frameDuration(index, plan.frameSeconds, 1000),
    };
  }
  const doc = {
    frames,
    animations: { [animation]: Object.keys(frames) },
    meta: {
      app: 'skelevo', version: VERSION, image, format: 'RGBA8888', size, scale: '1',
      // a loop's frames play at its frames over its played length (whole centiseconds), not quite --fps:
      // an engine that plays them at meta.fps (PixiJS's animationSpeed) then plays the loop in that length
      fps: o.loop ? n / loopPlaySeconds(o.loop) : o.fps, loop: o.loop ? { cycles: o.loop.cycles, seamError: o.loop.seamError, duration: loopPlaySeconds(o.loop) } : null,
    },
  };
  ensureDirectory(dirname(file) || '.');
  const atlasFile = join(dirname(file), `${stem}.json`);
  writeFileAtomic(file, atlas.toBuffer('image/png'));
  writeJsonAtomic(atlasFile, doc);
  return { frames: n, image: file, atlas: atlasFile, size, columns };
}
