// @ts-check
// The population panel, in one of two modes. The timelapse (the default)
// plays every generation's champion in order, each against the best before
// it, each in a few seconds, so that a user sees generation 10 beat
// generation 5, during the run and after it (population-timelapse.js). The
// live mode shows the latest generation whole: every creature moving at
// once on one ground, simulated in this page from the genomes the server
// streams (population-stream.js), and it skips the generations that came
// in while one played, and says so. Either way the simulation is this
// page's (population-sim.js), to the server's exact fitness, and the
// drawing overlaid (population-draw.js). Evolution never waits for it,
// unless "wait for the view" is ticked (watch mode): then the run breeds no
// generation until this view has played the one before to its end, and the
// view says so to the run (POST /api/runs/ID/shown/N, lib/run/view-gate.js).
// It waits only on a view someone can see: scrolled off screen or in a
// hidden tab, the view neither simulates nor plays, so it tells the run to
// go on without it until it is back (a user who scrolls to the form must
// not stall the run).
import { debug } from './debug.js';
import { DEFAULT_STYLE } from '../lib/render/style.js';
import { planFrames } from '../lib/render/view.js';
import { heightAt } from '../lib/terrain/geometry.js';
import { api, runPath } from './api.js';
import { load, save } from './storage.js';
import { autoSize, drawPlaceholder } from './canvas-size.js';
import { createPopulationStream } from './population-stream.js';
import { createGenerationSimulation } from './population-sim.js';
import { createTimelapse } from './population-timelapse.js';
import { createBoard } from './population-board.js';
import { drawPopulation } from './population-draw.js';
import { HOME } from './home.js';
import { within } from './dom.js';

/** @typedef {import('./population-sim.js').PopulationEvent} PopulationEvent */
/** @typedef {import('./population-sim.js').SimulatedCreature} SimulatedCreature */
/** @typedef {Awaited<ReturnType<typeof createGenerationSimulation>>} GenerationSimulation */
/**
 * @typedef {object} ShownGeneration  the generation playing
 * @property {GenerationSimulation} sim
 * @property {SimulatedCreature[]} individuals  best first
 * @property {SimulatedCreature | undefined} best  the best so far (the run's elite), drawn beside them
 * @property {import('../lib/render/view.js').FramePlan} plan
 * @property {number} clock  s of its walk
 * @property {number} duration  s: its longest walk
 * @property {{ x: number, y: number } | null} camera
 * @property {boolean} [acknowledged]  told to a run that waits for this view
 */
/**
 * @typedef {object} ViewedRun  the run on screen
 * @property {string} id
 * @property {unknown} config  its resolved config, or none when it cannot be read
 * @property {unknown} skeleton  its skeleton document, once fetched
 * @property {boolean} live
 * @property {string} state
 */
/** @typedef {{ id: string, config?: unknown, live?: boolean, state: string }} RunSummary  a run as the runs list has it */

// where a generation was evaluated, against which the page's own simulation of it is checked
const EVALUATED_ON = HOME === 'browser' ? "this page's workers" : 'the server';

