// One gait loop, one length: the CLI's report, the GIF's delays, the sprite
// atlas's frame durations and the Spine file's animation all state the same
// time for one pass, to the centisecond and exactly (issue 34: they said
// 0.733, 0.72, 0.726 and 0.717 s of one loop). And a GIF's frame rate is one
// browsers play as written: every delay 2 cs or more, faster rates refused.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync, mkdtempSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import omggif from 'omggif';
import { prepareReplay, renderGif } from '../../lib/node/render/render.js';
import { renderFilm } from '../../lib/node/render/film.js';
import { findGaitLoop, loopCentiseconds } from '../../lib/gait/loop.js';
import { readEliteFile } from '../../lib/node/documents/elite-file.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { ConfigError } from '../../lib/support/errors.js';
import { describeWith } from '../support/requirements.js';
import { runSkelevo } from '../support/cli.js';

const ELITE = fileURLToPath(new URL('../fixtures/elites/mudfish-natural.json', import.meta.url));
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-loop-length-'));
const skelevo = (...args) => runSkelevo(args);

const gifDelays = (file) => {
  const reader = new omggif.GifReader(readFileSync(file));
  return Array.from({ length: reader.numFrames() }, (_, i) => reader.frameInfo(i).delay);
};
const sum = (xs) => xs.reduce((a, b) => a + b, 0);

describeWith(['canvas'], 'one loop, one length in every output', () => {
  // the mudfish's loop past the goal is 548 steps, 9.1333 s: not a whole number of centiseconds, nor of 1/30 s frames
  const dir = tmp();
  const runs = {};
  beforeAll(async () => {
    runs.gif = await skelevo('render', ELITE, '--loop', '--width', '48', '--height', '27', '--out', join(dir, 'gif'));
    runs.sheet = await skelevo('render', ELITE, '--loop', '--format', 'spritesheet', '--width', '24', '--height', '24', '--out', join(dir, 'sheet'));
    runs.spine = await skelevo('export-animation', ELITE, '--loop', '--out', join(dir, 'spine'));
  });

  it('states the same length in the log, the GIF, the sprite atlas and the Spine file, exactly', () => {
    for (const r of Object.values(runs)) expect([r.status, r.stderr]).toEqual([0, '']);
    const logged = runs.gif.stdout.match(/one pass (\d+\.\d\d) s in every output \(its (\d+) steps last ([\d.]+) s: rounded to whole centiseconds\)/);
    expect(logged).not.toBeNull();
    const cs = Math.round(Number(logged[1]) * 100);
    // the recorded length is not a round number, so the test sees the rounding
    expect(Number(logged[3]) * 100).not.toBe(cs);
    expect(runs.sheet.stdout).toContain(`one pass ${logged[1]} s in every output`);
    expect(runs.spine.stdout).toContain(`one pass ${logged[1]} s in every output`);

    // the GIF: its delays, in centiseconds
    expect(sum(gifDelays(join(dir, 'gif', 'loop.gif')))).toBe(cs);
    // the atlas: its frames' durations, in ms, and the length it names
    const atlas = JSON.parse(readFileSync(join(dir, 'sheet', 'spritesheet.json'), 'utf8'));
    expect(sum(Object.values(atlas.frames).map((f) => f.duration))).toBe(cs * 10);
    expect(atlas.meta.loop.duration).toBe(cs / 100);
    // played at meta.fps, its frames last the loop's length too
    expect(Object.keys(atlas.frames).length / atlas.meta.fps).toBeCloseTo(cs / 100, 9);
    // the Spine file: the last key of every timeline, as Spine takes an animation's duration
    const spine = JSON.parse(readFileSync(join(dir, 'spine', 'animation.spine.json'), 'utf8'));
    const ends = Object.values(spine.animations.walk.bones).flatMap((t) => [t.rotate.at(-1).time, t.translate.at(-1).time]);
    expect(Math.max(...ends)).toBe(cs / 100);
    // and skelevo's own keyframes
    const doc = JSON.parse(readFileSync(join(dir, 'spine', 'animation.json'), 'utf8'));
    expect(doc.duration).toBe(cs / 100);
    expect(doc.bones[0].keys.time.at(-1)).toBe(cs / 100);
  });

  it('samples the frames evenly over the pass: no frame shorter than 1/fps, the GIF and the atlas the same frames', () => {
    const delays = gifDelays(join(dir, 'gif', 'loop.gif'));
    const atlas = JSON.parse(readFileSync(join(dir, 'sheet', 'spritesheet.json'), 'utf8'));
    const ms = Object.values(atlas.frames).map((f) => f.duration);
    expect(ms).toHaveLength(delays.length);
    // 30 fps: 1/30 s is 3.33 cs, so 3 or 4 cs, and 33 or 34 ms
    expect(new Set(delays)).toEqual(new Set([3, 4]));
    expect(new Set(ms)).toEqual(new Set([33, 34]));
  });
});

