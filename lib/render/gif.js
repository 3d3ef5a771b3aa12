// A replay's frames as GIF bytes, with any GIFEncoder (gifenc's: Node
// imports it from node_modules, the static page from its vendor/ folder),
// so that a GIF made in a page has the frame count, delays and palette of
// `skelevo render`'s. Any range of frames gives the bytes the whole file has
// there, so that a GIF is byte-identical however its frames were split:
// - each frame after the first stores only the pixels that changed, so a
//   range starting after frame 0 draws the frame before it too, for the
//   comparison;
// - a frame's bytes depend only on its pixels (gifenc starts its LZW tables
//   afresh for every frame), so ranges encoded apart concatenate to the file
//   one encoder would write.
import { DEFAULT_STYLE } from './style.js';
import { framePlan, drawFrames, frameDuration } from './frames.js';
import { ConfigError } from '../support/errors.js';

/**
 * The studio's "download GIF", in either home (the server's simulation
 * worker, the static page's GIF worker): smaller than `skelevo render`'s
 * default, to be made while its user waits.
 */
export const STUDIO_GIF = Object.freeze({ width: 480, height: 270, fps: 20 });

/**
 * The most frames a second a GIF plays as written: its delays are whole
 * centiseconds, and browsers play a delay under 2 cs as 10 cs (so 60 fps,
 * the physics rate, played at about a third of its speed). At 50 fps or less
 * every delay gifDelay gives is 2 cs or more.
 */
export const GIF_MAX_FPS = 50;

/**
 * Refuses a GIF frame rate browsers would not honour.
 * @param {number} fps
 */
export function checkGifFps(fps) {
  if (fps > GIF_MAX_FPS) {
    throw new ConfigError(`expected at most ${GIF_MAX_FPS} frames a second for a GIF (its delays are whole centiseconds, and browsers play a delay under 2 cs as 10 cs), found ${fps}`, { path: 'fps' });
  }
}

/**
 * Frame i's GIF delay, ms (a whole number of centiseconds, GIF's unit): the
 * difference of the running time rounded to the centisecond, so that frames
 * 0 … n − 1 last n × frameSeconds to within half a centisecond. Rounding each
 * delay alone drifts: 1/30 s becomes 3 cs, and a 30 fps GIF plays 10% fast.
 * A function of the frame's index alone, so ranges encoded apart agree.
 * @param {number} i  output frame
 * @param {number} frameSeconds  s
 */
export function gifDelay(i, frameSeconds) {
  return frameDuration(i, frameSeconds, 100) * 10;
}

/**
 * A fixed palette: the style's colours plus a ramp between each drawn colour
 * and the background, so anti-aliased edges quantise smoothly. Fixed (not
 * per-frame) so encoding is fast and colours do not flicker.
 * @param {import('./style.js').RenderStyle} style
 */
export function gifPalette(style) {
  /** @param {string | undefined} c  a style's colour (boneFar may be absent) */
  const parse = (c) => {
    // exec reads an absent colour as "undefined", which is none
    const m = /^#([0-9a-f]{6})$/i.exec(/** @type {string} */ (c));
    if (!m) return null;
    const n = parseInt(m[1], 16);
    return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
  };
  const keys = /** @type {const} */ (['background', 'ground', 'groundLine', 'marks', 'startLine', 'goal', 'bone', 'boneFar', 'boneOutline', 'joint', 'jointOutline', 'head', 'headContact', 'headOutline', 'text']);
  // filter(Boolean) drops the colours that did not parse
  const colours = /** @type {number[][]} */ (keys.map((k) => parse(style[k])).filter(Boolean));
  const bg = [parse(style.background) ?? [255, 255, 255], parse(style.ground) ?? [200, 200, 200]];
  /** @type {number[][]} [r, g, b] each */
  const palette = [];
  const seen = new Set();
  /** @param {number[]} c */
  const add = (c) => { const k = c.join(','); if (!seen.has(k) && palette.length < 256) { seen.add(k); palette.push(c); } };
  colours.forEach(add);
  // The overlay box as drawn over the sky, before the ramps fill the palette:
  // left to them it came too late, and the box quantised to the sky it sits on.
  const overlay = overlayOverSky(style.overlay, bg[0]);
  if (overlay) add(overlay);
  // Ramps: each colour blended towards the two large backgrounds, and
  // towards each other for edges between touching shapes.
  const blends = [0.2, 0.4, 0.6, 0.8];
  for (const c of colours) for (const b of [...bg, ...colours]) for (const t of blends) {
    add(c.map((v, i) => Math.round(v + (b[i] - v) * t)));
  }
  add([255, 255, 255]);
  for (let g = 0; g < 256 && palette.length < 256; g += 17) add([g, g, g]);
  return palette;
}

/**
 * The colour an `rgba(r, g, b, a)` (or `#rrggbb`) overlay gives over the sky.
 * @param {string} colour
 * @param {number[]} sky
 * @returns {number[] | null}  null for a colour written any other way
 */
function overlayOverSky(colour, sky) {
  const hex = /^#([0-9a-f]{6})$/i.exec(colour);
  if (hex) { const n = parseInt(hex[1], 16); return [(n >> 16) & 255, (n >> 8) & 255, n & 255]; }
  const m = /^rgba?\(\s*([\d.]+)\s*,\s*([\d.]+)\s*,\s*([\d.]+)\s*(?:,\s*([\d.]+)\s*)?\)$/.exec(colour);
  if (!m) return null;
  const alpha = m[4] === undefined ? 1 : Number(m[4]);
  return [1, 2, 3].map((i) => Math.round(Number(m[i]) * alpha + sky[i - 1] * (1 - alpha)));
}