const STYLE = { ...DEFAULT_STYLE, textSize: 12 };
/** ms of each animation frame spent simulating the next generation: the rest draws, and answers the user */
const BUDGET_MS = 8;
/** s the end of a generation is held before the next one (or the same again) */
const HOLD_END = 0.6;
const SPEEDS = ['1', '2', '4', '16', 'max'];
/** s of the wall a champion's whole run takes in the timelapse at 1× (a 20 s walk at 7×): 200 generations in 10 minutes, in under one at 16× */
const SLICE_S = 3;
/** rows of the leaderboard */
const BOARD_ROWS = 8;
/** generations whose showing the page remembers (for the tests and the panel's count) */
const SHOWN_KEPT = 5000;
/**
 * What the browser tests read of this view (debug.js): the generation shown and how it is drawn.
 * @typedef {object} PopulationCounters
 * @property {number | null} generation  shown
 * @property {number} size  of the generation
 * @property {number} creatures  drawn
 * @property {number} exact  of those scored, how many matched the run's own scores
 * @property {number} scored
 * @property {number | null} runGeneration  the latest the run announced
 * @property {number} skipped  generations never begun: a newer one came first
 * @property {number} clock  s of the shown generation's walk
 * @property {boolean} paused
 * @property {string} speed
 * @property {number} drawn  frames
 * @property {number} fps
 * @property {number} msPerFrame
 * @property {number} worstFrameMs
 * @property {number} simulateMs
 * @property {string} [simulatedOn]  where the generation was simulated (population-sim.js)
 * @property {number | null} leaderDistance  m
 * @property {boolean} watching
 * @property {string} label
 * @property {string} mode  'live' or 'timelapse'
 * @property {number[]} shownGenerations
 * @property {number} followed  the creature the camera follows
 * @property {boolean} waiting  watch mode: whether the run waits for this view (only while the view can be seen)
 * @property {number[]} acknowledged  the generations this view told the run it showed
 */

const metres = (/** @type {number} */ v) => `${v.toFixed(2)} m`;
const seconds = (/** @type {number} */ v) => `${v.toFixed(1)} s`;

/**
 * @param {object} options
 * @param {HTMLElement} options.root  the panel (#population-panel): every element of the view is looked up under it
 * @param {(generation: number, metres: number) => void} [options.onMeasured]  told how far each
 *   generation's champion walked, as it is simulated here
 */