describeWith(['canvas'], 'GIF frame rates browsers honour', () => {
  let replay;
  let loop;
  beforeAll(async () => {
    replay = prepareReplay(readEliteFile(ELITE), await loadEngine('box2d-wasm'));
    loop = findGaitLoop(replay.trajectory);
  });

  it('gives every frame of a 50 fps GIF, a replay and a loop, a delay of 2 cs or more, adding up to the right time', async () => {
    const dir = tmp();
    const r = await renderGif(replay, join(dir, 'replay.gif'), { width: 32, height: 18, fps: 50, holdEnd: 0, threads: 1 });
    const delays = gifDelays(join(dir, 'replay.gif'));
    expect(delays).toHaveLength(r.frames);
    expect(Math.min(...delays)).toBe(2);
    expect(sum(delays)).toBe(r.frames * 2);
    // a loop's frames share its played length: at 50 fps never under 2 cs either
    await renderGif(replay, join(dir, 'loop.gif'), { width: 32, height: 18, fps: 50, loop, threads: 1 });
    const looped = gifDelays(join(dir, 'loop.gif'));
    expect(Math.min(...looped)).toBeGreaterThanOrEqual(2);
    expect(sum(looped)).toBe(loopCentiseconds(loop));
  });

  it('refuses a GIF above 50 fps in the library, naming fps, and writes nothing', async () => {
    const dir = tmp();
    const e = await renderGif(replay, join(dir, 'fast.gif'), { width: 32, height: 18, fps: 60, threads: 1 }).catch((x) => x);
    expect(e).toBeInstanceOf(ConfigError);
    expect(e.path).toBe('fps');
    expect(e.message).toMatch(/at most 50 frames a second/);
    expect(existsSync(join(dir, 'fast.gif'))).toBe(false);
  });

  it('refuses a film above 50 fps in the library too, before replaying anything', async () => {
    const e = await renderFilm([], await loadEngine('box2d-wasm'), join(tmp(), 'film.gif'), { fps: 51 }).catch((x) => x);
    expect(e).toBeInstanceOf(ConfigError);
    expect([e.path, e.message]).toEqual(['fps', 'expected at most 50 frames a second for a GIF (its delays are whole centiseconds, and browsers play a delay under 2 cs as 10 cs), found 51']);
  });

  it('refuses --fps above 50 for a GIF from the CLI in one line naming the flag and the bound; PNG frames take it', async () => {
    const dir = tmp();
    for (const more of [[], ['--format', 'both'], ['--loop'], ['--film']]) {
      const r = await skelevo('render', ELITE, '--fps', '60', '--width', '32', '--height', '18', '--out', join(dir, 'gif'), ...more);
      expect([r.status, r.stdout, r.stderr]).toEqual([2, '', 'skelevo: --fps: a GIF plays at most 50 frames a second (its delays are whole centiseconds, and browsers play one under 2 cs as 10 cs): give --fps 50 or less, or --format png\n']);
    }
    expect(existsSync(join(dir, 'gif'))).toBe(false);
    const png = await skelevo('render', ELITE, '--fps', '60', '--format', 'png', '--width', '16', '--height', '16', '--hold', '0', '--out', join(dir, 'png'));
    expect(png.status).toBe(0);
  });
});

describe('render refuses flags that would do nothing', () => {
  it.each([
    [['--film-seconds', '3'], '--film-seconds', 'is for --film'],
    [['--seam-tolerance', '0.1'], '--seam-tolerance', 'is for --loop'],
    [['--loop-cut', 'before-goal'], '--loop-cut', 'is for --loop'],
  ])('%j without its mode: one line naming the flag, exit 2', async (args, flag, says) => {
    const dir = tmp();
    const r = await skelevo('render', ELITE, ...args, '--out', join(dir, 'out'));
    expect(r.status).toBe(2);
    expect(r.stderr.split('\n')[0]).toMatch(new RegExp(`^skelevo: ${flag}: ${says}`));
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
    expect(existsSync(join(dir, 'out'))).toBe(false);
  });
});

describe('export-animation refuses the loop\'s flags without --loop', () => {
  it.each([['--seam-tolerance', '0.1'], ['--loop-cut', 'before-goal']])('%s', async (flag, value) => {
    const dir = tmp();
    const r = await skelevo('export-animation', ELITE, flag, value, '--out', join(dir, 'out'));
    expect([r.status, r.stdout, r.stderr]).toEqual([2, '', `skelevo: ${flag}: is for --loop (a gait loop): give --loop, or leave it out\n`]);
    expect(existsSync(join(dir, 'out'))).toBe(false);
  });
});

describeWith(['canvas'], 'render --loop-cut', () => {
  it('cuts before the goal from the recorded replay, and past it by default', async () => {
    const dir = tmp();
    const before = await skelevo('render', ELITE, '--loop', '--loop-cut', 'before-goal', '--fps', '10', '--width', '32', '--height', '18', '--out', join(dir, 'a'));
    const past = await skelevo('render', ELITE, '--loop', '--fps', '10', '--width', '32', '--height', '18', '--out', join(dir, 'b'));
    expect([before.status, past.status]).toEqual([0, 0]);
    const from = (r) => Number(r.stdout.match(/frames (\d+)–(\d+) of the replay/)[2]);
    // the recorded replay ends at the goal: its loop ends within it; the default's runs on past it
    const recorded = prepareReplayFrames();
    expect(from(before)).toBeLessThan(recorded);
    expect(from(past)).toBeGreaterThan(recorded);
  });
});

/** Recorded frames of the mudfish's replay, which ends at the goal (its steps, from the elite file). */
function prepareReplayFrames() {
  return JSON.parse(readFileSync(ELITE, 'utf8')).steps + 1;
}
