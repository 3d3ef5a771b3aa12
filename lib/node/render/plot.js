// Fitness per generation as a PNG chart: elite, best, mean and worst, with
// the goal level marked. Chart.js draws it on a node-canvas canvas, so the
// axes, ticks and legend are a chart library's, not ours.
import { existsSync } from 'node:fs';
import { basename, dirname, extname, join } from 'node:path';
import { loadCanvas } from './canvas.js';
import { writeFileAtomic, readJsonFile, ensureDirectory } from '../io/files.js';
import { resolveConfig } from '../../run/config.js';
import { goalLevelFor, DEFAULT_FITNESS_WEIGHTS } from '../../fitness/index.js';
import { goalWords } from '../../fitness/goal-words.js';
import { refuseUnknown } from '../../support/options.js';
import { ConfigError } from '../../support/errors.js';

/**
 * The goal level of the run whose generations.jsonl this is, from the
 * config.json beside it (the default's without one): the fitness its elites
 * settle at once they reach the goal, or null under a profile whose scores go
 * on past it (natural, locomotion, one of a config file's), where a goal line
 * on the plot would mean nothing.
 * @param {string} generationsFile
 * @returns {number | null}
 */
export function goalLevelOf(generationsFile) {
  const file = join(dirname(generationsFile), 'config.json');
  if (!existsSync(file)) return DEFAULT_FITNESS_WEIGHTS.goal;
  const doc = /** @type {any} */ (readJsonFile(file));
  return goalLevelFor(resolveConfig(doc?.config, { file }));
}

/**
 * What reaching the goal is called in the run whose generations.jsonl this
 * is (lib/fitness/goal-words.js), from the config.json beside it: a jump's
 * height, a climb's top, locomotion's marker, or the goal.
 * @param {string} generationsFile
 * @returns {import('../../fitness/goal-words.js').GoalWords}
 */
export function goalWordsOf(generationsFile) {
  const file = join(dirname(generationsFile), 'config.json');
  if (!existsSync(file)) return goalWords();
  const doc = /** @type {any} */ (readJsonFile(file));
  const config = resolveConfig(doc?.config, { file });
  return goalWords(config.task, doc?.config?.fitness ?? config.fitness);
}

/**
 * The fitness panel's title: the chart's, and when the goal was first
 * reached, in the run's words ("jump height first reached", "marker first
 * passed in generation 15").
 * @param {string} title
 * @param {{ generation: number, goalReached?: boolean }[]} generations
 * @param {import('../../fitness/goal-words.js').GoalWords} [words]
 */
export function plotTitle(title, generations, words = goalWords()) {
  const firstGoal = generations.find((g) => g.goalReached);
  return firstGoal ? `${title} (${words.first} in generation ${firstGoal.generation})` : title;
}

let chartModule;

/**
 * Draws the fitness chart and writes it as a PNG, atomically.
 * @param {import('../../run/evolve.js').GenerationReport[]} generations
 * @param {string} file
 * @param {{ width?: number, height?: number, title?: string, goal?: number | null, words?: import('../../fitness/goal-words.js').GoalWords }} [options]
 *   `goal`: the fitness of a creature on the goal line (goalLevelOf; default 100,000), null for none; `words`: what
 *   reaching it is called in the caption (goalWordsOf; default the goal's)
 */
