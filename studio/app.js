// The studio page: a skeleton editor, the run it evolves with its live
// fitness chart, the replay of any elite, and the list of runs. Each part is
// its own module; this one starts them and connects them. Frames are drawn
// with the same code as skelevo's PNG/GIF renderer (lib/render/draw.js).
import { api } from '/studio/api.js';
import { kept } from '/studio/storage.js';
import { createEditor } from '/studio/editor.js';
import { renderRunOptions } from '/studio/run-options.js';
import { createFitnessChart } from '/studio/fitness-chart.js';
import { createReplay } from '/studio/replay.js';
import { createRuns } from '/studio/runs.js';
import { createArchiveView } from '/studio/archive-view.js';
import { createPopulationView } from '/studio/population-view.js';

// state shared with the browser tests
const studio = window.studio = { doc: null, valid: false, generations: [], replay: null, framesDrawn: 0, run: null, archive: null };

renderRunOptions(document.getElementById('run-options-fields'));
const presets = await api('/api/presets');
let runs = null;
// the editor previews the ground the form's terrain asks for ("as drawn": the drawing's own)
const field = (id) => /** @type {HTMLInputElement} */ (document.getElementById(id));
const ground = () => (field('terrain').value ? { kind: field('terrain').value, seed: Number(field('terrain-seed').value) } : null);
const editor = createEditor({ presets, ground, onChange: (doc, valid) => runs?.skeletonChanged(valid) });
for (const id of ['terrain', 'terrain-seed']) field(id).addEventListener('input', () => editor.redraw());
for (const id of ['terrain', 'terrain-seed']) field(id).addEventListener('change', () => editor.redraw());
const chart = createFitnessChart(/** @type {HTMLCanvasElement} */ (document.getElementById('chart')), /** @type {HTMLSelectElement} */ (document.getElementById('chart-view')));
chart.reset(null);
const replay = createReplay();
const archive = createArchiveView(replay);
// each champion the population view simulates is measured in metres: the chart and the status line lead with them
let measuredQueued = false;
const population = createPopulationView({
  onMeasured(generation, metres) {
    chart.measured(generation, metres);
    if (measuredQueued) return;
    measuredQueued = true;
    requestAnimationFrame(() => { measuredQueued = false; chart.update(); runs?.refresh(); });
  },
});
runs = createRuns({ editor, chart, replay, archive, population });

// Nothing is lost by leaving: the drawing is kept and runs go on without the
// page. Leaving asks first only when something would be: a drawing the
// browser would not store, or a GIF still rendering.
window.addEventListener('beforeunload', (e) => {
  if (!kept.saved || replay.state.gifRendering) { e.preventDefault(); e.returnValue = ''; }
});

await runs.init();
studio.ready = true;
