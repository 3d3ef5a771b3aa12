// Rendering with node-canvas: golden images per primitive scene (compared
// with a pixel-diff tolerance), determinism, the PNG sequence, the GIF, the
// plot, and the CLI. node-canvas is an optional dependency, but in CI these
// tests always run: a missing canvas fails them rather than skipping them.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync, writeFileSync, mkdtempSync, readdirSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import pixelmatch from 'pixelmatch';
import omggif from 'omggif';
import { loadCanvas } from '../../lib/node/render/canvas.js';
import { drawFrame } from '../../lib/render/draw.js';
import { DEFAULT_STYLE } from '../../lib/render/style.js';
import { prepareReplay, renderFrames, renderPngSequence, renderGif } from '../../lib/node/render/render.js';
import { plotGenerations, goalLevelOf } from '../../lib/node/render/plot.js';
import { readGenerations } from '../../lib/node/documents/generations-file.js';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { evolve } from '../../lib/node/runs/evolve.js';
import { createEliteDocument } from '../../lib/run/elite.js';
import { SCENES } from './scenes.js';
import { describeWith, itLong } from '../support/requirements.js';
import { runSkelevo as skelevo } from '../support/cli.js';

const GOLDEN = fileURLToPath(new URL('../golden/render/', import.meta.url));
const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const W = 160;
const H = 90;
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-render-'));

/** A short run's elite document, as a file would hold it. */
async function smallElite() {
  const engine = await loadEngine('box2d-wasm');
  const model = loadPreset('mudfish');
  const run = await evolve({ model, engine, workers: 1, config: { seed: 1, generations: 3 } });
  return JSON.parse(JSON.stringify(createEliteDocument({ model, elite: run.elite, config: run.config, engine })));
}

