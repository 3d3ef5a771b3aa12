// A replay's frames from `from` to `to`, drawn and encoded: the unit of work
// of every renderer, on one thread or shared between several
// (render-threads.js). Any range gives the bytes the whole sequence has
// there, so that a GIF or PNG sequence is byte-identical however its frames
// were split:
// - the camera is a recurrence over frames (it smooths towards the creature),
//   so a range runs it from frame 0, without drawing (it is a few additions);
// - each GIF frame after the first stores only the pixels that changed, so a
//   range starting after frame 0 draws the frame before it too, for the
//   comparison;
// - a GIF frame's bytes depend only on its pixels (gifenc starts its LZW
//   tables afresh for every frame), so ranges encoded apart concatenate to
//   the file one encoder would write.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import * as gifenc from 'gifenc';
import { drawFrame } from '../../render/draw.js';
import { planFrames, planLoopFrames, createCamera, fitMotion } from '../../render/view.js';
import { DEFAULT_STYLE } from '../../render/style.js';
import { footfallDiagram } from '../../render/footfalls.js';
import { heightAt } from '../../terrain/geometry.js';
import { loopPlaySeconds } from '../../gait/loop.js';
import { ConfigError } from '../../support/errors.js';

// gifenc ships CommonJS (which Node imports as a default export) and an ESM
// build (which bundlers and vitest pick, with named exports): take either.
const { GIFEncoder } = gifenc.GIFEncoder ? gifenc : gifenc.default;

/** @type {Readonly<{ width: number, height: number, fps: number, holdEnd: number }>} px, px, frames per simulated second, s */
export const RENDER_DEFAULTS = Object.freeze({ width: 640, height: 360, fps: 30, holdEnd: 1 });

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

/** File name of PNG frame i (0-based): frame-00001.png, sortable. */
/** @type {(i: number) => string} */
export const pngFrameName = (i) => `frame-${String(i + 1).padStart(5, '0')}.png`;

/** File name of SVG frame i (0-based): frame-00001.svg. */
/** @type {(i: number) => string} */
export const svgFrameName = (i) => `frame-${String(i + 1).padStart(5, '0')}.svg`;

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
 * Frame i's duration in whole units of 1/perSecond s (centiseconds for a GIF,
 * milliseconds for a sprite atlas): the difference of the running time
 * rounded to the unit, so that frames 0 … n − 1 add up to n × frameSeconds
 * rounded to the unit. A loop's n × frameSeconds is a whole number of
 * centiseconds, so its GIF and its atlas add up to the same length exactly.
 * @param {number} i  output frame
 * @param {number} frameSeconds  s
 * @param {number} perSecond  units a second
 */
export function frameDuration(i, frameSeconds, perSecond) {
  const at = (k) => Math.round(k * frameSeconds * perSecond + 1e-9);
  return at(i + 1) - at(i);
}

/**
 * The frames of a replay with these options.
 * @param {import('./render.js').Replay} replay
 * @param {object} options  renderFrames' options
 */
export function framePlan(replay, options) {
  const o = { ...RENDER_DEFAULTS, ...options };
  const style = { ...DEFAULT_STYLE, ...options.style };
  const t = replay.trajectory;
  /** @type {ReturnType<typeof planFrames> & Partial<ReturnType<typeof planLoopFrames>>} */
  const plan = o.loop ? planLoopFrames(t, o.loop, { width: o.width, height: o.height, fps: o.fps, style })
    : planFrames(t, { width: o.width, height: o.height, fps: o.fps, holdEnd: o.holdEnd, style });
  if (!style.fitMotion) return { o, style, plan };
  // the cameras drawFrames will use, frame by frame
  const camera = createCamera(t.bodies.length, o.fps, style.cameraLag, t.terrain);
  const cameraOf = (i, frame) => {
    const x = plan.cameraAt ? plan.cameraAt(i) : camera.next(t.poses, frame * t.bodies.length * 3);
    return { x, y: !t.terrain ? 0 : plan.cameraAt ? heightAt(t.terrain.ground, x) : camera.y };
  };
  return { o, style, plan: { ...plan, ...fitMotion(t, plan, cameraOf, { width: o.width, height: o.height }) } };
}

/**
 * The overlay's lines for frame `frame` of a replay (a loop's are the same on
 * every frame, so that nothing jumps at the seam).
 * @param {import('./render.js').Replay} replay
 * @param {import('../../gait/loop.js').GaitLoop | undefined} loop
 * @param {number} frame  recorded frame
 */
