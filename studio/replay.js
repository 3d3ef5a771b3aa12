// @ts-check
// The replay panel: one elite at a time, of the run the page shows or
// imported. What the list selects, what the canvas draws, the caption and the
// tables all come from one `shown` elite, set in one place (show()), and each
// says which run it belongs to. A reply that arrives after the user picked
// something else is dropped, never drawn. An elite is replayed in this
// browser first (page-replay.js), and the panel says where it was replayed
// and whether it scored its recorded fitness to the bit; the server replays
// only what the page cannot (no WebAssembly, an engine that will not load).
import { debug } from './debug.js';
import { drawFrame } from '../lib/render/draw.js';
import { drawFootfalls, diagramFromRuns } from '../lib/render/footfalls.js';
import { DEFAULT_STYLE } from '../lib/render/style.js';
import { planFrames, createCamera } from '../lib/render/view.js';
import { api, runPath, connection } from './api.js';
import { autoSize, drawPlaceholder } from './canvas-size.js';
import { renderReplayTables } from './replay-tables.js';
import { drawBodies } from './body-view.js';
import { download, jsonBlob, eliteFileName } from './downloads.js';
import { goalWords } from './goal-words.js';
import { replayInPage, PageReplayUnavailable, PageReplayRefused } from './page-replay.js';
import { HOME } from './home.js';
import { points } from './format.js';
import { within } from './dom.js';
import { parseJsonText, sizeProblem } from './json-text.js';
import { STUDIO_LIMITS } from '../lib/core-internals.js';

/** @typedef {import('./replay-tables.js').Shown} Shown */
/**
 * @typedef {object} Difference  a fitness term that replayed otherwise than recorded
 * @property {string} term
 * @property {unknown} recorded
 * @property {unknown} replayed
 */
/**
 * @typedef {Shown & {
 *   trajectory: import('../lib/simulation/trajectory.js').Trajectory,
 *   name?: string, generation?: number, matches: boolean, differences: Difference[],
 *   replayedIn?: string, pageCannot?: string,
 *   footfalls?: ReturnType<typeof import('../lib/render/footfalls.js').footfallRuns> | null,
 * }} Reply  a replayed elite, as this page (page-replay.js) or the server gives it
 */
/**
 * @typedef {object} EntryBase
 * @property {string} key
 * @property {number} generation
 * @property {{ total: number }} fitness  as recorded (an import's: as replayed)
 * @property {boolean} [goalReached]
 * @property {string} name
 * @property {string} [runId]
 * @property {Reply} [reply]  an import's, replayed once
 */
/**
 * @typedef {EntryBase & ({ kind: 'run' | 'import' } | { kind: 'cell', cell: { index: number, label: string } })} Entry
 *   an elite the list offers: a run's, an import, or a cell of a run's archive
 */
/**
 * @typedef {Reply & { entry: Entry, plan: import('../lib/render/view.js').FramePlan,
 *   diagram: import('../lib/render/footfalls.js').FootfallDiagram | null }} ShownElite
 */
/** @typedef {{ id: string, creature: string, task?: string, fitness?: string }} ShownRun  the run the page shows */
/** @typedef {{ index: number, label: string, fitness: number, goalReached?: boolean }} ArchiveCell */

const FPS = 30;
const HOLD_END = 0.5;
const STYLE = { ...DEFAULT_STYLE, textSize: 12 };
// points as every part of the page writes them (format.js)
const fmt = points;
/** where a reply replayed that this page did not: the server, or in the static page its own runner (on the page's thread) */
const SERVER = 'server';

/**
 * The replay, on the panel `root` that carries its markup (index.html's
 * #replay-panel): it reaches only the elements under it.
 * @param {{ root: HTMLElement }} o
 */
