// @ts-check
// The live fitness chart of the run the page shows. Once the elite reaches
// the goal its total sits near the goal level (100,000 by default) while the
// worst are thousands below, so the gains that remain (a few points of time
// and backtrack) are flat on the whole range: the "zoom on the elite" view
// fits the axis to the elite and best lines from the goal on. Behind the
// lines, each generation's spread (generations.jsonl's `spread`) is drawn as
// bands, in points and in metres: the middle half filled, p10 to p90 lighter.
// The default view follows the elite: its whole climb, and as much again below
// it for the bands, so that a worst of -400,000 does not flatten it.

const COLOURS = { elite: '#1f3556', best: '#2b6cb0', mean: '#b7791f', worst: '#8a94a3', goal: '#2e7d32', metres: '#c05621' };
const METRES = 5;
/** the first band's dataset: score p90, p10, p75, p25, then the same in metres */
const BANDS = 6;
const BAND_FILL = { score: ['rgba(43, 108, 176, 0.12)', 'rgba(43, 108, 176, 0.28)'], distance: ['rgba(192, 86, 33, 0.12)', 'rgba(192, 86, 33, 0.28)'] };
/** the share of the elite's generations (from the goal's first on) the zoomed axis may clip below it */
const ZOOM_QUANTILE = 0.1;
const fmt = (/** @type {number} */ v) => v.toLocaleString('en-US', { maximumFractionDigits: 1 });
/** a spread's percentiles, in SPREAD_PERCENTILES' order (lib/run/spread.js), by name */
const P = { p10: 0, p25: 1, p75: 3, p90: 4 };

/** @typedef {'score' | 'distance'} Measure */
/** @typedef {keyof typeof P} Percentile */
/**
 * @typedef {object} ChartDataset  one line of the chart, as Chart.js holds it (the band ones say which)
 * @property {(number | null)[]} data
 * @property {{ measure: Measure, p: Percentile }} [band]
 */

/**
 * The band datasets of one measure: the upper edge of each band fills down to
 * its lower edge (Chart.js' fill to an absolute dataset index), and only the
 * upper edge of the inner band of the points has a legend entry.
 * @param {'score' | 'distance'} measure
 * @param {number} first  the index of its first dataset
 */
function bandDatasets(measure, first) {
  const axis = measure === 'distance' ? { yAxisID: 'm' } : {};
  /**
   * @param {Percentile} p
   * @param {number} [fill]  the dataset index it fills down to
   * @param {string} [colour]
   */
  const edge = (p, fill, colour) => ({
    label: `${measure} ${p}`, data: [], ...axis, pointRadius: 0, borderWidth: 0, spanGaps: true, order: 1,
    borderColor: 'transparent', backgroundColor: colour ?? 'transparent', fill: fill ?? false, band: { measure, p },
  });
  return [
    edge('p90', first + 1, BAND_FILL[measure][0]), edge('p10'),
    { ...edge('p75', first + 3, BAND_FILL[measure][1]), label: measure === 'distance' ? 'spread (m)' : 'spread' }, edge('p25'),
  ];
}

/**
 * @param {HTMLCanvasElement} canvas
 * @param {HTMLSelectElement} viewSelect  'elite' (the default) | 'all' | 'zoom'
 */
