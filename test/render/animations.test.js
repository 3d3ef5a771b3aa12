// Animation outputs, each decoded and checked: the gait loop's GIF (its last
// frame leads into its first), the sprite sheet (a PNG atlas whose JSON hash
// names every frame's rectangle), SVG frames, and the evolution film (every
// improved elite of a run, in order). Every one is written twice, or on 1
// and 2 threads, and must come out byte for byte the same.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync, mkdtempSync, readdirSync, existsSync, rmSync, cpSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import pixelmatch from 'pixelmatch';
import omggif from 'omggif';
import { loadCanvas } from '../../lib/node/render/canvas.js';
import { prepareReplay, renderGif, renderSvgSequence } from '../../lib/node/render/render.js';
import { drawFrames, framePlan, overlayLines } from '../../lib/node/render/render-chunks.js';
import { renderSpriteSheet, SPRITE_STYLE } from '../../lib/node/render/spritesheet.js';
import { renderFilm } from '../../lib/node/render/film.js';
import { readRunElites } from '../../lib/node/documents/run-elites.js';
import { findGaitLoop, loopCentiseconds } from '../../lib/gait/loop.js';
import { readEliteFile } from '../../lib/node/documents/elite-file.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { describeWith, itLong } from '../support/requirements.js';
import { runSkelevo as skelevo } from '../support/cli.js';

const fixture = (name) => fileURLToPath(new URL(`../fixtures/elites/${name}.json`, import.meta.url));
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-animations-'));

/** Every frame of a GIF, decoded to RGBA. */
function decodeGif(bytes) {
  const reader = new omggif.GifReader(bytes);
  const frames = [];
  const px = new Uint8ClampedArray(reader.width * reader.height * 4);
  for (let i = 0; i < reader.numFrames(); i++) {
    reader.decodeAndBlitFrameRGBA(i, px);
    frames.push(px.slice());
  }
  const delays = frames.map((_, i) => reader.frameInfo(i).delay);
  return { width: reader.width, height: reader.height, frames, delay: delays[0], delays };
}