export function createReplay({ root }) {
  const { part, partOf } = within(root);
  const canvas = partOf('replay', HTMLCanvasElement);
  const list = partOf('elites-list', HTMLSelectElement);
  const follow = partOf('follow', HTMLInputElement);
  const followNote = part('follow-note');
  const scrub = partOf('scrub', HTMLInputElement);
  const timeLabel = part('replay-time');
  const speed = partOf('speed', HTMLSelectElement);
  const playButton = partOf('play', HTMLButtonElement);
  const captionLine = part('replay-caption');
  const whereLine = part('replay-where');
  const tables = part('replay-tables');
  const bodyView = partOf('body-view', HTMLCanvasElement);
  const exportButton = partOf('export', HTMLButtonElement);
  const importButton = partOf('import', HTMLButtonElement);
  const importFile = partOf('import-file', HTMLInputElement);
  const downloadElite = partOf('download-elite', HTMLButtonElement);
  const downloadGif = partOf('download-gif', HTMLButtonElement);
  const gifNote = part('gif-note');
  const resultLine = part('elite-result');
  const json = partOf('elite-json', HTMLTextAreaElement);
  const feetCanvas = partOf('footfalls', HTMLCanvasElement);
  const size = autoSize(canvas, () => { if (shown) shown.plan = plan(shown.trajectory); drawNow(); });
  const feetSize = autoSize(feetCanvas, () => drawNow());
  /** @type {ShownRun | null} the run whose elites the list offers */
  let run = null;
  /** @type {Entry[]} */
  let entries = [];
  let imports = 0;
  /** @type {ShownElite | null} the elite on the canvas, or null */
  let shown = null;
  /** what the canvas says instead, when nothing is shown */
  let placeholder = 'no elite yet: start a run, open one from the list of runs, or import one';
  let token = 0;
  let playing = true;
  let clock = 0;
  let last = performance.now();
  const state = { gifRendering: false };

  const plan = (/** @type {import('../lib/simulation/trajectory.js').Trajectory} */ t) => planFrames(t, { width: size.width, height: size.height, fps: FPS, holdEnd: HOLD_END, style: STYLE });
  const entryLabel = (/** @type {Entry} */ e) => (e.kind === 'run'
    ? `generation ${e.generation}: ${fmt(e.fitness.total)}${e.goalReached ? ` ${goalWords(run?.task, run?.fitness).mark}` : ''}`
    : e.kind === 'cell' ? `archive cell ${e.cell.index} (${e.cell.label}): ${fmt(e.fitness.total)}${e.goalReached ? ` ${goalWords(run?.task, run?.fitness).mark}` : ''}`
      : `imported ${e.name}, generation ${e.generation}: ${fmt(e.fitness.total)}`);
  const belongs = (/** @type {Entry} */ e) => (e.kind === 'run' ? `${e.name}, generation ${e.generation} of run ${e.runId}`
    : e.kind === 'cell' ? `${e.name}, archive cell ${e.cell.index} (${e.cell.label}) of run ${e.runId}`
      : `${e.name}, generation ${e.generation}, imported (not from a run)`);

  /** @param {string} value  the key of the entry selected, or '' */
  function renderList(value) {
    /** @type {HTMLElement[]} */
    const options = [];
    if (value === '') options.push(new Option(entries.length ? 'pick an elite' : 'no elite yet', ''));
    const group = (/** @type {string} */ label, /** @type {Entry[]} */ items) => {
      if (!items.length) return;
      const g = document.createElement('optgroup');
      g.label = label;
      for (const e of items) {
        const o = new Option(entryLabel(e), e.key);
        o.title = o.text;
        g.append(o);
      }
      options.push(g);
    };
    group(run ? `run ${run.id}` : 'run', entries.filter((e) => e.kind === 'run'));
    group(run ? `archive of run ${run.id}` : 'archive', entries.filter((e) => e.kind === 'cell'));
    group('imported', entries.filter((e) => e.kind === 'import'));
    list.replaceChildren(...options);
    list.value = value;
    // the menu has a fixed width (style.css): a long name is cut there, and whole here
    list.title = list.selectedOptions[0]?.textContent ?? '';
  }

  /**
   * The one place the shown elite changes: list, caption, tables and canvas follow it.
   * @param {Entry | null} entry
   * @param {Reply | null} reply
   */
  function show(entry, reply) {
    // what the last import, export or download said was about the elite that was on screen
    if (shown?.entry !== entry && !state.gifRendering) result('');
    shown = entry && reply ? { entry, ...reply, plan: plan(reply.trajectory), diagram: reply.footfalls ? diagramFromRuns(reply.footfalls) : null } : null;
    feetCanvas.hidden = !shown?.diagram;
    if (shown?.diagram) {
      feetCanvas.style.height = `${8 + 12 * shown.diagram.feet.length}px`;
      feetCanvas.setAttribute('aria-label', `footfall diagram: ${shown.diagram.feet.map((f) => f.id).join(', ')}, each solid while its foot is on the ground`);
    }
    clock = 0;
    const caption = shown ? `${belongs(shown.entry)}: fitness ${fmt(shown.fitness.total)}` : placeholder;
    captionLine.textContent = caption;
    const where = shown ? whereText(shown) : '';
    whereLine.textContent = where;
    renderReplayTables(tables, shown);
    drawBodies(bodyView, shown?.body?.documents);
    renderList(shown ? shown.entry.key : '');
    scrub.max = String(shown ? shown.plan.frameCount - 1 : 0);
    scrub.value = '0';
    scrub.disabled = !shown;
    buttons();
    debug.replay = shown && { name: shown.entry.name, generation: shown.entry.generation, runId: shown.entry.runId ?? null, fitness: shown.fitness, gait: shown.gait ?? null, walk: shown.walk ?? null, caption,
      where, replayedIn: shown.replayedIn ?? null, matches: shown.matches,
      terrain: shown.trajectory?.terrain ? { kind: shown.trajectory.terrain.kind, seed: shown.trajectory.terrain.seed } : null };
    drawNow();
  }
  /** Export and the JSON download are the page's own; import and the GIF need the server. */
  function buttons() {
    for (const b of [exportButton, downloadElite]) b.disabled = !shown;
    downloadGif.disabled = !shown || state.gifRendering || !connection.up || gif?.available === false;
    importButton.disabled = !connection.up;
    importFile.disabled = !connection.up;
  }
  connection.listeners.add(() => buttons());
  /** @typedef {{ available: boolean, note?: string, reason?: string }} GifCapability  GET /api/capabilities' gif (the static page's runner answers it too) */
  /** @type {GifCapability | null} what the server said of its GIF renderer: null until it has */
  let gif = null;
  /** @type {Promise<{ gif: GifCapability }>} */ (api('/api/capabilities')).then((c) => {
    const said = c.gif;
    gif = said;
    if (!said.available) {
      gifNote.textContent = said.note ?? 'GIF: the server has no node-canvas';
      downloadGif.title = /** @type {string} */ (said.reason);
    }
    buttons();
  }, () => {}); // a server that does not answer is said by the banner
  /** @param {string} text  what the canvas says instead */
  function clear(text) {
    token += 1; // a reply on its way is for something no longer asked for
    placeholder = text;
    show(null, null);
  }

  /**
   * A run's elite, replayed in this page from its document; on the server
   * (which replays it from its files) only when this page cannot.
   */
  /**
   * @param {Entry} entry  of kind 'run'
   * @returns {Promise<Reply>}
   */
  async function replayRunElite(entry) {
    const runId = /** @type {string} */ (entry.runId);
    const doc = await api(runPath(runId, `/elite/${entry.generation}`));
    try {
      return { ...await replayInPage(doc, { echo: true }), replayedIn: 'browser' };
    } catch (e) {
      if (!(e instanceof PageReplayUnavailable)) throw e;
      return { .../** @type {Reply} */ (await api(runPath(runId, `/elites/${entry.generation}`))), replayedIn: SERVER, pageCannot: e.message };
    }
  }
  /** An imported document, replayed and checked in this page; on the server only when this page cannot. */
  /**
   * @param {unknown} elite  the document, as parsed
   * @returns {Promise<Reply>}
   */
  async function replayImport(elite) {
    try {
      return { ...await replayInPage(elite), replayedIn: 'browser' };
    } catch (e) {
      if (e instanceof PageReplayRefused) throw e;
      if (!(e instanceof PageReplayUnavailable)) throw e;
      return { .../** @type {Reply} */ (await api('/api/replay', { elite })), replayedIn: SERVER, pageCannot: e.message };
    }
  }
  /** Where the elite on screen was replayed, and whether it scored its recorded fitness to the bit. */
  /** @param {Reply} reply */
  function whereText(reply) {
    const where = reply.replayedIn === 'browser' ? 'replayed in this browser'
      : `replayed ${HOME === 'browser' ? 'in this page' : 'on the server'}${reply.pageCannot ? ` (this browser could not: ${reply.pageCannot})` : ''}`;
    if (reply.matches) return `${where}: exact`;
    const total = reply.differences.find((d) => d.term === 'total');
    const by = total && typeof total.recorded === 'number' && typeof total.replayed === 'number' ? ` by ${Math.abs(total.replayed - total.recorded).toPrecision(3)} points` : '';
    return `${where}: differs from its recorded fitness${by} (${reply.differences.map(describeDifference).join('; ')})`;
  }

  /**
   * @param {Entry} entry
   * @param {{ auto?: boolean }} [o]  auto: followed, not picked by the user
   */
  async function load(entry, { auto = false } = {}) {
    const mine = ++token;
    if (!auto) {
      // picked by the user: say so at once, rather than go on showing the last one
      placeholder = `loading ${belongs(entry)}…`;
      shown = null;
      show(null, null);
      renderList(entry.key);
    }
    try {
      /** @type {Reply} */
      const reply = entry.reply ?? (entry.kind === 'run' ? await replayRunElite(entry)
        : { .../** @type {Reply} */ (await api(runPath(/** @type {string} */ (entry.runId), `/cells/${/** @type {Entry & { kind: 'cell' }} */ (entry).cell.index}`))), replayedIn: SERVER });
      if (entry.kind === 'cell' && typeof reply.generation === 'number') entry.generation = reply.generation;
      if (mine === token) show(entry, reply);
    } catch (err) {
      if (mine !== token) return;
      placeholder = `could not replay ${belongs(entry)}: ${/** @type {Error} */ (err).message}`;
      show(null, null);
      renderList(entry.key);
    }
  }

  // "Follow the newest" lets go when the user picks an elite of their own
  // (the next improvement must not take it away), and says so; a pick is
  // about the run it was made in, so the next run shown is followed again.
  // Only an untick by the user's own hand outlasts the run.
  let letGo = false;
  /** @param {string} why  what now stays on screen */
  function followOff(why) {
    if (!follow.checked) return; // unticked by the user already: it stays so
    follow.checked = false;
    letGo = true;
    followNote.textContent = `off: ${why} stays on screen`;
  }
  function followOn() {
    follow.checked = true;
    letGo = false;
    followNote.textContent = '';
  }
  list.onchange = () => {
    followOff('your pick');
    const entry = entries.find((e) => e.key === list.value);
    if (entry) load(entry); else clear('pick an elite');
  };
  follow.onchange = () => {
    letGo = false;
    followNote.textContent = '';
    const newest = entries.filter((e) => e.kind === 'run').at(-1);
    if (follow.checked && newest && shown?.entry !== newest) load(newest, { auto: true });
  };

  // ---------- drawing ----------
  /** The recorded frame output frame i shows: the final pose (the goal reached, or the fall) is held at the end. */
  /** @param {number} i  only while an elite is shown, as every drawing function */
  function frameAt(i) {
    const { trajectory: t, plan: p } = /** @type {ShownElite} */ (shown);
    const moving = p.frameCount - Math.round(HOLD_END * FPS);
    return i >= moving - 1 ? t.frameCount - 1 : p.recordedFrame(i);
  }
  /** @param {number} i */
  function cameraAt(i) {
    const t = /** @type {ShownElite} */ (shown).trajectory;
    // a fresh camera run up to frame i: scrubbing shows what playing would
    const cam = createCamera(t.bodies.length, FPS, STYLE.cameraLag, t.terrain ?? null);
    let x = 0;
    for (let k = Math.max(0, i - 4 * FPS); k <= i; k++) x = cam.next(t.poses, frameAt(k) * t.bodies.length * 3);
    return { x, y: cam.y };
  }
  /** What the time label and the overlay say about frame i. */
  /** @param {number} i */
  function moment(i) {
    const on = /** @type {ShownElite} */ (shown);
    const t = on.trajectory;
    const frame = frameAt(i);
    const headX = t.poses[(frame * t.bodies.length + t.bodies.length - 1) * 3];
    const end = t.steps[t.frameCount - 1] * t.timeStep;
    const now = t.steps[frame] * t.timeStep;
    // the simulation ends at the step the head crosses the goal line: the last frame is that moment
    const reached = frame === t.frameCount - 1 && headX >= t.goalX - 1e-4;
    // a climb or a jump is done elsewhere than at the goal line, and under locomotion the line is a marker: named as such
    const line = goalWords(on.elite?.config?.task, on.elite?.config?.fitness).lineName;
    // a marker ends nothing: the walk goes on past it, and the label says where the head is
    const where = line === 'marker' ? (headX >= t.goalX ? 'past the marker' : `to marker ${(t.goalX - headX).toFixed(2)} m`)
      : reached ? `${line} reached at ${end.toFixed(2)} s` : `to ${line} ${Math.max(0, t.goalX - headX).toFixed(2)} m`;
    return { frame, time: `t = ${now.toFixed(2)} s of ${end.toFixed(2)} s`, where };
  }
  let drawnIndex = -1;
  /** @param {number} i */
  function drawAt(i) {
    const r = /** @type {ShownElite} */ (shown);
    const t = r.trajectory;
    const m = moment(i);
    const cam = cameraAt(i);
    drawFrame(size.ctx, {
      trajectory: t, frame: m.frame, cameraX: cam.x, cameraY: cam.y, scale: r.plan.scale, groundY: r.plan.groundY, width: size.width, height: size.height,
      overlay: [`${r.entry.name}, ${r.entry.kind === 'cell' ? `archive cell ${r.entry.cell.index}, ` : ''}generation ${r.entry.generation}${r.entry.kind === 'import' ? ' (imported)' : ''}`, `fitness ${fmt(r.fitness.total)}`, m.time, m.where],
    }, STYLE);
    // the footfall diagram, its cursor at the step this frame shows
    if (r.diagram && feetSize.width > 1) drawFootfalls(feetSize.ctx, r.diagram, t.steps[m.frame], { x: 0, y: 0, width: feetSize.width, height: feetSize.height }, STYLE, { seconds: 4, fontPx: 12 });
    debug.framesDrawn += 1;
    if (i !== drawnIndex) {
      drawnIndex = i;
      scrub.value = String(i);
      const label = `${m.time} · ${m.where}`;
      timeLabel.textContent = label;
      scrub.setAttribute('aria-valuetext', label);
    }
  }
  function drawNow() {
    drawnIndex = -1;
    if (shown) drawAt(Math.min(shown.plan.frameCount - 1, Math.floor(clock * FPS)));
    else {
      drawPlaceholder(size, placeholder, STYLE);
      timeLabel.textContent = 't = –';
      scrub.setAttribute('aria-valuetext', 'no elite shown');
    }
  }
  /** @param {DOMHighResTimeStamp} now */
  function tick(now) {
    const dt = (now - last) / 1000;
    last = now;
    if (shown) {
      if (playing) clock = (clock + dt * Number(speed.value)) % (shown.plan.frameCount / FPS);
      drawAt(Math.min(shown.plan.frameCount - 1, Math.floor(clock * FPS)));
    }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);
  const setPlaying = (/** @type {boolean} */ on) => { playing = on; playButton.textContent = on ? 'pause' : 'play'; playButton.setAttribute('aria-pressed', String(!on)); };
  playButton.onclick = () => setPlaying(!playing);
  scrub.oninput = () => { setPlaying(false); clock = Number(scrub.value) / FPS; drawNow(); };

  // ---------- export, import, downloads ----------
  const result = (/** @type {string} */ text, kind = '') => { resultLine.textContent = text; resultLine.className = `message ${kind}`; };
  // (only while an elite is shown)
  const names = () => {
    const { entry } = /** @type {ShownElite} */ (shown);
    return { creature: entry.name, run: entry.runId ?? null, generation: entry.generation };
  };
  json.addEventListener('input', () => result(''));
  exportButton.onclick = () => {
    if (!shown) return;
    json.value = JSON.stringify(shown.elite, null, 2);
    result(`the elite of ${belongs(shown.entry)} is in the box below`);
  };
  // The largest decimals two numbers differ at, from 2 on: "91,705.85" against "91,705.84", not 17 digits of each.
  const apart = (/** @type {number} */ a, /** @type {number} */ b) => {
    let d = 2;
    while (d < 12 && a.toFixed(d) === b.toFixed(d)) d += 1;
    const f = (/** @type {number} */ v) => v.toLocaleString('en-US', { minimumFractionDigits: d, maximumFractionDigits: d });
    return [f(a), f(b)];
  };
  const describeDifference = (/** @type {Difference} */ d) => {
    if (typeof d.recorded !== 'number' || typeof d.replayed !== 'number') return `${d.term} recorded ${d.recorded}, replayed ${d.replayed}`;
    const [r, p] = apart(d.recorded, d.replayed);
    return `${d.term} recorded ${r}, replayed ${p}`;
  };
  /**
   * @param {string} text  an elite document's JSON
   * @param {string} [from]  where it came from, said before an error
   */
  async function importText(text, from = '') {
    // an elite is replayed within the studio's limits, in this page or on the server: its text is bounded by them too
    const read = parseJsonText(text, STUDIO_LIMITS);
    if ('problem' in read) { result(`import failed: ${from}${read.problem}`, 'error'); return; }
    const elite = read.value;
    result('replaying the import…');
    try {
      const reply = await replayImport(elite);
      imports += 1;
      const entry = { key: `import:${imports}`, kind: /** @type {const} */ ('import'), name: /** @type {string} */ (reply.name), generation: reply.generation ?? 0, fitness: reply.fitness, reply: { ...reply, elite } };
      entries.push(entry);
      followOff('the import');
      token += 1;
      show(entry, entry.reply);
      result(reply.matches ? 'imported: replays to its recorded fitness exactly'
        : `imported, but it replays differently: ${reply.differences.map(describeDifference).join('; ')}`, reply.matches ? 'ok' : 'error');
    } catch (err) {
      result(`import failed: ${from}${/** @type {Error} */ (err).message}`, 'error');
    }
  }
  importButton.onclick = () => importText(json.value);
  importFile.onchange = async (e) => {
    const input = /** @type {HTMLInputElement} */ (e.target);
    const f = input.files?.[0];
    if (!f) return;
    input.value = ''; // the same file can be imported again
    const big = sizeProblem(f, STUDIO_LIMITS);
    if (big) { result(`import failed: ${f.name}: ${big}`, 'error'); return; }
    const text = await f.text();
    // the box shows what was imported, as after a paste
    json.value = text;
    await importText(text, `${f.name}: `);
  };
  downloadElite.onclick = () => { if (shown) download(jsonBlob(shown.elite), eliteFileName(names(), 'json')); };
  downloadGif.onclick = async () => {
    if (!shown || state.gifRendering) return;
    const name = eliteFileName(names(), 'gif');
    state.gifRendering = true;
    downloadGif.disabled = true;
    downloadGif.textContent = 'rendering GIF…';
    downloadGif.setAttribute('aria-busy', 'true');
    result(`rendering ${name} on the server…`);
    try {
      download(/** @type {Blob} */ (await api('/api/gif', { elite: shown.elite })), name);
      result(`downloaded ${name}`, 'ok');
    } catch (err) {
      result(`GIF failed: ${/** @type {Error} */ (err).message}`, 'error');
    } finally {
      state.gifRendering = false;
      downloadGif.textContent = 'download GIF';
      downloadGif.removeAttribute('aria-busy');
      buttons();
    }
  };

  show(null, null);
  return {
    state,
    /** Brings the canvas on screen, for a pick made elsewhere on the page (the archive's cells sit below it). */
    reveal() { canvas.scrollIntoView({ block: 'center' }); },
    /**
     * Imports an elite's JSON as if pasted in the box and "import elite" pressed (a share link's elite):
     * the box shows it, and while the button is disabled (no server) nothing is imported, as a click would do.
     * @param {string} text
     */
    importJson(text) { json.value = text; importButton.click(); },
    /** The elite document shown (a share link carries it), or null. */
    get elite() { return shown?.elite ?? null; },
    /**
     * The page now shows run `r` ({ id, creature, task }): the list offers its elites, and an elite of another run is no longer shown.
     * @param {ShownRun | null} r
     */
    setRun(r) {
      if (run?.id === r?.id) return;
      run = r;
      if (letGo) followOn();
      entries = entries.filter((e) => e.kind === 'import');
      // an import is the page's own and may stay; a run's elite or archive cell is of the run no longer shown
      if (!shown || shown.entry.kind !== 'import' || follow.checked) clear(r ? `waiting for the first elite of run ${r.id}` : 'no elite yet');
      else renderList(shown.entry.key);
    },
    /**
     * Plays a cell of run `runId`'s archive (the run the page shows): the user picked it, so "follow the newest" lets go.
     * @param {string} runId
     * @param {ArchiveCell} cell
     */
    play(runId, cell) {
      if (!run || run.id !== runId) return;
      const key = `cell:${cell.index}`;
      let entry = entries.find((e) => e.key === key);
      if (!entry) {
        entry = { key, kind: /** @type {const} */ ('cell'), runId, name: run.creature, generation: 0, cell: { index: cell.index, label: cell.label }, fitness: { total: cell.fitness }, goalReached: cell.goalReached };
        entries.push(entry);
      }
      followOff(`archive cell ${cell.index}`);
      load(entry);
    },
    /**
     * A run's improved elite (its `elite` event).
     * @param {string} runId
     * @param {{ generation: number, fitness: { total: number }, goalReached?: boolean }} e
     */
    addElite(runId, e) {
      if (!run || run.id !== runId || entries.some((x) => x.key === `run:${e.generation}`)) return;
      const entry = { key: `run:${e.generation}`, kind: /** @type {const} */ ('run'), runId, name: run.creature, generation: e.generation, fitness: e.fitness, goalReached: e.goalReached };
      entries.push(entry);
      if (follow.checked) {
        renderList(shown ? shown.entry.key : '');
        load(entry, { auto: true });
      } else {
        if (!shown && !list.value) {
          placeholder = `pick an elite of run ${runId} ("follow the newest" is off)`;
          show(null, null);
        } else renderList(shown ? shown.entry.key : list.value);
      }
    },
  };
}
