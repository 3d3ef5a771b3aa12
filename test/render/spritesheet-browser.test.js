// The sprite sheet in a game engine: PixiJS (its own browser bundle, from
// node_modules) in Debian's Chromium loads skelevo's atlas with
// Assets.load, as a game would, and plays it as an AnimatedSprite. The
// animation must have every frame, in order, advance and loop, and each
// frame, rendered by PixiJS's WebGL renderer, must show that frame's
// rectangle of the atlas.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { readFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { loadCanvas } from '../../lib/node/render/canvas.js';
import { prepareReplay } from '../../lib/node/render/render.js';
import { renderSpriteSheet } from '../../lib/node/render/spritesheet.js';
import { findGaitLoop } from '../../lib/gait/loop.js';
import { readEliteFile } from '../../lib/node/documents/elite-file.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';

const require = createRequire(import.meta.url);
const PIXI = join(require.resolve('pixi.js').replace(/lib[/\\].*$/, ''), 'dist', 'pixi.min.js');
const ELITE = fileURLToPath(new URL('../fixtures/elites/mudfish-natural.json', import.meta.url));
const ORIGIN = 'http://skelevo.test';
const W = 96;
const H = 72;

describeWith(['canvas', 'chromium'], 'sprite sheet in PixiJS', () => {
  let browser;
  let page;
  let atlas;
  let sheet;
  const errors = [];
  beforeAll(async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-pixi-'));
    const engine = await loadEngine('box2d-wasm');
    const replay = prepareReplay(readEliteFile(ELITE), engine);
    await renderSpriteSheet(replay, join(dir, 'walk.png'), { width: W, height: H, fps: 15, loop: findGaitLoop(replay.trajectory), animation: 'walk' });
    atlas = JSON.parse(readFileSync(join(dir, 'walk.json'), 'utf8'));
    const canvasLib = await loadCanvas();
    const img = await canvasLib.loadImage(readFileSync(join(dir, 'walk.png')));
    sheet = canvasLib.createCanvas(img.width, img.height);
    sheet.getContext('2d').drawImage(img, 0, 0);
    const files = {
      '/': ['text/html', '<!doctype html><meta charset="utf-8"><script src="/pixi.min.js"></script>'],
      '/pixi.min.js': ['text/javascript', readFileSync(PIXI)],
      '/walk.png': ['image/png', readFileSync(join(dir, 'walk.png'))],
      '/walk.json': ['application/json', readFileSync(join(dir, 'walk.json'))],
    };
    browser = await launchChromium();
    page = await browser.newPage();
    page.on('pageerror', (e) => errors.push(e.message));
    // the page's files, answered here: nothing leaves the machine
    await page.route(`${ORIGIN}/**`, (route) => {
      const f = files[new URL(route.request().url()).pathname];
      return f ? route.fulfill({ status: 200, contentType: f[0], body: f[1] }) : route.fulfill({ status: 404 });
    });
    await page.goto(`${ORIGIN}/`);
    await page.evaluate(async ({ w, h }) => {
      const app = new PIXI.Application();
      await app.init({ width: w, height: h, preference: 'webgl', backgroundAlpha: 0, antialias: false });
      const loaded = await PIXI.Assets.load('/walk.json');
      const sprite = new PIXI.AnimatedSprite(loaded.animations.walk);
      app.stage.addChild(sprite);
      Object.assign(window, { app, loaded, sprite });
    }, { w: W, h: H });
  }, 60_000);
  afterAll(async () => { await browser?.close(); });

  it('loads the atlas as a spritesheet with one texture per frame, in order, each the rectangle the JSON names', async () => {
    const textures = await page.evaluate(() => window.sprite.textures.map((t) => ({ x: t.frame.x, y: t.frame.y, w: t.frame.width, h: t.frame.height })));
    const names = atlas.animations.walk;
    expect(textures).toEqual(names.map((n) => atlas.frames[n].frame));
    expect(await page.evaluate(() => window.app.renderer.name)).toBe('webgl');
    expect(errors).toEqual([]);
  });

  it('plays: the frames advance one after another and wrap around from the last to the first', async () => {
    const seen = await page.evaluate(() => new Promise((resolve) => {
      const frames = [];
      window.sprite.animationSpeed = 0.5;
      window.sprite.onFrameChange = (f) => { frames.push(f); if (frames.length > window.sprite.totalFrames + 3) { window.sprite.stop(); resolve(frames); } };
      window.sprite.play();
    }));
    const n = atlas.animations.walk.length;
    // consecutive, modulo the frame count: every frame shown, and the loop goes round
    for (let i = 1; i < seen.length; i++) expect(seen[i]).toBe((seen[i - 1] + 1) % n);
    expect(seen).toContain(0);
    expect(seen).toContain(n - 1);
  }, 30_000);

  it('renders every frame as its rectangle of the atlas', async () => {
    const n = atlas.animations.walk.length;
    const ctx = sheet.getContext('2d');
    for (let i = 0; i < n; i++) {
      const shown = await page.evaluate((k) => {
        window.sprite.gotoAndStop(k);
        window.app.render();
        const { pixels } = window.app.renderer.extract.pixels({ target: window.app.stage, frame: new PIXI.Rectangle(0, 0, window.app.screen.width, window.app.screen.height) });
        return Array.from(pixels);
      }, i);
      const { x, y } = atlas.frames[atlas.animations.walk[i]].frame;
      const expected = ctx.getImageData(x, y, W, H).data;
      expect(shown).toHaveLength(expected.length);
      // coverage (alpha) pixel for pixel, within WebGL's rounding of premultiplied edges
      let off = 0;
      for (let k = 3; k < expected.length; k += 4) if (Math.abs(shown[k] - expected[k]) > 8) off += 1;
      expect(off).toBe(0);
      // and the creature is there: the frame is not blank
      expect(shown.filter((_, k) => k % 4 === 3 && shown[k] === 255).length).toBeGreaterThan(50);
    }
    expect(errors).toEqual([]);
  }, 60_000);
});