describeWith(['canvas'], 'rendering', () => {
  let canvasLib;
  let engine;
  let eliteDoc;
  beforeAll(async () => {
    canvasLib = await loadCanvas();
    engine = await loadEngine('box2d-wasm');
    eliteDoc = await smallElite();
  });

  function draw(trajectory) {
    const c = canvasLib.createCanvas(W, H);
    const style = { ...DEFAULT_STYLE, labels: false, viewHeight: 2 };
    drawFrame(c.getContext('2d'), { trajectory, frame: 0, cameraX: 0.5, scale: H / 2, groundY: H * 0.78, width: W, height: H }, style);
    return c;
  }

  async function pixels(pngBuffer) {
    const img = await canvasLib.loadImage(pngBuffer);
    const c = canvasLib.createCanvas(img.width, img.height);
    c.getContext('2d').drawImage(img, 0, 0);
    return c.getContext('2d').getImageData(0, 0, img.width, img.height).data;
  }

  it.each(Object.keys(SCENES))('draws the "%s" scene as its golden image (within a pixel-diff tolerance)', async (name) => {
    const png = draw(SCENES[name]).toBuffer('image/png');
    const file = join(GOLDEN, `${name}.png`);
    // A missing golden fails: writing it here would compare it with itself.
    if (process.env.UPDATE_GOLDEN) writeFileSync(file, png);
    else if (!existsSync(file)) throw new Error(`missing golden image ${file} (UPDATE_GOLDEN=1 npx vitest run test/render writes it)`);
    const actual = await pixels(png);
    const expected = await pixels(readFileSync(file));
    const differing = pixelmatch(actual, expected, null, W, H, { threshold: 0.1 });
    // anti-aliasing may differ by a few pixels between cairo builds
    expect(differing).toBeLessThanOrEqual(W * H * 0.005);
  });

  it('tells the scenes apart: the golden comparison is not blind', async () => {
    const a = await pixels(draw(SCENES['head-free']).toBuffer('image/png'));
    const b = await pixels(draw(SCENES['head-contact']).toBuffer('image/png'));
    expect(pixelmatch(a, b, null, W, H, { threshold: 0.1 })).toBeGreaterThan(W * H * 0.01);
  });

  it('colours the head red while it touches the ground', () => {
    const at = (c, x, y) => [...c.getContext('2d').getImageData(x, y, 1, 1).data.slice(0, 3)];
    // head centre at world (0.5, 0.15): pixel (W/2 + 0, groundY − 0.15 × scale)
    const x = W / 2;
    const y = Math.round(H * 0.78 - 0.15 * (H / 2));
    expect(at(draw(SCENES['head-contact']), x, y)).toEqual([0xd6, 0x45, 0x45]);
  });

  it('renders the same elite to the same pixels every time', async () => {
    const replay = prepareReplay(eliteDoc, engine);
    const grab = async () => {
      const frames = [];
      for await (const { canvas } of renderFrames(replay, { width: 200, height: 120, fps: 10 })) frames.push(canvas.toBuffer('image/png'));
      return frames;
    };
    const [a, b] = [await grab(), await grab()];
    expect(a.length).toBeGreaterThan(1);
    expect(b).toEqual(a);
  });

  it('writes a complete, sortable PNG sequence, one frame per 1/fps of the replay', async () => {
    const dir = tmp();
    const replay = prepareReplay(eliteDoc, engine);
    const r = await renderPngSequence(replay, dir, { width: 160, height: 90, fps: 15, holdEnd: 0 });
    const files = readdirSync(dir);
    const lastStep = replay.trajectory.steps[replay.trajectory.frameCount - 1];
    expect(r.frames).toBe(Math.floor(lastStep / 60 * 15 + 1e-9) + 1);
    expect(files).toEqual(Array.from({ length: r.frames }, (_, i) => `frame-${String(i + 1).padStart(5, '0')}.png`));
    expect([...files].sort()).toEqual(files);
    const img = await canvasLib.loadImage(readFileSync(join(dir, files.at(-1))));
    expect([img.width, img.height]).toEqual([160, 90]);
  });

  it('writes a looping GIF that decodes to the right frame count and size, and matches the PNG frames closely', async () => {
    const dir = tmp();
    const replay = prepareReplay(eliteDoc, engine);
    const options = { width: 200, height: 112, fps: 12, holdEnd: 0.5 };
    const r = await renderGif(replay, join(dir, 'replay.gif'), options);
    const gif = new omggif.GifReader(readFileSync(join(dir, 'replay.gif')));
    expect([gif.width, gif.height, gif.numFrames()]).toEqual([200, 112, r.frames]);
    expect(gif.loopCount()).toBe(0);
    // composite the frames and compare the last with the PNG renderer's
    const rgba = new Uint8Array(200 * 112 * 4);
    for (let i = 0; i < gif.numFrames(); i++) gif.decodeAndBlitFrameRGBA(i, rgba);
    let last;
    for await (const { ctx } of renderFrames(replay, options)) last = ctx.getImageData(0, 0, 200, 112).data;
    const differing = pixelmatch(rgba, last, null, 200, 112, { threshold: 0.2 });
    expect(differing).toBeLessThan(200 * 112 * 0.02); // palette quantisation only
  });

  it("stores GIF delays that add up to the motion's duration, the rounding spread across frames", async () => {
    const dir = tmp();
    const replay = prepareReplay(eliteDoc, engine);
    const r = await renderGif(replay, join(dir, 'replay.gif'), { width: 64, height: 36, fps: 30, holdEnd: 0.5 });
    const gif = new omggif.GifReader(readFileSync(join(dir, 'replay.gif')));
    const delays = Array.from({ length: gif.numFrames() }, (_, i) => gif.frameInfo(i).delay); // centiseconds
    expect(delays).toHaveLength(r.frames);
    // 1/30 s is 3.33 cs: all 3s would play 10% fast
    expect(delays.reduce((a, b) => a + b, 0)).toBe(Math.round((r.frames * 100) / 30));
    let shown = 0;
    delays.forEach((d, i) => { shown += d; expect(Math.abs(shown - ((i + 1) * 100) / 30)).toBeLessThanOrEqual(0.5); });
  });

  it('writes the same GIF and PNG bytes on 1, 2 and 3 threads', async () => {
    const replay = prepareReplay(eliteDoc, engine);
    // 2 s held at the end: enough frames for several chunks per thread
    const options = { width: 160, height: 90, fps: 30, holdEnd: 2 };
    const gifs = [];
    const pngs = [];
    for (const threads of [1, 2, 3]) {
      const dir = tmp();
      const r = await renderGif(replay, join(dir, 'replay.gif'), { ...options, threads });
      gifs.push(readFileSync(join(dir, 'replay.gif')));
      const seq = await renderPngSequence(replay, join(dir, 'png'), { ...options, threads });
      pngs.push(seq.files.map((f) => readFileSync(f)));
      expect(r.frames).toBeGreaterThanOrEqual(3 * 16 + 1); // more than one chunk on each of 3 threads
    }
    expect(gifs[1].equals(gifs[0])).toBe(true);
    expect(gifs[2].equals(gifs[0])).toBe(true);
    expect(pngs[1]).toEqual(pngs[0]);
    expect(pngs[2]).toEqual(pngs[0]);
    // and the file is a whole GIF: every frame decodes
    const gif = new omggif.GifReader(gifs[2]);
    const rgba = new Uint8Array(160 * 90 * 4);
    for (let i = 0; i < gif.numFrames(); i++) gif.decodeAndBlitFrameRGBA(i, rgba);
    expect(gif.numFrames()).toBe(pngs[0].length);
  });

  it('skelevo render on worker threads writes what one thread writes, and exits cleanly', async () => {
    const dir = tmp();
    writeFileSync(join(dir, 'elite.json'), JSON.stringify(eliteDoc));
    const args = (threads) => ['render', 'elite.json', '--out', `out${threads}`, '--format', 'both', '--width', '160', '--height', '90', '--hold', '2', '--threads', String(threads)];
    // the threaded render in a process of its own, whose exit is what is tested; one thread here
    const threaded = spawnSync(process.execPath, [BIN, ...args(2)], { cwd: dir, encoding: 'utf8', timeout: 60_000 });
    for (const r of [threaded, await skelevo(args(1), dir)]) {
      expect(r.signal).toBeNull(); // node-canvas unloaded under cairo would be a SIGSEGV at exit
      expect(r.stderr).toBe('');
      expect(r.status).toBe(0);
    }
    expect(readFileSync(join(dir, 'out2', 'replay.gif')).equals(readFileSync(join(dir, 'out1', 'replay.gif')))).toBe(true);
    expect(readdirSync(join(dir, 'out2'))).toEqual(readdirSync(join(dir, 'out1')));
    expect(readFileSync(join(dir, 'out2', 'frame-00030.png')).equals(readFileSync(join(dir, 'out1', 'frame-00030.png')))).toBe(true);
  });

  it('refuses to render an elite whose replay does not match its recorded fitness', () => {
    const tampered = { ...eliteDoc, fitness: { ...eliteDoc.fitness, total: 1 } };
    let message;
    try { prepareReplay(tampered, engine, { file: 'x.json' }); } catch (e) { message = String(e); }
    expect(message).toMatch(/^x\.json: fitness differs from the recording, not rendering: total recorded 1, replayed /);
  });

  it('plots elite, best, mean and worst fitness to a PNG of the requested size', async () => {
    const dir = tmp();
    const file = join(dir, 'g.jsonl');
    const lines = Array.from({ length: 30 }, (_, g) => JSON.stringify({ generation: g, best: g * 3000, mean: g * 1000, worst: -5000, elite: g * 3400, goalReached: g > 25, evaluations: 19, seconds: 0.1 }));
    writeFileSync(file, `${lines.join('\n')}\n{"generation": 30, "be`); // a torn last line is dropped
    const gens = readGenerations(file);
    expect(gens).toHaveLength(30);
    await plotGenerations(gens, join(dir, 'fitness.png'), { width: 600, height: 300 });
    const img = await canvasLib.loadImage(readFileSync(join(dir, 'fitness.png')));
    expect([img.width, img.height]).toEqual([600, 300]);
    writeFileSync(file, `${lines[0]}\nnot json\n${lines[1]}\n`);
    expect(() => readGenerations(file)).toThrow(/line 2 is not valid JSON/);
  });

  it('skelevo render and plot write their files; a tampered elite exits 1 and writes nothing', async () => {
    const dir = tmp();
    writeFileSync(join(dir, 'elite.json'), JSON.stringify(eliteDoc));
    const ok = await skelevo(['render', 'elite.json', '--out', 'out', '--format', 'both', '--width', '160', '--height', '90', '--fps', '10'], dir);
    expect(ok.stderr).toBe('');
    expect(ok.status).toBe(0);
    const files = readdirSync(join(dir, 'out'));
    expect(files).toContain('replay.gif');
    expect(files).toContain('frame-00001.png');

    writeFileSync(join(dir, 'bad.json'), JSON.stringify({ ...eliteDoc, fitness: { ...eliteDoc.fitness, total: 1 } }));
    const bad = await skelevo(['render', 'bad.json', '--out', 'out2'], dir);
    expect(bad.status).toBe(1);
    expect(bad.stderr).toMatch(/^skelevo: bad\.json: fitness differs from the recording, not rendering/);
    expect(existsSync(join(dir, 'out2'))).toBe(false);

    const usage = await skelevo(['render', 'elite.json', '--out', 'o', '--format', 'jpeg'], dir);
    expect(usage.status).toBe(2);
    expect(usage.stderr).toMatch(/^skelevo: --format: expected one of png, gif, both, svg, spritesheet, found /);

    const run = await skelevo(['evolve', '--generations', '4', '--out', 'run', '--workers', '1', '--quiet'], dir);
    expect(run.status).toBe(0);
    const plot = await skelevo(['plot', 'run/generations.jsonl', '--out', 'plot/fitness.png', '--width', '300', '--height', '200'], dir);
    expect(plot.stderr).toBe('');
    expect(plot.status).toBe(0);
    expect(plot.stdout).toBe('wrote plot/fitness.png (4 generations)\n');
    const png = readFileSync(join(dir, 'plot', 'fitness.png'));
    expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
    expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([300, 200]);
  });

  it('marks the goal at the level the run scores a head on the goal line (its fitnessWeights.goal)', async () => {
    const dir = tmp();
    const run = await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine, outDir: join(dir, 'run'), config: { generations: 2, fitnessWeights: { goal: 2500 } } }), workers: 1 });
    expect(goalLevelOf(run.files.generations)).toBe(2500);
    writeFileSync(join(dir, 'loose.jsonl'), readFileSync(run.files.generations));
    expect(goalLevelOf(join(dir, 'loose.jsonl'))).toBe(100000); // no config.json beside it: the default
  });

  itLong('renders GIFs during a run with --render-every, at most every k generations, and the final elite', async () => {
    const dir = tmp();
    const ok = await skelevo(['evolve', '--generations', '6', '--render-every', '3', '--out', 'run', '--workers', '1', '--quiet'], dir);
    expect(ok.status).toBe(0);
    const gifs = readdirSync(join(dir, 'run', 'renders'));
    expect(gifs.length).toBeGreaterThanOrEqual(1);
    expect(gifs.every((f) => /^generation-\d{5}\.gif$/.test(f))).toBe(true);
    const generations = gifs.map((f) => Number(f.slice(11, 16)));
    // at most one render every 3 generations during the run, and the final elite at its end
    for (let i = 1; i < generations.length - 1; i++) expect(generations[i] - generations[i - 1]).toBeGreaterThanOrEqual(3);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(generations.at(-1)).toBe(elite.generation);
    const gif = new omggif.GifReader(readFileSync(join(dir, 'run', 'renders', gifs.at(-1))));
    expect([gif.width, gif.height]).toEqual([480, 270]);
  });
});