describeWith(['canvas'], 'animation outputs', () => {
  let canvasLib;
  let engine;
  let walker; // the natural mudfish: it walks in a steady cycle
  let loop;
  beforeAll(async () => {
    canvasLib = await loadCanvas();
    engine = await loadEngine('box2d-wasm');
    walker = prepareReplay(readEliteFile(fixture('mudfish-natural')), engine);
    loop = findGaitLoop(walker.trajectory);
  });

  const rgba = (canvas) => canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  async function pngPixels(buffer) {
    const img = await canvasLib.loadImage(buffer);
    const c = canvasLib.createCanvas(img.width, img.height);
    c.getContext('2d').drawImage(img, 0, 0);
    return { width: img.width, height: img.height, data: rgba(c), canvas: c };
  }

  describe('gait loop', () => {
    const options = { width: 240, height: 135, fps: 30 };

    it('writes one pass of the loop as a GIF whose last frame leads into its first as well as any two frames follow each other', async () => {
      const dir = tmp();
      const r = await renderGif(walker, join(dir, 'loop.gif'), { ...options, loop, threads: 1 });
      // floor: no frame shorter than 1/fps, over the loop's played length (whole centiseconds)
      expect(r.frames).toBe(Math.floor((loopCentiseconds(loop) * 30) / 100));
      const gif = decodeGif(readFileSync(join(dir, 'loop.gif')));
      expect(gif.frames).toHaveLength(r.frames);
      expect([gif.width, gif.height]).toEqual([240, 135]);
      // one pass plays in the loop's own time, to the centisecond (not frames × 3 cs)
      expect(gif.delays.reduce((a, b) => a + b, 0)).toBe(loopCentiseconds(loop));
      const diff = (a, b) => pixelmatch(a, b, null, gif.width, gif.height, { threshold: 0.1 });
      const steps = gif.frames.slice(1).map((f, i) => diff(gif.frames[i], f));
      const seam = diff(gif.frames.at(-1), gif.frames[0]);
      // the jump from the last frame back to the first is no bigger than an ordinary frame-to-frame change
      expect(seam).toBeLessThanOrEqual(Math.max(...steps));
      expect(seam).toBeGreaterThan(0); // and the comparison sees motion at all
    });

    it('draws the pose after the loop\'s last frame (the pose it returns to) within a few pixels of its first frame', () => {
      // the loop's frame 0, and the recorded frame one whole pass later, each drawn with the camera at the torso's mean progress
      const [first] = [...drawFrames(canvasLib, walker, { ...options, loop }, 0, 1)].map((f) => rgba(f.canvas).slice());
      const after = { ...loop, startFrame: loop.startFrame + loop.length, cameraStart: loop.cameraStart + loop.progress };
      const [back] = [...drawFrames(canvasLib, walker, { ...options, loop: after }, 0, 1)].map((f) => rgba(f.canvas).slice());
      const differing = pixelmatch(first, back, null, 240, 135, { threshold: 0.1 });
      expect(differing).toBeLessThan(240 * 135 * 0.002);
    });

    it('is the same GIF on 1 and 2 threads, and every time', async () => {
      const dir = tmp();
      await renderGif(walker, join(dir, 'a.gif'), { ...options, loop, threads: 1 });
      await renderGif(walker, join(dir, 'b.gif'), { ...options, loop, threads: 2 });
      await renderGif(walker, join(dir, 'c.gif'), { ...options, loop, threads: 1 });
      const a = readFileSync(join(dir, 'a.gif'));
      expect(readFileSync(join(dir, 'b.gif')).equals(a)).toBe(true);
      expect(readFileSync(join(dir, 'c.gif')).equals(a)).toBe(true);
    });
  });

  describe('sprite sheet', () => {
    it('packs every loop frame into one transparent PNG whose TexturePacker JSON hash names each frame\'s rectangle', async () => {
      const dir = tmp();
      const r = await renderSpriteSheet(walker, join(dir, 'walk.png'), { width: 96, height: 64, fps: 15, loop, columns: 4 });
      const atlas = JSON.parse(readFileSync(join(dir, 'walk.json'), 'utf8'));
      const names = Object.keys(atlas.frames);
      expect(names).toHaveLength(Math.floor((loopCentiseconds(loop) * 15) / 100));
      expect(r.frames).toBe(names.length);
      expect(atlas.meta.image).toBe('walk.png');
      expect(atlas.meta.size).toEqual({ w: 4 * 96, h: Math.ceil(names.length / 4) * 64 });
      expect(atlas.animations[walker.name]).toEqual(names);
      names.forEach((name, i) => {
        expect(atlas.frames[name]).toEqual({
          frame: { x: (i % 4) * 96, y: Math.floor(i / 4) * 64, w: 96, h: 64 }, rotated: false, trimmed: false,
          spriteSourceSize: { x: 0, y: 0, w: 96, h: 64 }, sourceSize: { w: 96, h: 64 }, duration: expect.any(Number),
        });
      });
      // whole ms, evenly spread, adding up to the loop's played length
      const ms = names.map((name) => atlas.frames[name].duration);
      expect(ms.reduce((a, b) => a + b, 0)).toBe(loopCentiseconds(loop) * 10);
      expect(Math.max(...ms) - Math.min(...ms)).toBeLessThanOrEqual(1);
      const png = await pngPixels(readFileSync(join(dir, 'walk.png')));
      expect([png.width, png.height]).toEqual([atlas.meta.size.w, atlas.meta.size.h]);
      // each rectangle holds that frame as drawn alone (the creature on transparency)
      const drawn = [];
      for (const f of drawFrames(canvasLib, walker, { width: 96, height: 64, fps: 15, loop, style: SPRITE_STYLE })) drawn.push(rgba(f.canvas).slice());
      for (const i of [0, 3, names.length - 1]) {
        const { x, y } = atlas.frames[names[i]].frame;
        const cut = png.canvas.getContext('2d').getImageData(x, y, 96, 64).data;
        // Alpha exactly; colour where the pixel is mostly opaque (the colour of a nearly transparent
        // edge pixel rounds differently through PNG's unpremultiplied alpha).
        let worst = 0;
        for (let k = 0; k < cut.length; k += 4) {
          worst = Math.max(worst, Math.abs(cut[k + 3] - drawn[i][k + 3]));
          if (cut[k + 3] >= 128) for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(cut[k + c] - drawn[i][k + c]) > 2 ? 255 : 0);
        }
        expect(worst).toBe(0);
      }
      // transparent where there is no creature, opaque somewhere
      expect(png.data[3]).toBe(0);
      expect(Math.max(...png.data.filter((_, k) => k % 4 === 3))).toBe(255);
    });

    it('holds the whole creature in every frame: no creature pixel touches a frame\'s edge', async () => {
      // the whole replay at 128 px, which framing by the first pose cut in 10 of its 82 frames
      const dir = tmp();
      const side = 128;
      await renderSpriteSheet(walker, join(dir, 'sheet.png'), { width: side, height: side, fps: 10 });
      const atlas = JSON.parse(readFileSync(join(dir, 'sheet.json'), 'utf8'));
      const png = await pngPixels(readFileSync(join(dir, 'sheet.png')));
      const alpha = (x, y) => png.data[(y * png.width + x) * 4 + 3];
      const touching = Object.values(atlas.frames).filter(({ frame: f }) => {
        for (let k = 0; k < side; k++) {
          if (alpha(f.x + k, f.y) || alpha(f.x + k, f.y + side - 1) || alpha(f.x, f.y + k) || alpha(f.x + side - 1, f.y + k)) return true;
        }
        return false;
      });
      expect(Object.keys(atlas.frames).length).toBeGreaterThan(10);
      expect(touching).toEqual([]);
      // and the fit is close: the creature spans most of the frame's width or height somewhere
      let [x0, x1, y0, y1] = [side, -1, side, -1];
      const { frame: f } = atlas.frames[Object.keys(atlas.frames)[0]];
      for (const { frame: g } of Object.values(atlas.frames)) {
        for (let y = 0; y < side; y++) for (let x = 0; x < side; x++) {
          if (alpha(g.x + x, g.y + y)) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
        }
      }
      expect(f.w).toBe(side);
      expect(Math.max(x1 - x0, y1 - y0)).toBeGreaterThan(side * 0.8);
    });

    it('writes the same bytes every time; --opaque draws the scenery', async () => {
      const dir = tmp();
      const o = { width: 64, height: 48, fps: 10, loop };
      await renderSpriteSheet(walker, join(dir, 'a.png'), o);
      await renderSpriteSheet(walker, join(dir, 'b.png'), o);
      expect(readFileSync(join(dir, 'b.png')).equals(readFileSync(join(dir, 'a.png')))).toBe(true);
      expect(readFileSync(join(dir, 'b.json'), 'utf8').replace(/"b\.png"/, '"a.png"')).toBe(readFileSync(join(dir, 'a.json'), 'utf8'));
      await renderSpriteSheet(walker, join(dir, 'opaque.png'), { ...o, transparent: false });
      const png = await pngPixels(readFileSync(join(dir, 'opaque.png')));
      expect(png.data[3]).toBe(255);
    });

    it('refuses an atlas beyond 8192 px a side, naming what to change', async () => {
      await expect(renderSpriteSheet(walker, join(tmp(), 's.png'), { width: 1024, height: 1024, columns: 9, fps: 30 }))
        .rejects.toThrow(/over 8192 px a side/);
    });
  });

  describe('replay overlay', () => {
    it('says on the last frame that the goal was reached, and when', async () => {
      const t = walker.trajectory;
      const o = { width: 200, height: 112, fps: 10, holdEnd: 0.2, threads: 1 };
      const { plan } = framePlan(walker, o);
      // the last frame shows the last recorded pose: where the goal was reached
      expect(plan.recordedFrame(plan.frameCount - 1)).toBe(t.frameCount - 1);
      const at = (t.steps[t.frameCount - 1] * t.timeStep).toFixed(2);
      const lines = overlayLines(walker, undefined, t.frameCount - 1);
      expect(lines.at(-1)).toBe(`goal reached at ${at} s`);
      expect(overlayLines(walker, undefined, 0).at(-1)).toMatch(/^to goal \d+\.\d\d m$/);
      // and the GIF's last frame is drawn with it: the same pixels as a replay labelled so, unlike one labelled "to goal"
      const dir = tmp();
      const lastFrame = async (replay, name) => {
        await renderGif(replay, join(dir, name), o);
        return decodeGif(readFileSync(join(dir, name))).frames.at(-1);
      };
      const got = await lastFrame(walker, 'a.gif');
      const said = await lastFrame({ ...walker, label: lines.slice(1) }, 'b.gif');
      const short = await lastFrame({ ...walker, label: [...lines.slice(1, -1), 'to goal 0.03 m'] }, 'c.gif');
      expect(pixelmatch(got, said, null, o.width, o.height, { threshold: 0 })).toBe(0);
      expect(pixelmatch(got, short, null, o.width, o.height, { threshold: 0 })).toBeGreaterThan(20);
    });
  });

  describe('SVG frames', () => {
    it('writes vector frames that decode at their size, the same bytes every time', async () => {
      const [a, b] = [tmp(), tmp()];
      const o = { width: 200, height: 120, fps: 10, loop };
      const r = await renderSvgSequence(walker, a, o);
      await renderSvgSequence(walker, b, o);
      expect(r.frames).toBe(Math.floor((loopCentiseconds(loop) * 10) / 100));
      expect(readdirSync(a)).toEqual(r.files.map((f) => f.slice(a.length + 1)));
      for (const f of readdirSync(a)) expect(readFileSync(join(b, f)).equals(readFileSync(join(a, f)))).toBe(true);
      const text = readFileSync(r.files[0], 'utf8');
      expect(text).toMatch(/^<\?xml[^]*<svg[^>]* viewBox="0 0 200 120"/);
      const img = await canvasLib.loadImage(readFileSync(r.files[0]));
      expect([img.width, img.height]).toEqual([200, 120]);
      // rasterised (by librsvg) it is the picture the PNG renderer draws
      const c = canvasLib.createCanvas(200, 120);
      c.getContext('2d').drawImage(img, 0, 0);
      const [first] = [...drawFrames(canvasLib, walker, o, 0, 1)].map((f) => rgba(f.canvas).slice());
      // (within 3% of the pixels: librsvg and cairo anti-alias text a little differently)
      expect(pixelmatch(rgba(c), first, null, 200, 120, { threshold: 0.1 })).toBeLessThan(200 * 120 * 0.03);
      // and at 4× it is as sharp as a frame drawn at that size: no pixel blocks (a 4× PNG would hold 4×4 blocks)
      const big = canvasLib.createCanvas(800, 480);
      big.getContext('2d').drawImage(img, 0, 0, 800, 480);
      const px = rgba(big);
      let blocky = 0;
      let edges = 0;
      for (let y = 0; y < 480; y += 4) for (let x = 0; x + 4 < 800; x += 4) {
        const k = (y * 800 + x) * 4;
        if (px[k] !== px[k + 16]) { edges += 1; if (px[k] === px[k + 4] && px[k] === px[k + 12]) blocky += 1; }
      }
      expect(edges).toBeGreaterThan(0);
      expect(blocky / edges).toBeLessThan(0.9);
    });
  });

  describe('evolution film', () => {
    let dir;
    beforeAll(async () => {
      dir = tmp();
      await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), config: { seed: 1, generations: 12 }, outDir: join(dir, 'run') }), workers: 1 });
    });

    it('keeps every improved elite of a run, in order, each replaying to its recorded fitness', () => {
      const gens = readFileSync(join(dir, 'run', 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
      const { elites, complete } = readRunElites(join(dir, 'run'));
      expect(complete).toBe(true);
      // an elite improves where the run's elite fitness rises
      const improved = gens.filter((g, i) => i === 0 || g.elite !== gens[i - 1].elite).map((g) => g.generation);
      expect(elites.map((e) => e.generation)).toEqual(improved);
      expect(elites.at(-1).chromosome).toEqual(readEliteFile(join(dir, 'run', 'elite.json')).chromosome);
    });

    it('films them into one GIF, each labelled, with the frames of every elite, the same on 1 and 2 threads', async () => {
      const { elites } = readRunElites(join(dir, 'run'));
      const o = { width: 160, height: 90, fps: 10, seconds: 1.5, holdEnd: 0.2 };
      const r1 = await renderFilm(elites, engine, join(dir, 'f1.gif'), { ...o, threads: 1 });
      const r2 = await renderFilm(elites, engine, join(dir, 'f2.gif'), { ...o, threads: 2 });
      expect(readFileSync(join(dir, 'f2.gif')).equals(readFileSync(join(dir, 'f1.gif')))).toBe(true);
      expect(r2).toEqual(r1);
      expect(r1.elites).toBe(elites.length);
      const gif = decodeGif(readFileSync(join(dir, 'f1.gif')));
      // 1.5 s at 10 fps is 16 frames an elite (fewer for one that ends sooner), plus 2 held
      expect(gif.frames.length).toBe(r1.frames);
      expect(r1.frames).toBeLessThanOrEqual(elites.length * 18);
      expect(r1.frames).toBeGreaterThan((elites.length - 1) * 3);
    });

    it('films a run from before elites.jsonl as its last elite, and says so from the CLI', async () => {
      const old = join(dir, 'old');
      cpSync(join(dir, 'run'), old, { recursive: true });
      rmSync(join(old, 'elites.jsonl'));
      expect(readRunElites(old)).toMatchObject({ complete: false, elites: [{ generation: readEliteFile(join(old, 'elite.json')).generation }] });
      const r = await skelevo(['render', old, '--film', '--out', join(dir, 'oldfilm'), '--width', '80', '--height', '48', '--fps', '5']);
      expect(r.status).toBe(0);
      expect(r.stderr).toMatch(/^note: .* holds no elites\.jsonl/);
      expect(r.stdout).toMatch(/wrote .*film\.gif \(1 elites,/);
    });
  });

  describe('the CLI', () => {
    it('render --loop on a run directory reports the seam error; plot takes the directory too', async () => {
      const dir = tmp();
      const run = join(dir, 'run');
      cpSync(fixture('mudfish-natural'), join(dir, 'elite.json'));
      const r = await skelevo(['render', join(dir, 'elite.json'), '--loop', '--out', join(dir, 'out'), '--width', '160', '--height', '90', '--fps', '10']);
      expect(r.stderr).toBe('');
      expect(r.status).toBe(0);
      expect(r.stdout).toMatch(/^gait loop: frames \d+–\d+ of the replay .* seam pose error [\d.]+ mm = [\d.]+% of the creature's size \([\d.]+% with the motion through the seam, tolerance 5.0%\)\n/);
      expect(existsSync(join(dir, 'out', 'loop.gif'))).toBe(true);
      const sheet = await skelevo(['render', join(dir, 'elite.json'), '--loop', '--format', 'spritesheet', '--width', '64', '--height', '64', '--fps', '10', '--out', join(dir, 'sheet')]);
      expect(sheet.status).toBe(0);
      expect(JSON.parse(readFileSync(join(dir, 'sheet', 'spritesheet.json'), 'utf8')).meta.image).toBe('spritesheet.png');
      const ev = await skelevo(['evolve', '--generations', '3', '--out', run, '--workers', '1', '--quiet']);
      expect(ev.status).toBe(0);
      const plot = await skelevo(['plot', run, '--out', join(dir, 'plot.png'), '--width', '300', '--height', '200']);
      expect(plot.stdout).toBe(`wrote ${join(dir, 'plot.png')} (3 generations)\n`);
      const render = await skelevo(['render', run, '--out', join(dir, 'r'), '--width', '80', '--height', '48', '--fps', '5']);
      expect(render.status).toBe(0);
      expect(existsSync(join(dir, 'r', 'replay.gif'))).toBe(true);
    });

    itLong('export-animation writes skelevo\'s keyframe JSON and Spine\'s, the same bytes every time', async () => {
      const dir = tmp();
      const run = (out) => skelevo(['export-animation', fixture('mudfish-natural'), '--loop', '--rotation-tolerance', '0.5', '--position-tolerance', '0.005', '--out', join(dir, out)]);
      const r = await run('a');
      expect(r.stderr).toBe('');
      expect(r.status).toBe(0);
      expect(r.stdout).toMatch(/\nwrote .*animation\.json and .*animation\.spine\.json \(5 bones, \d+ frames over [\d.]+ s; \d+ keys, \d+ Spine keys\)\n$/);
      await run('b');
      for (const f of ['animation.json', 'animation.spine.json']) expect(readFileSync(join(dir, 'b', f), 'utf8')).toBe(readFileSync(join(dir, 'a', f), 'utf8'));
      const doc = JSON.parse(readFileSync(join(dir, 'a', 'animation.json'), 'utf8'));
      expect(doc).toMatchObject({ format: 'skelevo-animation', version: 1, tolerance: { position: 0.005 } });
      expect(Object.keys(JSON.parse(readFileSync(join(dir, 'a', 'animation.spine.json'), 'utf8')).animations)).toEqual(['walk']);
    });

    it('render --transparent writes PNG frames of the creature alone; --format svg writes SVG frames; a GIF cannot be transparent', async () => {
      const dir = tmp();
      const args = (format, out, ...more) => ['render', fixture('mudfish-natural'), '--loop', '--format', format, '--width', '80', '--height', '60', '--fps', '5', '--out', join(dir, out), ...more];
      const png = await skelevo(args('png', 'png', '--transparent'));
      expect(png.status).toBe(0);
      const frame = await pngPixels(readFileSync(join(dir, 'png', 'frame-00001.png')));
      expect(frame.data[3]).toBe(0); // the corner: no sky
      expect(Math.max(...frame.data.filter((_, k) => k % 4 === 3))).toBe(255); // the creature
      const svg = await skelevo(args('svg', 'svg'));
      expect(svg.status).toBe(0);
      expect(svg.stdout).toMatch(/wrote \d+ frames to .*frame-00001\.svg/);
      expect(readdirSync(join(dir, 'svg')).every((f) => /^frame-\d{5}\.svg$/.test(f))).toBe(true);
      const gif = await skelevo(args('gif', 'gif', '--transparent'));
      expect(gif.status).toBe(2);
      expect(gif.stderr).toMatch(/^skelevo: --transparent: a GIF cannot be transparent/);
      // the two words mean the same for every format; only which is the default is the format's
      const opaque = await skelevo(args('png', 'opaque', '--opaque'));
      expect(opaque.status).toBe(0);
      expect((await pngPixels(readFileSync(join(dir, 'opaque', 'frame-00001.png')))).data[3]).toBe(255); // the sky
      const sheet = await skelevo(args('spritesheet', 'sheet', '--transparent'));
      expect(sheet.status).toBe(0);
      expect((await pngPixels(readFileSync(join(dir, 'sheet', 'spritesheet.png')))).data[3]).toBe(0);
      const both = await skelevo(args('png', 'both', '--transparent', '--opaque'));
      expect([both.status, both.stderr.split('\n')[0]]).toEqual([2, 'skelevo: --transparent: cannot be combined with --opaque']);
    });

    it('render --loop of a creature that falls exits 2 with one line naming the file, and writes nothing', async () => {
      const dir = tmp();
      const r = await skelevo(['render', fixture('human-natural'), '--loop', '--out', join(dir, 'out')]);
      expect(r.status).toBe(2);
      expect(r.stderr.trim().split('\n')).toHaveLength(1);
      expect(r.stderr).toMatch(/^skelevo: .*human-natural\.json: no gait cycle: /);
      expect(existsSync(join(dir, 'out'))).toBe(false);
    });

    it('refuses a directory that holds no run, and flags that do not go together', async () => {
      const dir = tmp();
      const r = await skelevo(['render', dir, '--out', join(dir, 'o')]);
      expect(r.status).toBe(2);
      expect(r.stderr).toMatch(/holds no elite\.json: is it a run directory\?/);
      const both = await skelevo(['render', dir, '--film', '--loop', '--out', join(dir, 'o')]);
      expect(both.stderr).toMatch(/--loop: cannot be combined with --film/);
    });
  });
});