export function overlayLines(replay, loop, frame) {
  const t = replay.trajectory;
  const title = `${replay.name}${replay.generation === undefined ? '' : `, generation ${replay.generation}`}`;
  if (replay.label) return [title, ...replay.label];
  if (loop) {
    return [title, `fitness ${replay.fitness.total.toFixed(1)}`,
      `gait loop: ${loopPlaySeconds(loop).toFixed(2)} s, ${loop.cycles} cycle${loop.cycles === 1 ? '' : 's'}`, `${(loop.speed).toFixed(2)} m/s`];
  }
  const reached = goalFrame(t);
  // the line at the goal distance, named as the run's task and profile name it: a marker is passed, a goal reached
  const line = replay.lineName ?? 'goal';
  return [
    title,
    `fitness ${replay.fitness.total.toFixed(1)}`,
    `t = ${(t.steps[frame] * t.timeStep).toFixed(2)} s`,
    reached !== -1 && frame >= reached ? `${line} ${line === 'marker' ? 'passed' : 'reached'} at ${(t.steps[reached] * t.timeStep).toFixed(2)} s`
      : `to ${line} ${Math.max(0, toGoal(t, frame)).toFixed(2)} m`,
  ];
}

/**
 * The head's distance still to go at a recorded frame, m, as the simulation
 * measures it (the head's travel from its first pose against the goal
 * distance), so that the overlay agrees with the run's "goal reached".
 * @param {import('../../simulation/trajectory.js').Trajectory} t
 * @param {number} frame
 */
function toGoal(t, frame) {
  const head = (t.bodies.length - 1) * 3;
  return (t.goalX - t.startX) - (t.poses[frame * t.bodies.length * 3 + head] - t.poses[head]);
}

/** @type {WeakMap<object, number>} */
const goalFrames = new WeakMap();

/**
 * The first recorded frame at the goal, or −1: once per trajectory, as every frame's overlay asks.
 * @param {import('../../simulation/trajectory.js').Trajectory} t
 */
export function goalFrame(t) {
  if (!goalFrames.has(t)) {
    let k = 0;
    while (k < t.frameCount && toGoal(t, k) > 0) k += 1;
    goalFrames.set(t, k < t.frameCount ? k : -1);
  }
  return /** @type {number} */ (goalFrames.get(t));
}

/**
 * Draws frames from … to − 1 of a replay, in order, on one reused canvas.
 * @param {import('./canvas.js').CanvasModule} canvasLib
 * @param {import('./render.js').Replay} replay
 * @param {object} options  renderFrames' options (checked)
 * @param {number} from
 * @param {number} [to]  default: the last frame + 1
 * @returns {Generator<{ index: number, frameCount: number, canvas: import('./canvas.js').Canvas, ctx: any }>}
 */
export function* drawFrames(canvasLib, replay, options, from = 0, to = Infinity) {
  const { o, style, plan } = framePlan(replay, options);
  const t = replay.trajectory;
  const camera = createCamera(t.bodies.length, o.fps, style.cameraLag, t.terrain);
  const looped = /** @type {ReturnType<typeof planLoopFrames>} */ (o.loop ? plan : null);
  // read once: the footfalls of every frame (a trajectory without legs or contacts has none to draw)
  const footfalls = o.footfalls ? footfallDiagram(t, replay.gravity ?? 10) : null;
  // An SVG surface keeps every drawing operation ever made on it, so each SVG frame gets its own.
  const svg = o.surface === 'svg';
  let canvas = canvasLib.createCanvas(o.width, o.height, svg ? 'svg' : undefined);
  let ctx = canvas.getContext('2d');
  const end = Math.min(to, plan.frameCount);
  for (let i = looped ? from : 0; i < end; i++) {
    const frame = plan.recordedFrame(i);
    const base = frame * t.bodies.length * 3;
    // a loop's camera is a function of the frame; a replay's a recurrence, run from frame 0
    const cameraX = looped ? looped.cameraAt(i) : camera.next(t.poses, base);
    if (i < from) continue;
    if (svg && i > from) { canvas = canvasLib.createCanvas(o.width, o.height, 'svg'); ctx = canvas.getContext('2d'); }
    const overlay = overlayLines(replay, o.loop, frame);
    const view = looped ? { marks: looped.marks, lines: false } : {};
    // node-canvas's context has the DOM's 2D API that drawFrame uses
    // over terrain the camera follows the ground's height too (a loop's, the height under it)
    const cameraY = !t.terrain ? 0 : looped ? heightAt(t.terrain.ground, cameraX) : camera.y;
    drawFrame(/** @type {any} */ (ctx), { trajectory: t, frame, cameraX, cameraY, scale: plan.scale, groundY: plan.groundY, width: o.width, height: o.height, overlay, footfalls, ...view }, style);
    yield { index: i, frameCount: plan.frameCount, canvas, ctx };
  }
}