// Needs no node-canvas: it hides the package to see what a machine without it says.
describe('rendering without node-canvas', () => {
  it('says how to install node-canvas, and to run skelevo doctor, in one line with exit code 1, when it is missing', async () => {
    const hook = fileURLToPath(new URL('../fixtures/hide-canvas.js', import.meta.url));
    const dir = tmp();
    writeFileSync(join(dir, 'elite.json'), JSON.stringify(await smallElite()));
    const r = spawnSync(process.execPath, ['--import', hook, BIN, 'render', 'elite.json', '--out', 'out'], { cwd: dir, encoding: 'utf8' });
    expect(r.status).toBe(1);
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
    expect(r.stderr).toMatch(/rendering needs node-canvas.*apt-get install libcairo2-dev libpango1\.0-dev libjpeg-dev libgif-dev librsvg2-dev.*npm ci.*"skelevo doctor"/);
  });

  it('refuses evolve --render-every before generation 0, leaving no run behind', () => {
    const hook = fileURLToPath(new URL('../fixtures/hide-canvas.js', import.meta.url));
    const dir = tmp();
    const r = spawnSync(process.execPath, ['--import', hook, BIN, 'evolve', '--generations', '50', '--render-every', '5', '--out', 'run', '--workers', '1', '--quiet'], { cwd: dir, encoding: 'utf8' });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/^skelevo: canvas: rendering needs node-canvas/);
    expect(existsSync(join(dir, 'run'))).toBe(false);
  });
});