export function createPopulationView({ root, onMeasured = () => {} }) {
  const { part, partOf } = within(root);
  const canvas = partOf('population-view', HTMLCanvasElement);
  const watch = partOf('population-watch', HTMLInputElement);
  const waitBox = partOf('population-wait', HTMLInputElement);
  // the tab's choice, as its run is: a reload that comes back to a run comes back to waiting for it
  waitBox.checked = load('session', 'population-wait') === true;
  const speedBox = partOf('population-speed', HTMLSelectElement);
  const pauseButton = partOf('population-pause', HTMLButtonElement);
  const modeBox = partOf('population-mode', HTMLSelectElement);
  const fromBox = partOf('population-from', HTMLInputElement);
  // the mode is the tab's, as its run is: a reload comes back to what the user chose
  const keptMode = load('session', 'population-mode');
  if (keptMode === 'live' || keptMode === 'timelapse') modeBox.value = keptMode;
  // the static page opens on the latest generation, which its own runner feeds as it evolves; its timelapse is a pick away
  else if (HOME === 'browser') modeBox.value = 'live';
  const latestButton = part('population-latest');
  const statusLine = part('population-status');
  const rateLine = part('population-rate');
  latestButton.hidden = modeBox.value === 'timelapse';
  const size = autoSize(canvas, () => { if (shown) shown.plan = planOf(shown.sim); });
  /** @type {PopulationCounters} */
  const counters = {
    generation: null, size: 0, creatures: 0, exact: 0, scored: 0, runGeneration: null, skipped: 0, clock: 0, paused: false, speed: '1',
    drawn: 0, fps: 0, msPerFrame: 0, worstFrameMs: 0, simulateMs: 0, leaderDistance: null, watching: false, label: '',
    mode: modeBox.value, shownGenerations: [], followed: 0,
    /** watch mode: whether the run waits for this view, and the generations this view told it it showed */
    waiting: false, acknowledged: [],
  };
  const exposed = debug.population = counters;
  const timelapsing = () => modeBox.value === 'timelapse';
  const timelapse = createTimelapse(() => { begin(); status(); fromRange(); });
  /** @type {Map<number, { fitness: number, metres: number }>} each champion the timelapse has shown, measured: its generation's score and metres (for the leaderboard) */
  const champions = new Map();
  const board = createBoard(partOf('population-board', HTMLOListElement), part('population-board-title'), (key) => {
    if (timelapsing()) {
      timelapse.playFrom(key);
      restart();
    } else {
      followed = key;
      lastLabel = 0;
      rankBoard();
    }
  });
  /** The leaderboard of what is shown: the generation's creatures, or the champions seen so far. */
  function rankBoard() {
    if (!shown) { board.show('', [], ''); return; }
    const generation = shown.sim.generation;
    if (timelapsing()) {
      const rows = [...champions.entries()].sort((a, b) => b[1].fitness - a[1].fitness || a[0] - b[0]).slice(0, BOARD_ROWS)
        .map(([g, c]) => ({ key: g, name: `gen. ${g}`, fitness: c.fitness, metres: c.metres, current: g === generation }));
      board.show(`best champions of ${champions.size} shown (m, points)`, rows, 'play');
    } else {
      // a click follows a creature for the generation on screen: the next one is other individuals
      const rows = shown.individuals.slice(0, BOARD_ROWS).map((c, i) => ({ key: i, name: `no. ${i + 1}`, fitness: c.fitness, metres: endDistance(c), current: i === followed }));
      board.show(`generation ${shown.sim.generation}, best first (m, points)`, rows, 'follow');
    }
  }

  /** @type {ViewedRun | null} the run on screen: its id, config and skeleton (fetched once) */
  let run = null;
  /** @type {string | null} */
  let runKey = null;
  let token = 0;
  /** the run's own token: a restart of what is shown (token) must not drop its skeleton on its way */
  let runToken = 0;
  /** @type {PopulationEvent | null} the newest population event not yet begun */
  let latest = null;
  /** @type {GenerationSimulation | 'loading' | null} the generation being simulated, or 'loading' while the engine loads */
  let simulating = null;
  /** @type {GenerationSimulation | null} a generation simulated, waiting for the one playing to end */
  let ready = null;
  let skipNow = false;
  /** the rank (0: the best) of the creature the camera follows, drawn solid */
  let followed = 0;
  /** @type {ShownGeneration | null} the generation playing: its simulation, frame plan, clock and camera */
  let shown = null;
  let paused = false;
  let inView = false;
  /** watch mode: a run this page has just shown may be waiting already (started so through startsWaiting, or a reload's), whatever this view has told it since */
  let waitUnknown = false;
  let problem = '';
  let feed = 'closed';

  const planOf = (/** @type {GenerationSimulation} */ sim) => planFrames(sim.creatures[0].trajectory, { width: size.width, height: size.height, fps: 30, style: STYLE });

  // ---------- what arrives ----------
  const stream = createPopulationStream((g) => {
    exposed.runGeneration = g.generation;
    if (latest) exposed.skipped += 1; // never begun: a newer one came first
    latest = g;
    begin();
    status();
  }, (state) => { feed = state; status(); });

  async function begin() {
    // one generation ahead at most: simulating more while one waits its turn would be work thrown away
    if (simulating || ready || !run?.skeleton) return;
    const g = timelapsing() ? timelapse.take() : latest;
    if (!g) return;
    if (!timelapsing()) latest = null;
    const mine = token;
    simulating = 'loading';
    try {
      const sim = await createGenerationSimulation(run, g);
      if (mine !== token) return;
      simulating = sim;
    } catch (e) {
      if (mine !== token) return;
      simulating = null;
      problem = `could not simulate in this page: ${/** @type {Error} */ (e).message}`;
      status();
    }
  }

  /** @param {GenerationSimulation} sim */
  function show(sim) {
    const individuals = sim.creatures.filter((c) => c.kind === 'individual');
    shown = {
      sim, individuals, best: sim.creatures.find((c) => c.kind === 'elite'), plan: planOf(sim), clock: 0,
      duration: Math.max(...sim.creatures.map((c) => c.duration)), camera: null,
    };
    exposed.generation = sim.generation;
    exposed.size = sim.size;
    exposed.creatures = individuals.length;
    exposed.exact = sim.creatures.filter((c) => c.exact).length;
    exposed.scored = sim.creatures.length;
    exposed.simulateMs = sim.spent;
    exposed.simulatedOn = sim.where;
    exposed.shownGenerations.push(sim.generation);
    // the best score of its generation is its champion, in either mode
    if (individuals[0]) onMeasured(sim.generation, endDistance(individuals[0]));
    if (timelapsing() && individuals[0]) {
      champions.set(sim.generation, { fitness: individuals[0].fitness, metres: endDistance(individuals[0]) });
      if (champions.size > SHOWN_KEPT) champions.delete(/** @type {number} */ (champions.keys().next().value));
    }
    followed = 0;
    rankBoard();
    if (exposed.shownGenerations.length > SHOWN_KEPT) exposed.shownGenerations.shift();
    if (timelapsing()) fromBox.value = String(sim.generation);
    problem = '';
    status();
    begin();
  }

  // ---------- what the panel says ----------
  function status() {
    /** @type {string} */
    let text;
    if (!run) text = 'no run shown: start one, or open a live run from the list';
    else if (problem) text = problem;
    else if (timelapsing()) text = timelapseStatus();
    // a run that ended while its last generation plays keeps playing it (below); one opened over says so
    else if (!run.live && !shown) text = `run ${run.id} is ${run.state}: its generations were shown as it evolved; pick "timelapse" to watch every generation's champion again`;
    else if (feed === 'unavailable' && !shown) text = `run ${run.id} is not in this studio's memory, so its generations' genomes were not kept: the view shows a run this studio is running or has just run`;
    else if (!watch.checked && !shown) text = 'not watching: tick "watch live" to see each generation';
    else if (!shown) text = simulating || latest ? 'simulating the latest generation in this page…' : `waiting for the first generation of run ${run.id}`;
    else {
      const s = shown.sim;
      const failed = s.failed ? ` (${s.failed} failed on the server, not drawn)` : '';
      const exact = exposed.exact === exposed.scored ? `all ${exposed.scored} scored exactly as on ${EVALUATED_ON}` : `${exposed.exact} of ${exposed.scored} scored exactly as on ${EVALUATED_ON}`;
      const over = feed === 'done' && !latest && !simulating && !ready ? ' · the run is over: this is its last generation' : '';
      text = `generation ${s.generation}: ${shown.individuals.length} creatures of ${s.size}${failed} and the best so far, simulated in this browser; ${exact}${over}`;
    }
    if (statusLine.textContent !== text) statusLine.textContent = text;
  }
  function timelapseStatus() {
    if (timelapse.problem) return timelapse.problem;
    const span = timelapse.span;
    const kept = timelapse.source === 'elites'
      ? 'its improved elites (this studio no longer holds its every champion)'
      : timelapse.stride > 1 ? `every ${timelapse.stride === 2 ? '2nd' : `${timelapse.stride}th`} generation's champion (a long run's share)` : 'every generation\'s champion';
    // status() asks only with a run on screen
    const runId = /** @type {ViewedRun} */ (run).id;
    if (!shown) return span ? `timelapse of run ${runId}: simulating the champion of generation ${span[0]} in this page…` : `timelapse of run ${runId}: waiting for its first generation`;
    const c = shown.individuals[0];
    const exact = exposed.exact === exposed.scored ? `scored exactly as on ${EVALUATED_ON}` : `${exposed.exact} of ${exposed.scored} scored exactly as on ${EVALUATED_ON}`;
    const end = timelapse.ended && !ready && !simulating ? ' · the timelapse is at its end: pick a generation to play from' : '';
    return `timelapse of ${kept}: generation ${shown.sim.generation} of ${span ? span[1] : '?'}, ${c ? `${metres(endDistance(c))} in ${seconds(c.duration)}` : 'failed'}; simulated here, ${exact}${end}`;
  }
  /** The generation picker spans the champions on hand. */
  function fromRange() {
    const span = timelapse.span;
    fromBox.disabled = !span || !timelapsing();
    fromBox.min = String(span?.[0] ?? 0);
    fromBox.max = String(span?.[1] ?? 0);
    fromBox.setAttribute('aria-valuetext', `generation ${fromBox.value}`);
  }

  let lastRate = 0;
  /** @type {number[]} ms between the last frames */
  const gaps = [];
  /** @param {DOMHighResTimeStamp} now */
  function rate(now) {
    if (now - lastRate < 500) return;
    lastRate = now;
    const mean = gaps.length ? gaps.reduce((a, b) => a + b, 0) / gaps.length : 0;
    exposed.msPerFrame = mean;
    exposed.fps = mean ? 1000 / mean : 0;
    exposed.worstFrameMs = gaps.length ? Math.max(...gaps) : 0;
    const sim = typeof simulating === 'object' && simulating ? ` · simulating generation ${simulating.generation}: ${simulating.done} of ${simulating.total}` : '';
    // here, not in the status line: it changes with every generation, and a live region that did would chatter
    const behind = shown && exposed.runGeneration !== null && exposed.runGeneration > shown.sim.generation ? ` · the run is at generation ${exposed.runGeneration}` : '';
    rateLine.textContent = shown ? `drawing at ${exposed.fps.toFixed(0)} frames a second (${mean.toFixed(1)} ms each)${behind}${sim}${exposed.skipped ? ` · ${exposed.skipped} generations skipped to keep up` : ''}` : sim.slice(3);
  }

  let lastLabel = 0;
  /**
   * @param {DOMHighResTimeStamp} now
   * @param {number} leaderDistance  m
   */
  function describe(now, leaderDistance) {
    if (now - lastLabel < 500) return;
    lastLabel = now;
    let text = 'population view: nothing shown yet';
    if (shown && timelapsing()) {
      const c = shown.individuals[0];
      const b = shown.best && shown.best.generation !== shown.sim.generation ? shown.best : null;
      text = `generation ${shown.sim.generation}: champion, ${c ? `${metres(endDistance(c))} in ${seconds(c.duration)}` : 'failed'}${b ? `; best before it (generation ${b.generation}) ${metres(endDistance(b))}` : ''}${paused ? ', paused' : ''}`;
    } else if (shown) {
      const b = shown.best;
      const bestAt = b ? `, best so far (generation ${b.generation}) ${metres(distanceOf(b, frameOf(b)))}` : '';
      text = `population of generation ${shown.sim.generation}: ${shown.individuals.length} creatures, leader ${metres(leaderDistance)} from the start${bestAt}${paused ? ', paused' : ''}`;
    }
    if (canvas.getAttribute('aria-label') !== text) canvas.setAttribute('aria-label', text);
    exposed.label = text;
  }

  // ---------- playing ----------
  // (only while a generation is shown)
  const frameOf = (/** @type {SimulatedCreature} */ c) => {
    const t = c.trajectory;
    return Math.min(t.frameCount - 1, Math.floor(/** @type {ShownGeneration} */ (shown).clock / (t.timeStep * t.every)));
  };
  const headOf = (/** @type {SimulatedCreature} */ c, /** @type {number} */ f) => c.trajectory.poses[(f * c.trajectory.bodies.length + c.trajectory.bodies.length - 1) * 3];
  const distanceOf = (/** @type {SimulatedCreature} */ c, /** @type {number} */ f) => headOf(c, f) - c.trajectory.startX;
  /** Where its head got to: the distance it walked, in metres. */
  const endDistance = (/** @type {SimulatedCreature} */ c) => distanceOf(c, c.trajectory.frameCount - 1);
  const speedValue = () => speedBox.value;


  /**
   * @param {DOMHighResTimeStamp} now
   * @param {number} dt  s of simulated time since the last frame
   */
  function draw(now, dt) {
    if (!shown) {
      drawPlaceholder(size, statusLine.textContent, STYLE);
      describe(now, 0);
      return;
    }
    const frames = shown.individuals.map((c) => frameOf(c));
    // the leader is the best score (the server sends them best first), not the head furthest ahead now,
    // which under a profile that pays for more than distance is often not the best; or the one the user follows
    const lead = Math.min(followed, frames.length - 1);
    const leader = shown.individuals[lead] ?? shown.best;
    const leaderFrame = frames[lead] ?? frameOf(/** @type {SimulatedCreature} */ (shown.best));
    // the camera follows the leader's middle, catching up over the style's lag (in simulated time)
    const t = leader.trajectory;
    const n = t.bodies.length;
    let sum = 0;
    for (let b = 0; b < n; b++) sum += t.poses[(leaderFrame * n + b) * 3];
    const target = sum / n;
    const targetY = t.terrain ? heightAt(t.terrain.ground, target) : 0;
    const k = shown.camera ? 1 - Math.exp(-dt / STYLE.cameraLag) : 1;
    shown.camera = shown.camera ? { x: shown.camera.x + (target - shown.camera.x) * k, y: shown.camera.y + (targetY - shown.camera.y) * k } : { x: target, y: targetY };
    const dist = distanceOf(leader, leaderFrame);
    const tl = timelapsing();
    // the first champion of a timelapse has none before it to beat
    const bestShown = shown.best && !(tl && shown.best.generation === shown.sim.generation) ? shown.best : null;
    // the best so far found in this very generation is its leader (the same genome): drawn as one
    const isLeader = bestShown !== null && !tl && bestShown.generation === shown.sim.generation && bestShown.fitness === leader.fitness;
    const best = bestShown ? { trajectory: bestShown.trajectory, frame: frameOf(bestShown), label: `${tl ? 'best before' : 'best so far'} · generation ${bestShown.generation}`, isLeader } : null;
    const speed = speedValue() === 'max' ? 'max' : `${speedValue()}×`;
    drawPopulation(size.ctx, {
      ghosts: shown.individuals.flatMap((c, i) => (i === lead ? [] : [{ trajectory: c.trajectory, frame: frames[i] }])),
      leader: { trajectory: t, frame: leaderFrame, label: tl ? `generation ${shown.sim.generation}'s champion · ${metres(dist)}` : `${lead === 0 ? 'leader' : `rank ${lead + 1}`} · ${metres(dist)}` }, best,
      cameraX: shown.camera.x, cameraY: shown.camera.y, scale: shown.plan.scale, groundY: shown.plan.groundY, width: size.width, height: size.height,
      overlay: [tl ? `timelapse · generation ${shown.sim.generation}` : `generation ${shown.sim.generation} · ${shown.individuals.length} creatures`, `t = ${Math.min(shown.clock, shown.duration).toFixed(1)} s · ${paused ? 'paused' : speed}`],
    }, STYLE);
    exposed.leaderDistance = dist;
    exposed.followed = lead;
    describe(now, dist);
  }

  let last = performance.now();
  /** @param {DOMHighResTimeStamp} now */
  function tick(now) {
    const dt = Math.min(0.25, (now - last) / 1000);
    gaps.push(now - last);
    if (gaps.length > 120) gaps.shift();
    last = now;
    // off screen nothing is simulated or drawn: the feed stays open (it only keeps the latest
    // generation), so that a layout that moves the panel does not cost the page its run
    if (inView && simulating && simulating !== 'loading') {
      try {
        simulating.work(now + BUDGET_MS);
      } catch (e) {
        problem = `could not simulate generation ${simulating.generation} in this page: ${/** @type {Error} */ (e).message}`;
        simulating = null;
        status();
        begin(); // the next generation, if one has come, on an engine that is sound
      }
      // (begin() above may have set it loading the next)
      if (typeof simulating === 'object' && simulating?.finished) {
        ready = simulating;
        simulating = null;
      }
    }
    const max = speedValue() === 'max';
    // the timelapse plays a champion's whole run in SLICE_S of the wall at 1×
    const pace = shown && timelapsing() ? Math.max(1, shown.duration / SLICE_S) : 1;
    const step = paused || !inView ? 0 : dt * pace * (max ? 16 : Number(speedValue()));
    if (shown) shown.clock += step;
    const over = shown && shown.clock > shown.duration + HOLD_END * pace;
    if (over && shown && !shown.acknowledged) { shown.acknowledged = true; acknowledge(shown.sim.generation); }
    if (timelapsing() && !simulating && !ready) begin();
    if (ready && (!shown || (max && !timelapsing()) || over || skipNow)) {
      const next = ready;
      ready = null;
      skipNow = false;
      show(next);
    } else if (over && shown) shown.clock = 0; // nothing newer yet: the same generation again
    exposed.clock = shown?.clock ?? 0;
    // nobody sees a canvas off screen: it is not drawn
    if (inView) { draw(now, step); exposed.drawn += 1; }
    rate(now);
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);

  // ---------- watch mode ----------
  /** Whether a run should wait for this view: the box says so, and someone can see the view. */
  const waitsNow = () => waitBox.checked && watch.checked && inView && document.visibilityState === 'visible';
  /** Whether the run on screen should wait for this view: asked of the run whenever that changes. */
  function waitWanted() {
    const on = Boolean(run?.live) && waitsNow();
    if (on === exposed.waiting && !waitUnknown) return;
    waitUnknown = false;
    exposed.waiting = on;
    // a run that is over waits for nobody; one that ended meanwhile answers 409: nothing to say
    if (run?.live) api(runPath(run.id, '/watch'), { on }).catch(() => {});
  }
  /** This view has played generation `generation` to its end: a run that waits for it may breed the next. */
  /** @param {number} generation */
  function acknowledge(generation) {
    if (!exposed.waiting || !run?.live) return;
    exposed.acknowledged.push(generation);
    if (exposed.acknowledged.length > SHOWN_KEPT) exposed.acknowledged.shift();
    api(runPath(run.id, `/shown/${generation}`), {}).catch(() => {});
  }
  waitBox.onchange = () => { save('session', 'population-wait', waitBox.checked); waitWanted(); };

  // ---------- controls ----------
  function wanted() {
    const on = Boolean(run) && watch.checked && document.visibilityState === 'visible';
    exposed.watching = on;
    // the timelapse reads the champions, not the feed: a page that plays it costs the run nothing
    stream.want(on && !timelapsing() && Boolean(run?.live));
    waitWanted();
    status();
  }
  new IntersectionObserver(([e]) => { inView = e.isIntersecting; wanted(); }).observe(canvas);
  document.addEventListener('visibilitychange', wanted);
  watch.onchange = wanted;
  const setPaused = (/** @type {boolean} */ on) => {
    paused = on;
    exposed.paused = on;
    pauseButton.textContent = on ? 'play' : 'pause';
    pauseButton.setAttribute('aria-pressed', String(on));
    lastLabel = 0;
  };
  pauseButton.onclick = () => setPaused(!paused);
  speedBox.onchange = () => { exposed.speed = speedBox.value; };
  const skip = () => {
    if (ready) { const next = ready; ready = null; show(next); } else skipNow = true;
  };
  latestButton.onclick = skip;
  /** Drops what is simulated and shown: the mode or the generation to play from changed. */
  function restart() {
    token += 1;
    simulating = null;
    ready = null;
    shown = null;
    latest = null;
    followed = 0;
    Object.assign(exposed, { generation: null, creatures: 0, exact: 0, scored: 0 });
    rankBoard();
    const mine = token;
    // a simulation under way for the old choice finishes into nothing (its token is old)
    Promise.resolve().then(() => { if (mine === token) begin(); });
  }
  // a click on a creature in the live view follows it: the one whose head is nearest the click
  canvas.addEventListener('click', (e) => {
    if (!shown || timelapsing() || !shown.camera) return;
    const r = canvas.getBoundingClientRect();
    const x = e.clientX - r.left;
    const y = e.clientY - r.top;
    const { camera, plan } = shown;
    const sx = (/** @type {number} */ v) => size.width / 2 + (v - camera.x) * plan.scale;
    const sy = (/** @type {number} */ v) => plan.groundY - (v - camera.y) * plan.scale;
    let pick = -1;
    let near = 40; // px: a click further from every head picks none
    shown.individuals.forEach((c, i) => {
      const t = c.trajectory;
      const f = frameOf(c);
      const h = (f * t.bodies.length + t.bodies.length - 1) * 3;
      const d = Math.hypot(sx(t.poses[h]) - x, sy(t.poses[h + 1]) - y);
      if (d < near) { near = d; pick = i; }
    });
    if (pick < 0) return;
    followed = pick;
    lastLabel = 0;
    rankBoard();
  });
  modeBox.onchange = () => {
    exposed.mode = modeBox.value;
    save('session', 'population-mode', modeBox.value);
    latestButton.hidden = timelapsing();
    if (timelapsing() && exposed.generation !== null) timelapse.playFrom(exposed.generation);
    restart();
    fromRange();
    wanted();
  };
  fromBox.oninput = () => {
    fromBox.setAttribute('aria-valuetext', `generation ${fromBox.value}`);
    timelapse.playFrom(Number(fromBox.value));
    restart();
    status();
  };
  canvas.addEventListener('keydown', (e) => {
    const i = SPEEDS.indexOf(speedBox.value);
    if (e.key === ' ') setPaused(!paused);
    else if (e.key === '+' || e.key === '=') speedBox.value = SPEEDS[Math.min(SPEEDS.length - 1, i + 1)];
    else if (e.key === '-') speedBox.value = SPEEDS[Math.max(0, i - 1)];
    else if (e.key === 'End') skip();
    else return;
    exposed.speed = speedBox.value;
    e.preventDefault();
  });

  return {
    /** Whether a run started now should wait for this view from its first generation (asked later, it would be ahead already). */
    startsWaiting: waitsNow,
    /** The run on screen has ended: its list of champions is complete once read. */
    ended() {
      timelapse.live = false;
      if (run) { run.live = false; run.state = 'over'; }
      wanted();
    },
    /**
     * The page now shows run `s` (a run summary), or none.
     * @param {RunSummary | null} s
     */
    async setRun(s) {
      // the same run, still going: nothing new, unless it stopped since and has been resumed (a new feed)
      const key = s ? `${s.id} ${Boolean(s.live)}` : null;
      if (key === runKey && !(s?.live && stream.over)) return;
      runKey = key;
      token += 1;
      runToken += 1;
      const mine = runToken;
      // the run shown until now need not wait for this view any more
      if (exposed.waiting && run?.live) api(runPath(run.id, '/watch'), { on: false }).catch(() => {});
      run = s ? { id: s.id, config: s.config, skeleton: null, live: Boolean(s.live), state: s.state } : null;
      // a new run has been asked nothing by this view yet (wanted() below asks it to wait, or not, if the box says
      // so), but it may wait already: started waiting (startsWaiting, while this view was seen) or told so before a reload
      exposed.waiting = false;
      waitUnknown = Boolean(s?.live) && waitBox.checked && watch.checked;
      followed = 0;
      champions.clear();
      timelapse.setRun(s?.config ? s : null);
      fromRange();
      latest = null;
      simulating = null;
      ready = null;
      shown = null;
      problem = '';
      feed = 'closed';
      Object.assign(exposed, { generation: null, creatures: 0, exact: 0, scored: 0, runGeneration: null, skipped: 0 });
      // a run that is over has no feed to ask for (a run read from its directory never had one): no 404 in the console
      stream.setRun(null);
      stream.setRun(s?.live ? s.id : null);
      wanted();
      if (!run) return;
      if (!run.config) { problem = `the settings of run ${run.id} cannot be read: its population cannot be simulated`; status(); return; }
      try {
        const skeleton = await api(runPath(run.id, '/skeleton'));
        if (mine !== runToken) return;
        run.skeleton = skeleton;
        begin();
        status();
      } catch (e) {
        if (mine !== runToken) return;
        problem = `could not read the creature of run ${run.id}: ${/** @type {Error} */ (e).message}`;
        status();
      }
    },
  };
}
