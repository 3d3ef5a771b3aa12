// Fitness per generation as a PNG chart: elite, best, mean and worst, with
// the goal level marked. Chart.js draws it on a node-canvas canvas, so the
// axes, ticks and legend are a chart library's, not ours.
import { readFileSync, mkdirSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { loadCanvas } from './canvas.js';
import { writeFileAtomic, readJsonFile } from './files.js';
import { resolveConfig } from '../config.js';
import { refuseUnknown } from '../options.js';
import { FileFormatError } from '../errors.js';
import { DEFAULT_FITNESS_WEIGHTS } from '../fitness/index.js';

/**
 * Reads generations.jsonl. A torn last line (a run killed mid-write) is
 * dropped; any other bad line is an error naming its line number.
 * @param {string} file
 * @returns {import('../evolve.js').GenerationReport[]}
 */
export function readGenerations(file) {
  let text;
  try { text = readFileSync(file, 'utf8'); } catch (e) {
    throw new FileFormatError(e.code === 'ENOENT' ? 'no such file' : e.message, { file });
  }
  const lines = text.split('\n');
  const out = [];
  lines.forEach((line, i) => {
    if (line.trim() === '') return;
    let g;
    try { g = JSON.parse(line); } catch {
      if (i === lines.length - 1) return; // torn last line, no newline yet
      throw new FileFormatError(`line ${i + 1} is not valid JSON`, { file });
    }
    for (const k of ['generation', 'best', 'mean', 'worst', 'elite']) {
      if (typeof g[k] !== 'number') throw new FileFormatError(`line ${i + 1}: expected a number, found ${JSON.stringify(g[k])}`, { file, path: k });
    }
    out.push(g);
  });
  if (out.length === 0) throw new FileFormatError('holds no generations', { file });
  return out;
}

/**
 * The goal level of the run whose generations.jsonl this is: its
 * config.json's `fitnessWeights.goal` when the file sits in a run directory,
 * else the default.
 * @param {string} generationsFile
 */
export function goalLevelOf(generationsFile) {
  const config = join(dirname(generationsFile), 'config.json');
  if (!existsSync(config)) return DEFAULT_FITNESS_WEIGHTS.goal;
  const doc = /** @type {any} */ (readJsonFile(config));
  return resolveConfig(doc?.config, { file: config }).fitnessWeights.goal;
}

let chartModule;

/**
 * Draws the fitness chart and writes it as a PNG, atomically.
 * @param {import('../evolve.js').GenerationReport[]} generations
 * @param {string} file
 * @param {{ width?: number, height?: number, title?: string, goal?: number }} [options]  `goal`: the
 *   fitness of a head on the goal line, the run's `fitnessWeights.goal` (default 100,000)
 */
export async function plotGenerations(generations, file, options = {}) {
  refuseUnknown(options, ['width', 'height', 'title', 'goal']);
  const { width = 900, height = 500, title = 'fitness per generation', goal = DEFAULT_FITNESS_WEIGHTS.goal } = options;
  const { createCanvas } = await loadCanvas();
  chartModule ??= (await import('chart.js/auto')).default;
  const Chart = chartModule;
  const canvas = createCanvas(width, height);
  const series = (k, label, colour, extra = {}) => ({
    label, data: generations.map((g) => g[k]), borderColor: colour, backgroundColor: colour,
    pointRadius: 0, borderWidth: 2, ...extra,
  });
  const firstGoal = generations.find((g) => g.goalReached);
  const chart = new Chart(canvas.getContext('2d'), {
    type: 'line',
    data: {
      labels: generations.map((g) => g.generation),
      datasets: [
        series('elite', 'elite (best of run)', '#1f3556', { borderWidth: 3 }),
        series('best', 'best of generation', '#4a90d9'),
        series('mean', 'mean', '#f0b429'),
        series('worst', 'worst', '#c9c9c9'),
        { label: `goal (${goal.toLocaleString('en-US')})`, data: generations.map(() => goal), borderColor: '#2e9e44', borderDash: [6, 4], pointRadius: 0, borderWidth: 2 },
      ],
    },
    options: {
      responsive: false,
      animation: false,
      devicePixelRatio: 1,
      plugins: {
        title: { display: true, text: firstGoal ? `${title} (goal first reached in generation ${firstGoal.generation})` : title },
        legend: { position: 'bottom' },
      },
      scales: {
        x: { title: { display: true, text: 'generation' }, ticks: { maxTicksLimit: 12 } },
        y: { title: { display: true, text: 'fitness' } },
      },
    },
    plugins: [{
      id: 'background',
      beforeDraw: (c) => { const ctx = c.ctx; ctx.save(); ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, c.width, c.height); ctx.restore(); },
    }],
  });
  const png = canvas.toBuffer('image/png');
  chart.destroy();
  mkdirSync(dirname(file), { recursive: true });
  writeFileAtomic(file, png);
  return { bytes: png.length };
}