/**
 * Maps RGBA pixels to the nearest palette entry, through a cache of the
 * answer for every colour met so far (index + 1; 0 where not yet known).
 * This does gifenc's applyPalette job at about a sixth of its cost
 * (3.3 ms → 0.5 ms a 640×360 frame). The cache holds every 24-bit colour,
 * so each pixel's entry depends on its colour alone, not on which colours
 * came before it: frames quantised on different threads, in any order, get
 * the same indices. (16 MiB of address space; only the pages of colours that
 * occur are ever touched.)
 * @param {Uint8ClampedArray} rgba
 * @param {number[][]} palette  at most 255 colours
 * @param {Uint8Array} cache  1 << 24 entries, zero where not yet known; reused across frames
 * @param {Uint8Array} out
 */
export function quantize(rgba, palette, cache, out) {
  const px = new Uint32Array(rgba.buffer, rgba.byteOffset, rgba.length >> 2);
  for (let i = 0; i < px.length; i++) {
    const v = px[i] & 0xffffff; // little-endian: (A) B G R
    let k = cache[v] - 1;
    if (k < 0) {
      const r = v & 0xff, g = (v >> 8) & 0xff, b = (v >> 16) & 0xff;
      let best = Infinity;
      for (let j = 0; j < palette.length; j++) {
        const c = palette[j];
        const d = (c[0] - r) ** 2 + (c[1] - g) ** 2 + (c[2] - b) ** 2;
        if (d < best) { best = d; k = j; }
      }
      cache[v] = k + 1;
    }
    out[i] = k;
  }
  return out;
}

/** A cache for quantize(). */
export const colourCache = () => new Uint8Array(1 << 24);

/** The bytes before the first frame and after the last: what a range leaves out. */
export const GIF_HEAD = new TextEncoder().encode('GIF89a');
export const GIF_TRAILER = Uint8Array.of(0x3b);

/**
 * A GIF's frames written one at a time with any GIFEncoder, in the palette of
 * `style`: frame 0 whole (with the screen descriptor, palette and loop
 * setting, unless `opensFile` is false: then it is a whole frame that follows
 * another replay's in the same file, as a film's next elite does), every
 * later one as the pixels that changed since the frame added before it. One
 * extra palette entry marks "unchanged": those pixels are written transparent
 * over the previous frame, which LZW packs into long runs (the background
 * rarely changes). Quantising uses only the real colours, so no drawn pixel
 * can map to it.
 * @param {(options: { auto: boolean }) => any} GIFEncoder  gifenc's
 * @param {import('./style.js').RenderStyle} style
 * @param {{ opensFile?: boolean }} [where]
 */
export function gifFrameWriter(GIFEncoder, style, { opensFile = true } = {}) {
  const colours = gifPalette(style).slice(0, 255);
  const clear = colours.length;
  const palette = [...colours, [255, 0, 255]];
  const gif = GIFEncoder({ auto: false });
  const cache = colourCache();
  /** @type {Uint8Array | null} */
  let previous = null;
  /** @type {Uint8Array | null} */
  let index = null;
  return {
    /**
     * Adds frame i (its RGBA pixels), lasting `delay` ms; with `compareOnly`
     * it is only the frame the next one is compared against, not written (a
     * range that starts after frame 0 draws the frame before it for that).
     * @param {Uint8ClampedArray} rgba
     * @param {number} width
     * @param {number} height
     * @param {number} i
     * @param {number} delay
     * @param {boolean} [compareOnly]
     */
    add(rgba, width, height, i, delay, compareOnly = false) {
      [previous, index] = [index, previous ?? new Uint8Array(width * height)];
      quantize(rgba, colours, cache, index);
      if (compareOnly) return;
      if (i > 0 && previous) {
        const delta = new Uint8Array(index.length);
        for (let p = 0; p < index.length; p++) delta[p] = index[p] === previous[p] ? clear : index[p];
        gif.writeFrame(delta, width, height, { delay, transparent: true, transparentIndex: clear, dispose: 1 });
      } else if (opensFile) {
        gif.writeFrame(index, width, height, { first: true, palette, delay, repeat: 0, dispose: 1 });
      } else {
        gif.writeFrame(index, width, height, { delay, dispose: 1 });
      }
    },
    /** The frames' bytes so far, without GIF_HEAD and GIF_TRAILER. @returns {Uint8Array} */
    bytes: () => gif.bytes(),
  };
}

/**
 * GIF frames from … to − 1, encoded: the file's bytes for those frames
 * (frame 0's include the screen descriptor, palette and loop setting, unless
 * `opensFile` is false: gifFrameWriter says how).
 * @param {(options: { auto: boolean }) => any} GIFEncoder  gifenc's
 * @param {import('./frames.js').CanvasModule} canvasLib
 * @param {import('./frames.js').Replay} replay
 * @param {import('./frames.js').FrameOptions} options
 * @param {number} from
 * @param {number} to
 * @param {{ opensFile?: boolean }} [where]
 * @returns {Uint8Array}
 */
export function encodeGifFrames(GIFEncoder, canvasLib, replay, options, from, to, where = {}) {
  const writer = gifFrameWriter(GIFEncoder, { ...DEFAULT_STYLE, ...options.style }, where);
  const { frameSeconds } = framePlan(replay, options).plan;
  for (const { index: i, ctx, canvas } of drawFrames(canvasLib, replay, options, Math.max(0, from - 1), to)) {
    const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
    writer.add(data, canvas.width, canvas.height, i, gifDelay(i, frameSeconds), i < from);
  }
  return writer.bytes();
}
