// @ts-check
// Runs in the page: the one run it shows (its chart, its progress, its
// pause and stop), and the list of every run the studio can see (its own
// and the CLI's, live or on disk), each of which can be opened, resumed,
// stopped or deleted. The shown run is kept per tab, so a reload comes back
// to it, still live if it is still going.
import { within } from './dom.js';
import { debug } from './debug.js';
import { points } from './format.js';
import { api, runPath, connection, openEvents } from './api.js';
import { load, save } from './storage.js';
import { describeProblem } from './run-options.js';
import { goalWords } from './goal-words.js';
import { HOME } from './home.js';
import { download } from './downloads.js';
import { OPTIMIZERS, DEFAULT_CONFIG, isUserGround } from '../lib/core-internals.js';

const fmt = (/** @type {number | null | undefined} */ v) => (v === null || v === undefined ? '–' : points(v));
const LIVE = new Set(['running', 'paused']);
const LIST_EVERY_MS = 3000;

/**
 * A run as the server's list and summary give it (lib/node/studio/runs.js; local/local-runs.js in the static page).
 * @typedef {{ id: string, creature?: string, dir: string, state: string, generations: number, planned?: number, resumable: boolean, live: boolean,
 *   interrupted?: boolean, error?: string, writer?: string, bestFitness?: number | null, goal?: number | null,
 *   config?: { optimizer?: string, controller?: string, task?: string, fitness?: string } & Record<string, unknown>,
 *   terrain: { kind: string, seed?: number } | null }} RunSummary
 */

/**
 * "about 1 min 20 s left", from the generations' own wall-clock times.
 * @param {{ seconds?: number }[]} reports
 * @param {number | undefined} planned  none: a run whose settings cannot be read, whose time left is not known
 */
function timeLeft(reports, planned) {
  const recent = reports.slice(-10);
  const left = (planned ?? 0) - reports.length;
  if (!recent.length || left <= 0) return '';
  const s = Math.round((recent.reduce((a, r) => a + (r.seconds ?? 0), 0) / recent.length) * left);
  const text = s < 1 ? 'under a second' : s < 60 ? `${s} s` : s < 3600 ? `${Math.floor(s / 60)} min ${s % 60} s` : `${Math.floor(s / 3600)} h ${Math.floor((s % 3600) / 60)} min`;
  return `about ${text} left`;
}

/**
 * What tells runs of one creature apart in the list: "cmaes · neural · stairs 4 · climb".
 * @param {RunSummary} s
 */
function setupOf(s) {
  if (!s.config) return '–';
  const c = s.config;
  const ground = s.terrain ? `${s.terrain.kind}${s.terrain.seed !== undefined ? ` ${s.terrain.seed}` : ''}` : '';
  return [c.optimizer, c.controller, ground, c.task !== DEFAULT_CONFIG.task && c.task, c.fitness !== DEFAULT_CONFIG.fitness && c.fitness].filter(Boolean).join(' · ');
}

/**
 * A skeleton document less its world.terrain (and a world left empty by that).
 * @param {any} d  any JSON value: the server's, or the editor's as typed
 */
function withoutGround(d) {
  if (d === null || typeof d !== 'object' || d.world === null || typeof d.world !== 'object' || !('terrain' in d.world)) return d;
  const { terrain, ...world } = d.world;
  const { world: _, ...rest } = d;
  return Object.keys(world).length ? { ...rest, world } : rest;
}

/** The run's state as the list says it: "running: 12 of 40", "running elsewhere: 12 of 40" for a run another process writes. */
const progress = (/** @type {RunSummary} */ s) => (s.state === 'unreadable' ? 'unreadable' : `${s.state === 'elsewhere' ? 'running elsewhere' : s.state}: ${s.generations} of ${s.planned ?? '?'}`);