export function createFitnessChart(canvas, viewSelect) {
  const Chart = /** @type {any} */ (window).Chart;
  // the run's goal level, or null under a profile whose scores go past the goal (no line, no legend entry)
  /** @type {number | null} */
  let goal = null;
  /** metres each generation's champion walked, by generation, as the page measured them */
  const walked = new Map();
  const chart = new Chart(canvas.getContext('2d'), {
    type: 'line',
    data: { labels: [], datasets: [
      { label: 'elite', data: [], borderColor: COLOURS.elite, backgroundColor: COLOURS.elite, pointRadius: 0, borderWidth: 3 },
      { label: 'best', data: [], borderColor: COLOURS.best, backgroundColor: COLOURS.best, pointRadius: 0, borderWidth: 2 },
      { label: 'mean', data: [], borderColor: COLOURS.mean, backgroundColor: COLOURS.mean, pointRadius: 0, borderWidth: 2 },
      { label: 'worst', data: [], borderColor: COLOURS.worst, backgroundColor: COLOURS.worst, pointRadius: 0, borderWidth: 2 },
      { label: 'goal', data: [], borderColor: COLOURS.goal, backgroundColor: COLOURS.goal, borderDash: [6, 4], pointRadius: 0, borderWidth: 2 },
      // what the points mean, in metres: each generation's champion's walk, as this page simulated it
      // (the population view measures each champion it shows); on its own axis, on the right
      { label: 'champion walked (m)', data: [], yAxisID: 'm', borderColor: COLOURS.metres, backgroundColor: COLOURS.metres, pointRadius: 2, borderWidth: 2, spanGaps: true },
      ...bandDatasets('score', BANDS), ...bandDatasets('distance', BANDS + 4),
    ] },
    options: {
      animation: false, responsive: true, maintainAspectRatio: false,
      font: { size: 12 },
      plugins: { legend: { position: 'bottom', labels: { boxWidth: 14, boxHeight: 8, padding: 8, font: { size: 12 }, filter: legendShows } } },
      scales: {
        x: { title: { display: true, text: 'generation', font: { size: 12 } }, ticks: { font: { size: 12 } } },
        y: { title: { display: true, text: 'fitness', font: { size: 12 } }, ticks: { font: { size: 12 } } },
        m: { position: 'right', display: 'auto', grid: { drawOnChartArea: false }, title: { display: true, text: 'metres', font: { size: 12 } }, ticks: { font: { size: 12 } } },
      },
    },
  });
  // (Chart.js calls it while the chart is being built, so it reads the data it is given, not `chart`)
  /**
   * @param {{ datasetIndex: number }} item
   * @param {{ datasets: ChartDataset[] }} data
   */
  function legendShows(item, data) {
    const i = item.datasetIndex;
    if (i === 4) return goal !== null;
    if (i === METRES) return walked.size > 0;
    const { band, data: values } = data.datasets[i];
    // one entry for both measures' bands (the legend's row has no room for more at 800×600, where the
    // chart is 140 px high), once a generation has its spread (runs from before it have none)
    return !band || (band.p === 'p75' && band.measure === 'score' && values.some((v) => v !== null));
  }
  /** @type {number | null} the index of the first generation that reached the goal */
  let firstGoal = null;
  const metresData = () => chart.data.labels.map((/** @type {number} */ g) => walked.get(g) ?? null);
  let describe = () => 'no run yet';

  function applyView() {
    const y = chart.options.scales.y;
    const [elite] = chart.data.datasets;
    if (viewSelect.value === 'zoom' && elite.data.length) {
      const from = firstGoal ?? 0;
      // the elite's own range, robustly: its first generations (a fall at -25,000 before a walk at
      // 60,000) would squash the climb that follows as the worst squash it on the whole range, so the
      // axis starts at the elite's ZOOM_QUANTILE (what is below is clipped), and a generation's best
      // falls far below it and is clipped too
      const values = elite.data.slice(from);
      const sorted = [...values].sort((a, b) => a - b);
      const lo = sorted[Math.floor((sorted.length - 1) * ZOOM_QUANTILE)];
      const hi = sorted.at(-1);
      const pad = Math.max(1, (hi - lo) * 0.08);
      y.min = lo - pad;
      y.max = hi + pad;
      // said along the x axis, which has the room: up the y axis of a 140 px chart the words were cut off
      chart.options.scales.x.title.text = `generation · fitness zoomed on the elite${firstGoal === null ? '' : ` from generation ${firstGoal}`}`;
    } else if (viewSelect.value === 'elite' && elite.data.length) {
      // the elite's whole climb, and as much again below it, where the spread's bands show; the worst, far
      // below, is clipped rather than flattening the climb
      const lo = Math.min(...elite.data);
      const hi = Math.max(...elite.data);
      const span = Math.max(1, hi - lo);
      y.min = lo - span;
      y.max = hi + span * 0.08;
      chart.options.scales.x.title.text = 'generation · fitness follows the elite';
    } else {
      delete y.min;
      delete y.max;
      chart.options.scales.x.title.text = 'generation';
    }
    chart.update();
    canvas.setAttribute('aria-label', `fitness chart: ${describe()}`);
  }
  viewSelect.addEventListener('change', applyView);

  return {
    chart,
    /**
     * Empties the chart for a run whose goal level is `goalLevel`.
     * @param {number | null} goalLevel
     * @param {string} [label]
     */
    reset(goalLevel, label = 'no run yet') {
      goal = goalLevel;
      firstGoal = null;
      for (const d of chart.data.datasets) d.data = [];
      walked.clear();
      chart.data.labels = [];
      // the goal level is the run's fitnessWeights.goal, as the server reports it
      chart.data.datasets[4].label = goal === null ? 'goal' : `goal (${fmt(goal)})`;
      describe = () => label;
      applyView();
    },
    /**
     * @param {import('../lib/run/evolve.js').GenerationReport} g
     * @param {number | null} [planned]  the generations the run plans (null: not known)
     */
    add(g, planned) {
      chart.data.labels.push(g.generation);
      const [elite, best, mean, worst, goalLine] = chart.data.datasets;
      elite.data.push(g.elite); best.data.push(g.best); mean.data.push(g.mean); worst.data.push(g.worst); goalLine.data.push(goal);
      for (const d of /** @type {Required<ChartDataset>[]} */ (chart.data.datasets.slice(BANDS))) d.data.push(g.spread?.[d.band.measure]?.[P[d.band.p]] ?? null);
      chart.data.datasets[METRES].data.push(walked.get(g.generation) ?? null);
      if (firstGoal === null && g.goalReached) firstGoal = chart.data.labels.length - 1;
      const done = chart.data.labels.length;
      describe = () => `elite ${fmt(g.elite)} after ${done}${planned ? ` of ${planned}` : ''} generations`;
    },
    /**
     * Generation `generation`'s champion walked `metres` (measured in the page).
     * @param {number} generation
     * @param {number} metres
     */
    measured(generation, metres) {
      if (walked.get(generation) === metres) return;
      walked.set(generation, metres);
      chart.data.datasets[METRES].data = metresData();
    },
    /** The furthest walk measured so far: { generation, metres }, or null. */
    furthest() {
      /** @type {{ generation: number, metres: number } | null} */
      let far = null;
      for (const [generation, metres] of walked) if (!far || metres > far.metres) far = { generation, metres };
      return far;
    },
    /** Draws what was added (once per batch of events, not per event). */
    update: applyView,
  };
}