export async function plotGenerations(generations, file, options = {}) {
  refuseUnknown(options, ['width', 'height', 'title', 'goal', 'words']);
  // the bytes are PNG's: a file named otherwise would say one thing and hold another
  if (extname(file).toLowerCase() !== '.png') throw new ConfigError(`expected a .png file name (the plot is a PNG), found "${basename(file)}"`, { path: 'file' });
  const withGait = generations.some((g) => g.gait);
  const { width = 900, height = withGait ? 700 : 500, title = 'fitness per generation', goal = DEFAULT_FITNESS_WEIGHTS.goal, words = goalWords() } = options;
  const { createCanvas } = await loadCanvas();
  chartModule ??= (await import('chart.js/auto')).default;
  const Chart = chartModule;
  // Runs that measured their elite's gait get a second panel below: how
  // upright it stays and how far its torso turns, generation by generation.
  const fitnessHeight = withGait ? Math.round(height * 0.62) : height;
  const labels = generations.map((g) => g.generation);
  /**
   * @param {(number | null)[]} values
   * @param {string} label
   * @param {string} colour
   * @param {object} [extra]
   */
  const series = (values, label, colour, extra = {}) => ({
    label, data: values, borderColor: colour, backgroundColor: colour, pointRadius: 0, borderWidth: 2, ...extra,
  });
  /** @param {'elite' | 'best' | 'mean' | 'worst'} k */
  const of = (k) => generations.map((g) => g[k]);
  const out = createCanvas(width, height);
  const ctx = out.getContext('2d');
  drawChart(Chart, createCanvas(width, fitnessHeight), ctx, 0, {
    labels,
    datasets: [
      series(of('elite'), 'elite (best of run)', '#1f3556', { borderWidth: 3 }),
      series(of('best'), 'best of generation', '#4a90d9'),
      series(of('mean'), 'mean', '#f0b429'),
      series(of('worst'), 'worst', '#c9c9c9'),
      // drawn over the others (a lower order is drawn later): an elite at the goal would hide it
      ...(goal === null ? [] : [{ label: `goal (${goal.toLocaleString('en-US')})`, data: generations.map(() => goal), borderColor: '#2e9e44', backgroundColor: '#2e9e44', borderDash: [6, 4], pointRadius: 0, borderWidth: 2, order: -1 }]),
    ],
  }, {
    title: plotTitle(title, generations, words),
    y: { title: { display: true, text: 'fitness' }, afterFit: axisWidth(LEFT_AXIS) },
    // the gait panel's right axis takes this much: the same here keeps the generations aligned
    ...(withGait ? { right: { position: 'right', display: true, grid: { display: false }, ticks: { display: false }, afterFit: axisWidth(RIGHT_AXIS) } } : {}),
  });
  if (withGait) {
    /** @param {'upright' | 'maxTilt'} k */
    const gait = (k, scale = 1) => generations.map((g) => (g.gait && g.gait[k] !== null ? g.gait[k] * scale : null));
    drawChart(Chart, createCanvas(width, height - fitnessHeight), ctx, fitnessHeight, {
      labels,
      datasets: [
        series(gait('upright', 100), 'elite upright (% of steps, head ≥ 60% of its height)', '#2e9e44', { yAxisID: 'y' }),
        series(gait('maxTilt'), 'elite max torso tilt (°)', '#d64545', { yAxisID: 'tilt' }),
      ],
    }, {
      title: 'gait of the elite',
      y: { min: 0, max: 100, title: { display: true, text: 'upright, %' }, afterFit: axisWidth(LEFT_AXIS) },
      tilt: { position: 'right', min: 0, title: { display: true, text: 'max tilt, °' }, grid: { drawOnChartArea: false }, afterFit: axisWidth(RIGHT_AXIS) },
    });
  }
  const png = out.toBuffer('image/png');
  ensureDirectory(dirname(file));
  writeFileAtomic(file, png);
  return { bytes: png.length };
}

// Each panel's axes take the same width, whatever their labels ("100,000"
// above, "100" below), so that the panels' generations line up.
const LEFT_AXIS = 80;
const RIGHT_AXIS = 60;
/** @param {number} px @returns {(scale: { width: number }) => void} */
const axisWidth = (px) => (scale) => { scale.width = px; };

/**
 * Draws one line chart on `canvas` (white behind it) and copies it onto
 * `target` at row `y` (before the chart is destroyed: destroying clears it).
 * @param {typeof import('chart.js/auto').default} Chart
 * @param {import('./canvas.js').Canvas} canvas
 * @param {{ drawImage(image: import('./canvas.js').Canvas, x: number, y: number): void }} target  a node-canvas 2D context
 * @param {number} y
 * @param {import('chart.js').ChartData<'line', (number | null)[], number>} data
 * @param {{ title: string } & Record<string, unknown>} panel  the title, and the y axes by id
 */
function drawChart(Chart, canvas, target, y, data, { title, ...scales }) {
  const chart = new Chart(canvas.getContext('2d'), {
    type: 'line',
    data,
    options: {
      responsive: false,
      animation: false,
      devicePixelRatio: 1,
      // the legend in the datasets' order, whatever order they are drawn in
      // (a line chart's legend items are its datasets: each has its index)
      plugins: { title: { display: true, text: title }, legend: { position: 'bottom', labels: { sort: (a, b) => /** @type {number} */ (a.datasetIndex) - /** @type {number} */ (b.datasetIndex) } } },
      scales: { x: { title: { display: true, text: 'generation' }, ticks: { maxTicksLimit: 12 } }, ...scales },
    },
    plugins: [{
      id: 'background',
      beforeDraw: (c) => { const x = c.ctx; x.save(); x.fillStyle = '#ffffff'; x.fillRect(0, 0, c.width, c.height); x.restore(); },
    }],
  });
  chart.draw();
  target.drawImage(canvas, 0, y);
  chart.destroy();
}
