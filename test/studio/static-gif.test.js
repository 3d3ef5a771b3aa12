// The static page's "download GIF" (studio/local/gif-worker.js) against
// `skelevo render` of the same elite: the same frame plan, so the same frame
// count, delays, size and loop; the pixels come from two canvas
// implementations (Chromium's and node-canvas's cairo), so they are compared
// for closeness, not equality.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import omggif from 'omggif';
import pixelmatch from 'pixelmatch';
import { buildSite } from '../../scripts/build-site.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { serveStatic } from '../support/static-server.js';
import { STUDIO_GIF } from '../../lib/render/gif.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const cli = (...args) => {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
  expect(r.status, r.stderr).toBe(0);
};

/**
 * Runs `body` in the page with the page's own API (studio/api.js) as `api` and `arg`: as text, since the
 * test runner would rewrite an import() in a function's source.
 */
const withApi = (page, body, arg) => page.evaluate(`(async (arg) => {
  const { localApi } = await import('./studio/api.js');
  const api = await localApi();
  ${body}
})(${JSON.stringify(arg)})`);

/** What a GIF's frames say of its timing and size, and each frame composited, as a player shows it. */
function decode(bytes) {
  const gif = new omggif.GifReader(bytes);
  const rgba = new Uint8Array(gif.width * gif.height * 4);
  const frames = [];
  for (let i = 0; i < gif.numFrames(); i++) {
    gif.decodeAndBlitFrameRGBA(i, rgba);
    frames.push(rgba.slice());
  }
  return { width: gif.width, height: gif.height, loop: gif.loopCount(), delays: frames.map((_, i) => gif.frameInfo(i).delay), frames };
}

describeWith(['chromium'], 'the static page\'s GIF', () => {
  let dir;
  let site;
  let browser;
  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'skelevo-site-gif-'));
    buildSite({ out: join(dir, 'site') });
    site = await serveStatic(join(dir, 'site'));
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await site?.close(); if (dir) rmSync(dir, { recursive: true, force: true }); });

  it('has the frame count, delays, size and loop of `skelevo render` of the same elite, and close pixels', async () => {
    // the default settings: their code calls no Math function the page and Node round apart, so the page replays the CLI's elite exactly
    cli('evolve', '--preset', 'mudfish', '--generations', '2', '--population', '6', '--seed', '1', '--out', join(dir, 'run'), '--quiet');
    const { width, height, fps } = STUDIO_GIF;
    cli('render', join(dir, 'run', 'elite.json'), '--out', join(dir, 'render'), '--width', String(width), '--height', String(height), '--fps', String(fps));
    const theirs = decode(readFileSync(join(dir, 'render', 'replay.gif')));

    const page = await (await browser.newContext()).newPage();
    await page.goto(site.url);
    await page.waitForFunction(() => window.studio?.ready);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    const got = await withApi(page, `
      const capabilities = await api.request('/api/capabilities');
      const blob = await api.request('/api/gif', { elite: arg });
      const bytes = new Uint8Array(await blob.arrayBuffer());
      let text = '';
      for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return { capabilities, type: blob.type, base64: btoa(text) };`, elite);
    expect(got.capabilities.gif.available).toBe(true);
    expect(got.type).toBe('image/gif');
    const ours = decode(Buffer.from(got.base64, 'base64'));

    expect({ width: ours.width, height: ours.height, loop: ours.loop, frames: ours.frames.length }).toEqual({ width, height, loop: 0, frames: theirs.frames.length });
    expect(ours.delays).toEqual(theirs.delays);
    // the two canvases anti-alias and set text apart; the drawing is the same shapes in the same places
    const differing = ours.frames.map((f, i) => pixelmatch(f, theirs.frames[i], null, width, height, { threshold: 0.2 }));
    expect(Math.max(...differing)).toBeLessThan(width * height * 0.03);
    console.log(`page GIF vs skelevo render: ${ours.frames.length} frames, delays ${[...new Set(ours.delays)].join('/')} cs; pixels differing per frame (pixelmatch 0.2): median ${differing.sort((a, b) => a - b)[differing.length >> 1]}, most ${differing.at(-1)} of ${width * height}`);
  }, 120_000);

  it('refuses an elite whose replay does not score what it records, in one line naming the term', async () => {
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    elite.fitness.total += 1;
    const page = await (await browser.newContext()).newPage();
    await page.goto(site.url);
    await page.waitForFunction(() => window.studio?.ready);
    const error = await withApi(page, `
      try { await api.request('/api/gif', { elite: arg }); return null; } catch (e) { return e.message; }`, elite);
    expect(error).toMatch(/total/);
    expect(error).not.toMatch(/\n/);
  }, 60_000);
});
