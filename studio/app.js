// @ts-check
// The studio page: a skeleton editor, the run it evolves with its live
// fitness chart, the replay of any elite, and the list of runs. Each part is
// its own module; this one starts them and connects them. Frames are drawn
// with the same code as skelevo's PNG/GIF renderer (lib/render/draw.js).
import { debug } from './debug.js';
import { byId, byIdOf } from './dom.js';
import { api } from './api.js';
import { HOME, HOME_WORDS } from './home.js';
import { createShare } from './share.js';
import { addRunUpload } from './run-upload.js';
import { kept, load, save } from './storage.js';
import { createEditor } from './editor.js';
import { renderRunOptions, fillFromRecipe, goalSetup } from './run-options.js';
import { createRunEstimate } from './run-estimate.js';
import { createFitnessChart } from './fitness-chart.js';
import { createReplay } from './replay.js';
import { createRuns } from './runs.js';
import { createArchiveView } from './archive-view.js';
import { createPopulationView } from './population-view.js';


// Which home this page is in. The static page says so under its title (its runs, storage and limits are this
// browser's); the studio's page keeps its header as it was, its runs list naming the server's folder.
document.body.dataset.home = HOME;
if (HOME === 'browser') {
  const note = document.createElement('p');
  note.id = 'home';
  note.className = 'note';
  note.textContent = HOME_WORDS.browser;
  document.querySelector('header')?.append(note);
}
renderRunOptions(byId('run-options-fields'), undefined, { creature: () => debug.doc });
const presets = /** @type {{ name: string, skeleton: object }[]} */ (await api('/api/presets'));
/** @type {ReturnType<typeof createRuns> | null} */
let runs = null;
// The form opens on the goal: what it asks of the creature, the setup it recommends, and how long that takes here
const LIVE = new Set(['running', 'paused']);
const estimate = createRunEstimate({ creature: () => debug.doc, valid: () => debug.valid, busy: () => LIVE.has(runs?.shown?.state ?? '') });
function showGoal() {
  const g = goalSetup(debug.doc);
  byId('goal-summary').textContent = g ? `Goal: ${g.summary}.` : '';
  byId('goal-setup').textContent = g?.setup ?? '';
}
byId('recipe').addEventListener('change', showGoal);
// the advanced settings open as the user last left them (closed the first time)
const advanced = byIdOf('advanced', HTMLDetailsElement);
advanced.open = load('local', 'advanced') === true;
advanced.addEventListener('toggle', () => save('local', 'advanced', advanced.open));
for (const type of ['change', 'input']) byId('run-options').addEventListener(type, () => estimate.changed());
// the editor previews the ground the form's terrain asks for ("as drawn": the drawing's own)
const field = (/** @type {string} */ id) => /** @type {HTMLInputElement | HTMLSelectElement} */ (byId(id));
const ground = () => (field('terrain').value ? { kind: field('terrain').value, seed: Number(field('terrain-seed').value) } : null);
const editor = createEditor({
  presets, ground,
  onChange: (doc, valid) => {
    runs?.skeletonChanged();
    // the goal's picks follow the creature (walk: simbicon on two or more legs, else cpg)
    if (valid) fillFromRecipe(undefined, doc, { only: 'picked' });
    showGoal();
    estimate.changed();
  },
});
for (const id of ['terrain', 'terrain-seed']) field(id).addEventListener('input', () => editor.redraw());
for (const id of ['terrain', 'terrain-seed']) field(id).addEventListener('change', () => editor.redraw());
const chart = createFitnessChart(byIdOf('chart', HTMLCanvasElement), byIdOf('chart-view', HTMLSelectElement));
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
showGoal();
estimate.changed();
if (HOME === 'browser') {
  // A run this tab was running when it went away (a reload, a crash) goes on from its last generation, to the
  // result it would have had: the static page has no server to keep it going meanwhile.
  const shown = runs.shown;
  if (shown?.state === 'stopped' && shown.interrupted && shown.resumable) byId('pause').click();
  await createShare({ editor, replay }).open();
  addRunUpload(runs);
}
debug.ready = true;
