// The fitness plot says what it shows, read back from its pixels: the goal
// line shows where the elite sits on it, the gait panel's generations are
// the fitness panel's, and a profile whose scores go past the goal gets no
// goal line that means nothing.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { loadCanvas } from '../../lib/node/render/canvas.js';
import { plotGenerations, goalLevelOf } from '../../lib/node/render/plot.js';
import { resolveConfig } from '../../lib/run/config.js';
import { describeWith } from '../support/requirements.js';
import { ConfigError } from '../../lib/support/errors.js';
import { runSkelevo as skelevo } from '../support/cli.js';

const W = 900;
const H = 700; // with the gait panel: the fitness panel is the top 62%
const TOP = Math.round(H * 0.62);
const GREEN = [0x2e, 0x9e, 0x44];
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-plot-'));

/** 40 generations whose elite climbs to `plateau` by generation 10 and stays there. */
const generations = (plateau, { gait = true } = {}) => Array.from({ length: 40 }, (_, g) => {
  const elite = g < 10 ? plateau * (g / 10) : plateau;
  return {
    generation: g, best: elite * 0.95, mean: elite * 0.5, worst: -5000, elite, goalReached: g >= 10, evaluations: 20, seconds: 0.1,
    ...(gait ? { gait: { upright: 0.5 + g / 100, maxTilt: 90 - g, speed: 1, stepsToGoal: null, costOfTransport: null, period: null } } : {}),
  };
});

describeWith(['canvas'], 'the fitness plot', () => {
  let canvasLib;
  beforeAll(async () => { canvasLib = await loadCanvas(); });

  async function plot(gens, options = {}) {
    const file = join(tmp(), 'fitness.png');
    await plotGenerations(gens, file, { width: W, height: H, ...options });
    const img = await canvasLib.loadImage(readFileSync(file));
    const c = canvasLib.createCanvas(img.width, img.height);
    c.getContext('2d').drawImage(img, 0, 0);
    return c.getContext('2d').getImageData(0, 0, img.width, img.height).data;
  }
  const rgb = (data, x, y) => [data[(y * W + x) * 4], data[(y * W + x) * 4 + 1], data[(y * W + x) * 4 + 2]];
  const near = (a, b, d = 24) => a.every((v, i) => Math.abs(v - b[i]) <= d);
  /** Pixels of the goal line's green in rows y0..y1. */
  const green = (data, y0, y1) => {
    let n = 0;
    for (let y = y0; y < y1; y++) for (let x = 0; x < W; x++) if (near(rgb(data, x, y), GREEN)) n++;
    return n;
  };

  it('draws the goal line over an elite that sits on it', async () => {
    const below = await plot(generations(50_000)); // the goal line clear of every other line
    const onIt = await plot(generations(100_000)); // the elite on the goal line from generation 10
    // the plot area of the fitness panel, above its legend
    const clear = green(below, 30, TOP - 80);
    expect(clear).toBeGreaterThan(200);
    expect(green(onIt, 30, TOP - 80)).toBeGreaterThan(clear * 0.6);
  });

  it("lines up the gait panel's generations with the fitness panel's", async () => {
    const data = await plot(generations(100_000));
    // The x axis's grid lines: columns grey from top to bottom of each panel's plot area.
    const gridColumns = (y0, y1) => {
      const columns = [];
      for (let x = 0; x < W; x++) {
        let grey = 0;
        for (let y = y0; y < y1; y++) {
          const [r, g, b] = rgb(data, x, y);
          if (r === g && g === b && r < 250 && r > 150) grey++;
        }
        if (grey > 0.8 * (y1 - y0)) columns.push(x);
      }
      return columns;
    };
    // well inside each panel's plot area, clear of titles, tick labels and legends
    const top = gridColumns(60, TOP - 110);
    const bottom = gridColumns(TOP + 60, H - 110);
    expect(top.length).toBeGreaterThanOrEqual(5);
    expect(bottom.join(" ")).toBe(top.join(" "));
  });

  it('marks the goal level only under a profile whose elites settle at it', () => {
    const runDir = (config) => {
      const dir = tmp();
      mkdirSync(join(dir, 'run'));
      writeFileSync(join(dir, 'run', 'config.json'), JSON.stringify({ config: resolveConfig(config) }));
      return join(dir, 'run', 'generations.jsonl');
    };
    expect(goalLevelOf(runDir({}))).toBe(100_000);
    expect(goalLevelOf(runDir({ task: 'jump' }))).toBeGreaterThan(100_000); // the report's, with the jump's term
    expect(goalLevelOf(runDir({ fitness: 'natural' }))).toBeNull(); // its elites score 137k: survival on top
    expect(goalLevelOf(runDir({ fitness: 'locomotion' }))).toBeNull(); // no goal line to reach: 20 s of walking
  });

  it('draws no goal line when there is no goal level', async () => {
    const data = await plot(generations(137_000), { goal: null });
    expect(green(data, 30, TOP - 80)).toBe(0);
  });

  it('writes PNG only: a file named .jpg (or anything but .png) is refused, naming the file, and nothing is written', async () => {
    const dir = tmp();
    for (const name of ['fitness.jpg', 'fitness.jpeg', 'fitness']) {
      const e = await plotGenerations(generations(1000), join(dir, name)).catch((x) => x);
      expect(e).toBeInstanceOf(ConfigError);
      expect([e.path, e.message]).toEqual(['file', `expected a .png file name (the plot is a PNG), found "${name}"`]);
    }
    expect(readdirSync(dir)).toEqual([]);
    const r = await skelevo(['plot', join(dir, 'no-run'), '--out', join(dir, 'x.jpg')]);
    expect([r.status, r.stdout, r.stderr]).toEqual([2, '', 'skelevo: --out: expected a .png file name (the plot is a PNG), found "x.jpg"\n']);
    // the extension's case is not the format
    await plotGenerations(generations(1000), join(dir, 'FITNESS.PNG'));
    expect(readFileSync(join(dir, 'FITNESS.PNG')).subarray(1, 4).toString()).toBe('PNG');
  });
});
