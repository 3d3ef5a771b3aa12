// @ts-check
// The studio page: a skeleton editor, the run it evolves with its live
// fitness chart, the replay of any elite, and the list of runs. Each part is
// its own module; this one starts them and connects them. Frames are drawn
// with the same code as skelevo's PNG/GIF renderer (lib/render/draw.js).
import { debug } from './debug.js';
import { byId, within } from './dom.js';
import { api } from './api.js';
import { HOME, HOME_WORDS } from './home.js';
import { createShare } from './share.js';
import { addRunUpload } from './run-upload.js';
import { kept } from './storage.js';
import { createEditor } from './editor.js';
import { createRunForm } from './run-form.js';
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
const evolvePanel = byId('evolve-panel');
const runsPanel = byId('runs-panel');
const evolve = within(evolvePanel);
const form = createRunForm({ root: evolvePanel, creature: () => debug.doc });
const presets = /** @type {import('./editor.js').Preset[]} */ (await api('/api/presets'));
/** @type {ReturnType<typeof createRuns> | null} */
let runs = null;
// The form says how long its run takes here
const LIVE = new Set(['running', 'paused']);
const estimate = createRunEstimate({ root: evolvePanel, read: form.read, creature: () => debug.doc, valid: () => debug.valid, busy: () => LIVE.has(runs?.shown?.state ?? '') });
form.onChange(() => estimate.changed());
// the editor previews the ground the form's terrain asks for ("as drawn": the drawing's own)
const editor = createEditor({
  root: byId('editor-panel'), presets, ground: form.ground,
  onChange: (doc, valid) => {
    runs?.skeletonChanged();
    form.creatureChanged(doc, valid);
    estimate.changed();
  },
});
form.onGroundChange(() => editor.redraw());
const chart = createFitnessChart(evolve.partOf('chart', HTMLCanvasElement), evolve.partOf('chart-view', HTMLSelectElement));
chart.reset(null);
const replay = createReplay({ root: byId('replay-panel') });
const archive = createArchiveView({ root: byId('archive-panel'), replay });
// each champion the population view simulates is measured in metres: the chart and the status line lead with them
let measuredQueued = false;
const population = createPopulationView({
  root: byId('population-panel'),
  onMeasured(generation, metres) {
    chart.measured(generation, metres);
    if (measuredQueued) return;
    measuredQueued = true;
    requestAnimationFrame(() => { measuredQueued = false; chart.update(); runs?.refresh(); });
  },
});
runs = createRuns({
  root: runsPanel, controls: evolvePanel, banner: byId('server-down'), form,
  validation: () => editor.validation,
  watchFromStart: () => population.startsWaiting(),
  editor, chart, replay, archive, population,
});

// Nothing is lost by leaving: the drawing is kept and runs go on without the
// page. Leaving asks first only when something would be: a drawing the
// browser would not store, or a GIF still rendering.
window.addEventListener('beforeunload', (e) => {
  if (!kept.saved || replay.state.gifRendering) { e.preventDefault(); e.returnValue = ''; }
});

await runs.init();
form.showGoal();
estimate.changed();
if (HOME === 'browser') {
  // A run this tab was running when it went away (a reload, a crash) goes on from its last generation, to the
  // result it would have had: the static page has no server to keep it going meanwhile.
  const shown = runs.shown;
  if (shown?.state === 'stopped' && shown.interrupted && shown.resumable) runs.resume();
  await createShare({
    editor, replay, form,
    // a link's elite goes in the replay's box and is imported as a user would
    showElite: (elite) => replay.importJson(JSON.stringify(elite, null, 2)),
    buttonAfter: evolve.part('stop'), boxAfter: evolve.part('start-error'),
  }).open();
  addRunUpload({ root: runsPanel, runs });
}
debug.ready = true;