/**
 * Writes PNG frames from … to − 1 into `dir`.
 * @param {import('./canvas.js').CanvasModule} canvasLib
 * @param {import('./render.js').Replay} replay
 * @param {object} options
 * @param {string} dir
 * @param {number} from
 * @param {number} to
 * @returns {number}  frames written
 */
export function writePngFrames(canvasLib, replay, options, dir, from, to) {
  let n = 0;
  for (const { index, canvas } of drawFrames(canvasLib, replay, options, from, to)) {
    writeFileSync(join(dir, pngFrameName(index)), canvas.toBuffer('image/png', { compressionLevel: 3 }));
    n += 1;
  }
  return n;
}

/**
 * A fixed palette: the style's colours plus a ramp between each drawn colour
 * and the background, so anti-aliased edges quantise smoothly. Fixed (not
 * per-frame) so encoding is fast and colours do not flicker.
 * @param {import('../../render/style.js').RenderStyle} style
 */
export function gifPalette(style) {
  const parse = (c) => {
    const m = /^#([0-9a-f]{6})$/i.exec(c);
    if (!m) return null;
    const n = parseInt(m[1], 16);
    return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
  };
  const keys = ['background', 'ground', 'groundLine', 'marks', 'startLine', 'goal', 'bone', 'boneFar', 'boneOutline', 'joint', 'jointOutline', 'head', 'headContact', 'headOutline', 'text'];
  const colours = keys.map((k) => parse(style[k])).filter(Boolean);
  const bg = [parse(style.background) ?? [255, 255, 255], parse(style.ground) ?? [200, 200, 200]];
  /** @type {number[][]} [r, g, b] each */
  const palette = [];
  const seen = new Set();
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
 * GIF frames from … to − 1, encoded: the file's bytes for those frames
 * (frame 0's include the screen descriptor, palette and loop setting, unless
 * `opensFile` is false: then frame 0 is a whole frame that follows another
 * replay's in the same file, as a film's next elite does).
 * @param {import('./canvas.js').CanvasModule} canvasLib
 * @param {import('./render.js').Replay} replay
 * @param {object} options
 * @param {number} from
 * @param {number} to
 * @param {{ opensFile?: boolean }} [where]
 * @returns {Uint8Array}
 */
export function encodeGifFrames(canvasLib, replay, options, from, to, { opensFile = true } = {}) {
  const style = { ...DEFAULT_STYLE, ...options.style };
  const colours = gifPalette(style).slice(0, 255);
  // One extra entry marks "unchanged since the last frame": those pixels are
  // written transparent over the previous frame, which LZW packs into long
  // runs (the background rarely changes). Quantising uses only the real
  // colours, so no drawn pixel can map to it.
  const clear = colours.length;
  const palette = [...colours, [255, 0, 255]];
  const gif = GIFEncoder({ auto: false });
  const { frameSeconds } = framePlan(replay, options).plan;
  let previous = null;
  let index = null;
  const cache = colourCache();
  for (const { index: i, ctx, canvas } of drawFrames(canvasLib, replay, options, Math.max(0, from - 1), to)) {
    const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
    [previous, index] = [index, previous ?? new Uint8Array(canvas.width * canvas.height)];
    quantize(data, colours, cache, index);
    if (i < from) continue; // the frame before the range: only compared against
    const delay = gifDelay(i, frameSeconds);
    if (i > 0 && previous) {
      const delta = new Uint8Array(index.length);
      for (let p = 0; p < index.length; p++) delta[p] = index[p] === previous[p] ? clear : index[p];
      gif.writeFrame(delta, canvas.width, canvas.height, { delay, transparent: true, transparentIndex: clear, dispose: 1 });
    } else if (opensFile) {
      gif.writeFrame(index, canvas.width, canvas.height, { first: true, palette, delay, repeat: 0, dispose: 1 });
    } else {
      gif.writeFrame(index, canvas.width, canvas.height, { delay, dispose: 1 });
    }
  }
  return gif.bytes();
}