/**
 * @param {{ root: HTMLElement, controls: HTMLElement, banner: HTMLElement,
 *   form: ReturnType<typeof import('./run-form.js').createRunForm>, validation: () => string, watchFromStart: () => boolean,
 *   editor: ReturnType<typeof import('./editor.js').createEditor>, chart: ReturnType<typeof import('./fitness-chart.js').createFitnessChart>,
 *   replay: ReturnType<typeof import('./replay.js').createReplay>, archive: ReturnType<typeof import('./archive-view.js').createArchiveView>,
 *   population: ReturnType<typeof import('./population-view.js').createPopulationView> }} o
 *   root: the runs panel, whose list this fills; controls: the panel of the run shown (#evolve-panel: its form's start, pause and
 *   stop, its status line); banner: where the server's absence is said, over the page; form: the Evolve form's API (run-form.js);
 *   validation: what the editor says of the skeleton; watchFromStart: whether the population view asks a new run to wait for it
 */
export function createRuns({ root, controls, banner, form, validation, watchFromStart, editor, chart, replay, archive, population }) {
  const list = within(root);
  const shownPart = within(controls);
  const button = (/** @type {string} */ id) => shownPart.partOf(id, HTMLButtonElement);
  const startButton = button('start');
  const startAnother = button('start-another');
  const pauseButton = button('pause');
  const stopButton = button('stop');
  const runStatus = shownPart.part('run-status');
  const startErrorLine = shownPart.part('start-error');
  const runsStatus = list.part('runs-status');
  const body = list.part('runs-body');
  /** @type {null | { id: string, creature?: string, dir: string, planned?: number, state: string, resumable: boolean, interrupted?: boolean, error?: string, writer?: string, reports: any[], firstGoal: number | null, source: EventSource | null, task?: string, fitness?: string }} */
  let shown = null;
  let starting = false;

  // ---------- the shown run ----------
  /** @param {string} [text] */
  function status(text) {
    runStatus.textContent = text ?? describe();
  }
  function describe() {
    // what the page last heard is not news: without the server nothing moves on, and no time is left to count
    if (!connection.up) {
      const k = shown?.reports.length ?? 0;
      return shown ? `${shown.id}: the studio server does not answer · last heard: ${shown.state}, generation ${k} of ${shown.planned}` : 'the studio server does not answer';
    }
    if (!shown) return 'no run shown: draw or pick a creature, then start (or open a run from the list below)';
    const { id, reports, planned, state, firstGoal } = shown;
    const k = reports.length;
    const elite = reports.length ? ` · elite ${fmt(reports.at(-1).elite)}` : '';
    const goal = firstGoal !== null ? ` · ${goalWords(shown.task, shown.fitness).done} in generation ${firstGoal}` : '';
    // what the points mean: the furthest a champion walked, as the page simulated it (population view)
    const far = chart.furthest();
    const walk = far ? ` · furthest walk ${far.metres.toFixed(2)} m (generation ${far.generation})` : '';
    switch (state) {
      case 'running': return k === 0 ? `${id}: evaluating generation 1 of ${planned}…` : `${id}: generation ${k} of ${planned}${walk}${elite}${goal} · ${timeLeft(reports, planned)}`;
      case 'paused': return `${id}: paused after generation ${k} of ${planned}${walk}${elite} · resume goes on`;
      case 'finished': return `${id}: finished · generation ${k} of ${planned}${walk}${elite}${goal}`;
      case 'stopped': return `${id}: stopped after generation ${k} of ${planned}${walk}${elite}${shown.resumable ? ' · resume continues it' : ''}`;
      case 'failed': return `${id} failed: ${shown.error}`;
      case 'elsewhere': return `${id}: running elsewhere (${shown.writer}) · generation ${k} of ${planned}${elite} · this page follows it, and cannot resume or delete it`;
      default: return `${id} cannot be read: ${shown.error}`;
    }
  }
  function buttons() {
    const live = Boolean(shown && LIVE.has(shown.state));
    const down = !connection.up;
    startButton.disabled = starting || live || down;
    startButton.title = down ? 'the studio server does not answer' : live ? 'this page\'s run is going: stop it first, or start another' : 'start evolving the skeleton with these settings';
    startAnother.hidden = !live;
    startAnother.disabled = starting || down;
    const canResume = shown?.state === 'paused' || (shown?.state === 'stopped' && shown.resumable);
    pauseButton.disabled = down || !(shown?.state === 'running' || canResume);
    pauseButton.textContent = canResume ? 'resume' : 'pause';
    stopButton.disabled = down || !live;
    for (const b of body.querySelectorAll('button')) b.disabled = down;
  }
  const refresh = () => { status(); buttons(); };

  let chartQueued = false;
  const queueChart = () => {
    // a reattached page gets hundreds of generations at once: draw once for them
    if (chartQueued) return;
    chartQueued = true;
    requestAnimationFrame(() => { chartQueued = false; chart.update(); });
  };

  function forget() {
    shown?.source?.close();
    shown = null;
    save('session', 'run', undefined);
    debug.run = null;
    chart.reset(null);
    replay.setRun(null);
    population.setRun(null);
    archive.hide();
    refresh();
  }

  /**
   * The form and the editor take the settings and the creature of run `s`,
   * opened from the list or come back to on a reload: what they show is the
   * run on screen, and start runs it again. (A run started here has them already.)
   * @param {RunSummary} s
   */
  async function adopt(s) {
    if (s.config) form.show(s.config, s.terrain);
    let doc;
    try {
      doc = await api(runPath(s.id, '/skeleton'));
    } catch {
      return; // a run whose skeleton is unreadable opens all the same: its chart and replay need none
    }
    // the same creature on a ground the form's terrain now names is the drawing already: a reload of one's own run leaves it be
    const kept = s.terrain && !isUserGround(s.terrain.kind) ? withoutGround : (/** @type {unknown} */ d) => d;
    if (shown?.id === s.id && JSON.stringify(kept(doc)) !== JSON.stringify(kept(editor.doc))) {
      editor.load(doc, `opened the creature of run ${s.id}`);
      // the new creature had the goal pick its settings (walk: the controller for its legs) over the run's: the form says the run's again
      if (s.config) form.show(s.config, s.terrain);
    }
  }

  /** Shows run `id`: its chart, elites and state, from its first generation; live if it is going. With `opened`, the form and editor take its settings.
   * @param {string} id
   * @param {RunSummary} [summary]
   * @param {{ opened?: boolean }} [o]
   */
  async function show(id, summary, { opened = false } = {}) {
    const s = summary ?? /** @type {RunSummary} */ (await api(runPath(id)));
    shown?.source?.close();
    shown = { id: s.id, creature: s.creature, task: s.config?.task, fitness: s.config?.fitness, dir: s.dir, planned: s.planned, state: s.state, resumable: s.resumable, interrupted: Boolean(s.interrupted), error: s.error, writer: s.writer, reports: [], firstGoal: null, source: null };
    const mine = shown;
    save('session', 'run', s.id);
    debug.run = { id: s.id };
    debug.generations = mine.reports;
    chart.reset(s.goal ?? null, `run ${s.id}`);
    replay.setRun({ id: s.id, creature: s.creature ?? 'creature', task: s.config?.task, fitness: s.config?.fitness });
    population.setRun(s);
    // only a run whose optimizer keeps an archive has one: asking of any other run is a 404 in the console
    const hasArchive = Boolean(OPTIMIZERS[s.config?.optimizer ?? '']?.archive);
    if (LIVE.has(s.state) || !hasArchive) archive.hide(); else archive.show(s.id, s.config?.task, s.config?.fitness);
    refresh();
    markShown();
    if (opened) adopt(s);
    if (s.state === 'unreadable') return;
    const source = openEvents(runPath(s.id, '/events'));
    mine.source = source;
    // a stream that breaks may be the server gone: ask at once rather than at the next listing
    source.addEventListener('error', () => { if (shown === mine && connection.up) refreshList(); });
    // each event's data is the server's JSON, as lib/node/studio/runs.js sends it
    const on = (/** @type {string} */ type, /** @type {(data: any) => void} */ f) => source.addEventListener(type, (e) => { if (shown === mine) f(JSON.parse(/** @type {MessageEvent} */ (e).data)); });
    on('generation', (g) => {
      if (mine.reports.length && g.generation <= mine.reports.at(-1).generation) return; // already had it
      mine.reports.push(g);
      if (mine.firstGoal === null && g.goalReached) mine.firstGoal = g.generation;
      chart.add(g, mine.planned);
      queueChart();
      status();
    });
    on('elite', (e) => replay.addElite(mine.id, e));
    on('state', (d) => { mine.state = d.state; refresh(); });
    on('done', (d) => { mine.state = d.state; mine.resumable = d.state === 'stopped'; source.close(); population.ended(); refresh(); refreshList(); if (hasArchive) archive.show(mine.id, mine.task, mine.fitness); });
    on('failed', (d) => { mine.state = 'failed'; mine.error = d.error; source.close(); population.ended(); refresh(); refreshList(); });
  }

  // Why the last start did not start: beside start, until the skeleton is fixed or start is tried again.
  const startError = (text = '') => { startErrorLine.textContent = text; };
  async function start() {
    startError();
    const { options, problem } = form.read();
    form.showProblem(problem);
    if (problem) return;
    if (!editor.valid) { startError(`the skeleton is not valid yet: ${validation()}`); return; }
    starting = true; // a second click while the first is on its way starts nothing
    buttons();
    try {
      // watch mode from the first generation, if the view will wait: asked later, the run would be ahead already
      const watch = watchFromStart();
      const r = /** @type {RunSummary} */ (await api('/api/runs', { skeleton: editor.doc, options, watch }));
      await show(r.id, r);
      refreshList();
    } catch (err) {
      const e = /** @type {Error & { path?: string }} */ (err);
      if (e.path) form.showProblem(describeProblem(e.path, e.message.startsWith(`${e.path}: `) ? e.message.slice(e.path.length + 2) : e.message));
      else startError(`could not start: ${e.message}`);
    } finally {
      starting = false;
      buttons();
    }
  }
  shownPart.partOf('run-options', HTMLFormElement).addEventListener('submit', (e) => { e.preventDefault(); if (!startButton.disabled) start(); });
  startAnother.onclick = start;
  // the pause button's, named: an interrupted run the static page comes back to resumes through it too (resume below)
  async function pauseOrResume() {
    if (!shown) return;
    const { id, state } = shown;
    try {
      if (state === 'running') await api(runPath(id, '/pause'), {});
      else {
        const s = /** @type {RunSummary} */ (await api(runPath(id, '/resume'), {}));
        // a stopped run resumes as a new event stream, from its first generation
        if (state === 'stopped') await show(id, s);
      }
    } catch (err) { status(/** @type {Error} */ (err).message); }
    refreshList();
  }
  pauseButton.onclick = pauseOrResume;
  stopButton.onclick = async () => { if (shown) { try { await api(runPath(shown.id, '/stop'), {}); } catch (err) { status(/** @type {Error} */ (err).message); } } };

  // ---------- the list of runs ----------
  /** @type {Map<string, HTMLTableRowElement>} */
  const rows = new Map();
  function markShown() {
    for (const [id, tr] of rows) if (shown?.id === id) tr.setAttribute('aria-current', 'true'); else tr.removeAttribute('aria-current');
  }
  /**
   * @param {RunSummary} s
   * @returns {[string, string][]}  each action's name and its label
   */
  function actionsOf(s) {
    return /** @type {[string, string][]} */ ([
      s.state !== 'unreadable' && ['open', `open ${s.id}: its chart and replay`],
      (s.resumable || s.state === 'paused') && ['resume', `resume ${s.id}`],
      s.state === 'running' && ['pause', `pause ${s.id}`],
      s.live && ['stop', `stop ${s.id}`],
      !s.live && s.state !== 'elsewhere' && ['delete', `delete ${s.id} and its directory`],
      // a run kept in this browser leaves it as the run folder the CLI reads
      HOME === 'browser' && s.state !== 'unreadable' && s.generations > 0 && ['download', `download ${s.id} as a run folder (zip)`],
    ].filter(Boolean));
  }
  async function refreshList() {
    let data;
    try {
      data = /** @type {{ runs: RunSummary[], runsDir: string }} */ (await api('/api/runs'));
    } catch (err) {
      runsStatus.textContent = `could not list the runs: ${/** @type {Error} */ (err).message}`;
      return;
    }
    runsStatus.textContent = data.runs.length ? `${data.runs.length} in ${data.runsDir}` : `none yet in ${data.runsDir}`;
    // a table of headers alone says nothing: it shows once there is a run to list
    list.part('runs').hidden = !data.runs.length;
    const seen = new Set();
    // rows are updated in place, so that a button keeps the keyboard's focus across refreshes
    data.runs.forEach((/** @type {RunSummary} */ s, /** @type {number} */ i) => {
      seen.add(s.id);
      let tr = rows.get(s.id);
      if (!tr) {
        tr = document.createElement('tr');
        tr.dataset.id = s.id;
        for (let c = 0; c < 6; c++) tr.append(document.createElement(c === 1 ? 'th' : 'td'));
        tr.children[1].setAttribute('scope', 'row');
        rows.set(s.id, tr);
      }
      const [creature, run, state, best, setup, actions] = /** @type {HTMLCollectionOf<HTMLElement>} */ (tr.children);
      setup.textContent = setupOf(s);
      creature.textContent = s.creature ?? '?';
      run.textContent = s.id;
      state.textContent = progress(s);
      state.title = s.error ?? s.writer ?? s.dir;
      best.textContent = fmt(s.bestFitness);
      const wanted = actionsOf(s);
      if (actions.dataset.actions !== wanted.map(([a]) => a).join()) {
        actions.dataset.actions = wanted.map(([a]) => a).join();
        actions.replaceChildren(...wanted.map(([a, label]) => {
          const b = document.createElement('button');
          b.type = 'button';
          b.textContent = a;
          b.dataset.action = a;
          b.setAttribute('aria-label', label);
          return b;
        }));
      }
      for (const b of actions.querySelectorAll('button')) /** @type {HTMLButtonElement} */ (b).disabled = false;
      if (body.children[i] !== tr) body.insertBefore(tr, body.children[i] ?? null);
    });
    for (const [id, tr] of rows) if (!seen.has(id)) { tr.remove(); rows.delete(id); }
    markShown();
    debug.runsListed += 1;
  }
  body.addEventListener('click', async (e) => {
    const b = /** @type {HTMLElement} */ (e.target).closest('button');
    if (!b) return;
    // every row is a run's, its id set when it was made
    const id = /** @type {string} */ (/** @type {HTMLTableRowElement} */ (b.closest('tr')).dataset.id);
    const act = b.dataset.action;
    try {
      if (act === 'open') await show(id, undefined, { opened: true });
      else if (act === 'resume') { const s = /** @type {RunSummary} */ (await api(runPath(id, '/resume'), {})); await show(id, s, { opened: shown?.id !== id }); }
      else if (act === 'pause') await api(runPath(id, '/pause'), {});
      else if (act === 'stop') await api(runPath(id, '/stop'), {});
      else if (act === 'download') download(/** @type {Blob} */ (await api(runPath(id, '/folder'))), `${id}.zip`);
      else if (act === 'delete') {
        if (!window.confirm(`Delete run ${id} and its directory? This cannot be undone.`)) return;
        await api(runPath(id), undefined, 'DELETE');
        if (shown?.id === id) forget();
      }
    } catch (err) {
      runsStatus.textContent = `${act} ${id}: ${/** @type {Error} */ (err).message}`;
    }
    refreshList();
  });
  setInterval(() => { if (!document.hidden) refreshList(); }, LIST_EVERY_MS);

  // The server gone: said over the page, every control that needs it off, until a request is answered again.
  connection.listeners.add((up) => {
    banner.hidden = up;
    banner.textContent = up ? '' : `The studio server does not answer (was \`skelevo studio\` stopped?): nothing can be started, paused or stopped until it is back. This page asks again every ${LIST_EVERY_MS / 1000} s.`;
    refresh();
    if (up) refreshList();
  });

  refresh();
  return {
    /** The status line again (a champion's walk was measured). */
    refresh: () => status(),
    /** The editor's document changed: why a start was refused for its skeleton is no longer what the validation says. */
    skeletonChanged() { if (startErrorLine.textContent.startsWith('the skeleton')) startError(); },
    async init() {
      await refreshList();
      const id = load('session', 'run');
      if (typeof id === 'string') {
        try { await show(id, undefined, { opened: true }); } catch { forget(); }
      }
    },
    get shown() { return shown; },
    /** Resumes the run shown, as its resume button does (a stopped run the page was running when it went away). */
    resume() { if (!pauseButton.disabled) pauseOrResume(); },
    /** Lists the runs again now (a run was added from elsewhere: an upload). */
    refreshList: () => refreshList(),
  };
}
