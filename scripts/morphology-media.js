#!/usr/bin/env node
// Renders the README's drawn-versus-evolved animation: one creature evolved
// twice on the same seed and budget (`bench:morphology` writes both elites),
// its drawn body on the left and its evolved body on the right, each walking
// its own gait, side by side in one GIF, labelled with what changed.
// Usage: node scripts/morphology-media.js --fixed FILE --evolved FILE [--out docs/media/NAME-body.gif]
//   [--from 2] [--seconds 6] [--fps 15] [--width 360] [--height 240]
import { parseArgs } from 'node:util';
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import gifenc from 'gifenc';
import canvasModule from 'canvas';
import { loadEngine, readEliteFile, prepareReplay, renderFrames, bodySizes } from '../lib/internals.js';

const { GIFEncoder, quantize, applyPalette } = gifenc.GIFEncoder ? gifenc : gifenc.default;
const { createCanvas } = canvasModule;

const { values } = parseArgs({
  options: {
    fixed: { type: 'string' }, evolved: { type: 'string' }, out: { type: 'string' },
    from: { type: 'string', default: '2' }, seconds: { type: 'string', default: '6' }, fps: { type: 'string', default: '15' },
    width: { type: 'string', default: '360' }, height: { type: 'string', default: '240' },
  },
});
if (!values.fixed || !values.evolved) throw new Error('give --fixed FILE and --evolved FILE: two elites of one creature, its drawn body and its evolved one');
const [fps, width, height, from, seconds] = ['fps', 'width', 'height', 'from', 'seconds'].map((k) => Number(values[k]));
const engine = await loadEngine('box2d-wasm');
const fixed = readEliteFile(values.fixed);
const evolved = readEliteFile(values.evolved);
if (!evolved.drawnModel) throw new Error(`${values.evolved}: not an elite of an evolving body (no drawnSkeleton)`);
const out = values.out ?? `docs/media/${fixed.model.name}-body.gif`;

/** The frames [from, from + seconds) of an elite's replay, as RGBA buffers. */
async function framesOf(elite) {
  const replay = prepareReplay(elite, engine, { pastTheGoal: true });
  const first = Math.round(from * fps);
  const last = first + Math.round(seconds * fps);
  const frames = [];
  for await (const { index, ctx } of renderFrames(replay, { width, height, fps, holdEnd: 0 })) {
    if (index >= first && index < last) frames.push(ctx.getImageData(0, 0, width, height));
  }
  return frames;
}

const left = await framesOf(fixed);
const right = await framesOf(evolved);
const n = Math.min(left.length, right.length);
const caption = 34;
const canvas = createCanvas(2 * width + 4, height + caption);
const ctx = canvas.getContext('2d');
const drawn = bodySizes(evolved.drawnModel);
const grown = bodySizes(evolved.model);
const change = (k) => `${((grown[k] / drawn[k] - 1) * 100).toFixed(0).replace(/^(?!-)/, '+')}%`;
// the bone that changed most, by length, to name beside the totals
const most = Object.keys(drawn.bones).map((id) => ({ id, r: grown.bones[id].length / drawn.bones[id].length }))
  .sort((a, b) => Math.abs(b.r - 1) - Math.abs(a.r - 1))[0];
// a caption that would run past its half is set smaller, down to 10 px, rather than cut
const label = (text, x) => {
  ctx.fillStyle = '#1b1b1b';
  let px = 14;
  do ctx.font = `${px}px DejaVu Sans, sans-serif`; while (ctx.measureText(text).width > width - 16 && --px > 10);
  ctx.fillText(text, x + 8, height + 22, width - 16);
};
const gif = GIFEncoder();
let palette = null;
for (let i = 0; i < n; i++) {
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.putImageData(left[i], 0, 0);
  ctx.putImageData(right[i], width + 4, 0);
  label(`drawn body: fitness ${fixed.fitness.total.toFixed(0)}`, 0);
  label(`evolved: ${evolved.fitness.total.toFixed(0)} · mass ${change('mass')} · ${most.id} ${((most.r - 1) * 100).toFixed(0).replace(/^(?!-)/, '+')}%`, width + 4);
  const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
  palette ??= quantize(data, 256);
  gif.writeFrame(applyPalette(data, palette), canvas.width, canvas.height, { palette, delay: Math.round(1000 / fps), repeat: 0 });
}
gif.finish();
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, gif.bytes());
console.log(`${out}: ${n} frames, ${fixed.model.name}: drawn ${fixed.fitness.total.toFixed(1)} (seed ${fixed.config.seed}) against evolved ${evolved.fitness.total.toFixed(1)} (seed ${evolved.config.seed}); `
  + `size ${change('size')}, mass ${change('mass')}; by length: ${Object.keys(drawn.bones).map((id) => `${id} ×${(grown.bones[id].length / drawn.bones[id].length).toFixed(2)}`).join(', ')}`);
