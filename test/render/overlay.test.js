// What a frame's text says must be readable in every output: the overlay box
// stays a box in the GIF's palette (it used to quantise to the sky it sits
// on), and a distance label at the image's edge is drawn whole, not cut.
import { describe, it, expect, beforeAll } from 'vitest';
import { loadCanvas } from '../../lib/node/render/canvas.js';
import { drawFrame } from '../../lib/render/draw.js';
import { DEFAULT_STYLE } from '../../lib/render/style.js';
import { gifPalette, quantize, colourCache } from '../../lib/node/render/render.js';
import { scene } from './scenes.js';
import { describeWith } from '../support/requirements.js';

const W = 640;
const H = 360;
const torso = { kind: 'box', id: 'torso', parent: -1, halfLength: 0.5, halfWidth: 0.1 };
const rgbAt = (data, x, y) => Array.from(data.subarray((y * W + x) * 4, (y * W + x) * 4 + 3));
const hex = (c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
const distance = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

describeWith(['canvas'], 'legible frames', () => {
  let canvasLib;
  beforeAll(async () => { canvasLib = await loadCanvas(); });

  /** One 640×360 frame of a torso at x = 0, the camera at cameraX, as the renderer draws it. */
  function frame({ cameraX, overlay }) {
    const c = canvasLib.createCanvas(W, H);
    const ctx = c.getContext('2d');
    drawFrame(ctx, { trajectory: scene([torso], [[0, 0.8, 0]], { goalX: 40 }), frame: 0, cameraX, scale: H / 3, groundY: H * 0.78, width: W, height: H, overlay }, DEFAULT_STYLE);
    return ctx.getImageData(0, 0, W, H).data;
  }

  it('keeps the overlay box its own colour in the GIF, apart from the sky', () => {
    const data = frame({ cameraX: 0, overlay: ['mudfish, generation 4', 'fitness 87385.5'] });
    const palette = gifPalette(DEFAULT_STYLE).slice(0, 255); // as encodeGifFrames takes it
    const index = quantize(new Uint8ClampedArray(data), palette, colourCache(), new Uint8Array(W * H));
    // a pixel of the box's padding (the box starts at pad = 7 px at this height), and one of the sky beside it
    const box = rgbAt(data, 9, 9);
    const sky = hex(DEFAULT_STYLE.background);
    expect(distance(rgbAt(data, 300, 9), sky)).toBe(0);
    expect(distance(box, sky)).toBeGreaterThan(10); // the PNG shows a box
    const inGif = palette[index[9 * W + 9]];
    expect(distance(inGif, box)).toBeLessThan(3); // and so does the GIF
    expect(distance(inGif, sky)).toBeGreaterThan(10);
  });

  // The label band: the rows under the ground line where "N m" is written.
  const labelInk = (data, x0, x1) => {
    const ground = hex(DEFAULT_STYLE.ground);
    const top = Math.round(H * 0.78) + 12;
    let ink = 0;
    for (let y = top; y < top + 14; y++) for (let x = x0; x < x1; x++) if (distance(rgbAt(data, x, y), ground) > 40) ink++;
    return ink;
  };

  const cameraFor = (markPixel) => (W / 2 - markPixel) / (H / 3); // the 0 m mark (the start, x = 0) at that pixel
  it.each([
    ['left', 3, [0, 2], [0, 60]],
    ['right', W - 4, [W - 2, W], [W - 60, W]],
  ])('draws the "0 m" label whole when its mark is at the %s edge', (side, markPixel, edge, near) => {
    const whole = labelInk(frame({ cameraX: cameraFor(W / 2) }), W / 2 - 30, W / 2 + 30);
    expect(whole).toBeGreaterThan(10);
    const data = frame({ cameraX: cameraFor(markPixel) });
    expect(labelInk(data, ...near)).toBeGreaterThanOrEqual(whole * 0.9); // every glyph of it
    expect(labelInk(data, ...edge)).toBe(0); // none run off the image
  });
});
