// @ts-check
// Runs in the static page: the studio server's run manager
// (lib/node/studio/runs.js) rebuilt on what a browser has. The same core
// evolveGenerations drives each run, its individuals evaluated on Web
// Workers (worker-evaluator.js), its generations and elites kept in
// IndexedDB (run-store.js) as the server keeps them in a run folder, and
// announced to the page's event streams with the server's events. A run is
// held by a Web Lock while a tab runs it, so that a second tab lists it as
// running elsewhere, and a run whose tab went away (a reload, a closed tab)
// is listed as stopped, to be resumed from its last generation's state.
import {
  evolveGenerations, createEliteDocument, simulationOptions, goalLevelFor, studioSkeleton, studioConfig, parseStudioElite,
  checkRunRequest, replayReply, SkelevoError, OPTIMIZERS, createViewGate, FLAT, groundOfDocument,
} from '../../lib/core-internals.js';
import { runIsComplete } from '../../lib/run/evolve.js';
import { archiveDocument, checkArchiveShape } from '../../lib/run/archive-document.js';
import { estimateRun } from '../../lib/run/estimate.js';
import { keepsChampions, championStride } from '../../lib/run/champions.js';

import { createWorkerEvaluator, browserWorkers } from './worker-evaluator.js';
import { loadEigen } from './eigen.js';
import { readRunFolder } from './run-folder-read.js';

/** Champions one GET answers with at most, as the server's (lib/node/studio/champions.js) */
const CHAMPIONS_PAGE = 100;

/** Runs going at once in one page: each has its own workers, and more would only share the same cores. */
export const MAX_LIVE_RUNS = 2;
/** The population view's bounds, the server's (lib/node/studio/population-feed.js): the best 200 of a generation at most. */
const FEED_INDIVIDUALS = 200;
const LOCK = (/** @type {string} */ id) => `skelevo-run:${id}`;
const LIVE = new Set(['running', 'paused']);

const stamp = (/** @type {Date} */ d) => [d.getFullYear(), d.getMonth() + 1, d.getDate()].map((n) => String(n).padStart(2, '0')).join('')
  + `-${[d.getHours(), d.getMinutes(), d.getSeconds()].map((n) => String(n).padStart(2, '0')).join('')}`;
// as lib/node/runs/slug.js makes a run's directory name: the id becomes a folder's name when downloaded
const slug = (/** @type {unknown} */ name) => String(name).replace(/[^\w-]+/g, '-').replace(/-{2,}/g, '-').replace(/^-+|-+$/g, '').slice(0, 60).replace(/-+$/, '') || 'creature';

/** @typedef {(type: string, data: unknown) => void} Listener  an event stream's reader: the event's name and its data */

/**
 * @param {object} o
 * @param {Awaited<ReturnType<typeof import('./run-store.js').openRunStore>>} o.store
 * @param {() => Promise<import('../../lib/simulation/physics-adapter.js').Engine>} o.engine  the page's own engine (the elites' gait and their replays)
 * @param {(message: string, details?: { status?: number, path?: string }) => Error} o.fail  the page's ApiError
 * @param {number} [o.workers]
 */
export function createLocalRuns({ store, engine: pageEngine, fail, workers = browserWorkers() }) {
  /** @type {Map<string, Run>} */
  const runs = new Map();
  /** @type {Map<string, Trusted>} the stored records read back, checked within the studio's limits, by id and time of update */
  const checked = new Map();
  /** the archive last asked for, by id and generation: the panel asks for the map, then for a cell at a time */
  let lastArchive = { key: '', doc: /** @type {Promise<any> | null} */ (null) };

  /**
   * A stored record as the page may trust it: its skeleton and settings
   * within the studio's limits (what is in IndexedDB was written by a page,
   * but any script of this origin could have written anything there).
   * @typedef {{ record: any, model: import('../../lib/creature/skeleton.js').SkeletonModel, config: import('../../lib/run/config.js').RunConfig, error?: undefined }} Readable
   * @typedef {Readable | { record: any, error: string, model?: undefined, config?: undefined }} Trusted
   * @param {any} record
   * @returns {Trusted}
   */
  function trusted(record) {
    const key = `${record?.id}@${record?.updated}`;
    if (checked.has(key)) return /** @type {Trusted} */ (checked.get(key));
    /** @type {Trusted} */
    let out;
    try {
      if (!record || typeof record.id !== 'string' || record.id.length > 200) throw new SkelevoError('not a run record', { path: 'id' });
      const model = studioSkeleton(record.skeleton);
      const config = studioConfig(record.config);
      out = { record, model, config };
    } catch (e) {
      out = { record, error: String(e) };
    }
    checked.set(key, out);
    return out;
  }

  async function heldElsewhere() {
    try {
      const q = await navigator.locks.query();
      return new Set((q.held ?? []).map((l) => l.name));
    } catch {
      return new Set();
    }
  }

  /** The summary the server's list gives, of a record (and its run, if this page is running it). */
  /**
   * @param {any} record
   * @param {{ run?: any, elsewhere?: boolean, error?: string }} [o]
   */
  function summaryOf(record, { run = null, elsewhere = false, error } = {}) {
    let state = run?.state ?? record.state;
    // a run its tab left mid-way is stopped; one another tab holds is going there
    const interrupted = !run && LIVE.has(state) && !elsewhere;
    if (!run && LIVE.has(state)) state = elsewhere ? 'elsewhere' : 'stopped';
    if (error) state = 'unreadable';
    const config = record.config ?? {};
    return {
      id: record.id, dir: `this browser (IndexedDB): ${record.id}`, creature: record.creature, state,
      generations: record.generations ?? 0, planned: config.generations, generation: record.generation ?? null,
      bestFitness: record.bestFitness ?? null, firstGoalGeneration: record.firstGoalGeneration ?? null,
      goal: error ? null : goalLevelFor(config), seed: config.seed, config: error ? undefined : config, terrain: groundOfDocument(record.skeleton) ?? { kind: FLAT },
      resumable: state === 'stopped' && (record.generations ?? 0) > 0 && !record.imported, live: Boolean(run && LIVE.has(run.state)), updated: record.updated ?? 0,
      ...(state === 'elsewhere' ? { writer: 'another tab of this browser' } : {}),
      // its tab went away mid-run (the user did not stop it): that tab, reloaded, takes it up again
      ...(interrupted ? { interrupted: true } : {}),
      ...(error ? { error } : run?.error ? { error: run.error } : record.error ? { error: record.error } : {}),
    };
  }

  /** @param {string} id */
  async function recordOf(id) {
    const run = runs.get(id);
    if (run) return { record: run.record, run };
    const record = await store.getRun(id);
    if (!record) throw fail(`no run "${id}" in this browser`, { status: 404 });
    return { record, run: null };
  }

  /** @param {string} id */
  async function summary(id) {
    const { record, run } = await recordOf(id);
    const t = trusted(record);
    return summaryOf(record, { run, elsewhere: (await heldElsewhere()).has(LOCK(id)), error: t.error });
  }

  /**
   * The events a page's stream reads first: the run's generations and elites so far, from the store.
   * @param {any} record
   * @param {import('../../lib/run/config.js').RunConfig} config
   */
  async function history(record, config) {
    const limit = config.generations + 1; // no more lines than the run has generations, whatever the store holds
    const [gens, elites] = await Promise.all([store.lines(record.id, 'generation', limit), store.lines(record.id, 'elite', limit)]);
    const byGen = new Map(elites.map((e) => [e.n, e.data]));
    const events = [];
    for (const [k, { n, data }] of gens.entries()) {
      // a line that is not generation k's report ends the history there, as resume cuts off a torn line
      if (data === null || typeof data !== 'object' || n !== k || data.generation !== k || typeof data.elite !== 'number') break;
      events.push({ type: 'generation', data });
      const doc = byGen.get(n);
      if (doc) events.push({ type: 'elite', data: { generation: doc.generation, fitness: doc.fitness, goalReached: doc.goalReached } });
    }
    return events;
  }

  const endEvent = (/** @type {Run} */ run) => (run.state === 'failed' ? { type: 'failed', data: { error: run.error } }
    : { type: 'done', data: { state: run.state, generations: run.record.generations, firstGoalGeneration: run.record.firstGoalGeneration, dir: run.record.id } });

  /**
   * @param {Run} run
   * @param {{ type: string, data: unknown }} event
   */
  function announce(run, event) {
    run.log.push(event);
    for (const f of run.listeners) f(event.type, event.data);
  }

  function liveCount() {
    return [...runs.values()].filter((r) => LIVE.has(r.state)).length;
  }

  /**
   * A run this page is running, or has run since it opened.
   * @typedef {object} Run
   * @property {string} id
   * @property {any} record  its stored record, as it is after its last generation
   * @property {import('../../lib/creature/skeleton.js').SkeletonModel} model
   * @property {import('../../lib/run/config.js').RunConfig} config
   * @property {string} state
   * @property {string | undefined} error
   * @property {{ type: string, data: unknown }[]} log  its events so far, for a stream that opens late
   * @property {Set<Listener>} listeners
   * @property {Map<number, any>} elites  the improved elites' documents, by generation
   * @property {boolean} goalReached
   * @property {null | { promise: Promise<void>, resolve: () => void }} paused
   * @property {AbortController} controller
   * @property {Promise<void> | null} done
   * @property {any} population  the population view's latest generation (feed)
   * @property {Set<Listener>} watchers
   * @property {ReturnType<typeof createViewGate>} gate
   */

  /**
   * Runs a new run or a resumed one in this page, under its Web Lock.
   * @param {{ record: any, model: import('../../lib/creature/skeleton.js').SkeletonModel, config: import('../../lib/run/config.js').RunConfig, resume?: { state: unknown }, log?: { type: string, data: unknown }[] }} o
   * @returns {Run}
   */
  function launch({ record, model, config, resume, log = [] }) {
    const controller = new AbortController();
    /** @type {Run} */
    const run = {
      id: record.id, record, model, config, state: 'running', error: undefined, log, listeners: new Set(),
      /** @type {Map<number, any>} */ elites: new Map(), goalReached: false, paused: null, controller, done: null,
      // the population view's feed: the latest generation's genes, best first, and who watches it
      population: /** @type {any} */ (null), watchers: new Set(),
      // watch mode: the view of this page holds the run until it has shown each generation (lib/run/view-gate.js)
      gate: createViewGate(),
    };
    runs.set(run.id, run);
    const body = async () => {
      const engine = await pageEngine();
      const sim = simulationOptions(config);
      const eigen = OPTIMIZERS[config.optimizer]?.needsEigen ? await loadEigen() : undefined;
      const pool = createWorkerEvaluator({ model, simulation: sim, engine, workers });
      // The evaluator is the one place that has a generation's chromosomes with their results: the feed takes them there.
      /** @type {null | { chromosomes: number[][], results: import('../../lib/run/evaluator.js').EvaluationResult[] }} */
      let evaluated = null;
      /** @type {import('../../lib/run/evaluator.js').Evaluator} */
      const evaluator = {
        evaluate: async (chromosomes, options) => {
          const results = await pool.evaluate(chromosomes, options);
          evaluated = { chromosomes, results };
          return results;
        },
        close: () => pool.close(),
      };
      try {
        const steps = evolveGenerations({ model, engine, config, evaluator, signal: controller.signal, ...(eigen ? { eigen } : {}), ...(resume ? { resume: /** @type {any} */ (resume.state) } : {}) });
        for await (const step of steps) {
          const g = step.report.generation;
          const doc = step.improved ? createEliteDocument({ model, elite: step.elite, config, engine }) : null;
          if (doc) run.elites.set(g, doc);
          const r = run.record;
          run.record = {
            ...r, generations: g + 1, generation: g, bestFitness: step.report.elite, updated: Date.now(), state: run.state,
            firstGoalGeneration: r.firstGoalGeneration ?? (step.report.goalReached ? g : null),
          };
          // each generation's champions, as a run folder's champions.jsonl keeps them (lib/run/champions.js)
          const champions = step.champions && keepsChampions(g) ? step.champions : null;
          await store.addGeneration(run.record, { report: step.report, elite: doc, champions, checkpoint: { generation: g, state: step.state } });
          announce(run, { type: 'generation', data: step.report });
          if (doc) announce(run, { type: 'elite', data: { generation: doc.generation, fitness: doc.fitness, goalReached: doc.goalReached } });
          run.goalReached = step.elite.goalReached;
          if (evaluated) feed(run, g, evaluated, step.elite);
          evaluated = null;
          await run.gate.wait(g, controller.signal);
          if (run.paused) await run.paused.promise;
        }
        const complete = runIsComplete(config, run.record.generations, { goalReached: Boolean(run.goalReached) });
        run.state = controller.signal.aborted && !complete ? 'stopped' : 'finished';
      } finally {
        await evaluator.close();
      }
    };
    const locked = (/** @type {() => Promise<void>} */ f) => (globalThis.navigator?.locks ? navigator.locks.request(LOCK(run.id), f) : f());
    run.done = locked(body).catch((e) => {
      run.state = 'failed';
      run.error = String(e);
    }).then(async () => {
      for (const f of run.watchers) f('done', { state: run.state });
      run.watchers.clear();
      run.record = { ...run.record, state: run.state, updated: Date.now(), ...(run.error ? { error: run.error } : {}) };
      await store.putRun(run.record).catch(() => {});
      announce(run, endEvent(run));
    });
    return run;
  }

  /**
   * A generation for the population view, as the server's feed encodes it: best first, index breaking ties.
   * @param {Run} run
   * @param {number} generation
   * @param {{ chromosomes: number[][], results: import('../../lib/run/evaluator.js').EvaluationResult[] }} evaluated
   * @param {{ generation: number, fitness: { total: number }, chromosome: number[] }} elite
   */
  function feed(run, generation, { chromosomes, results }, elite) {
    const order = chromosomes.map((_, i) => i).sort((a, b) => results[b].fitness.total - results[a].fitness.total || a - b).slice(0, FEED_INDIVIDUALS);
    run.population = {
      generation, size: chromosomes.length, elite: { generation: elite.generation, fitness: elite.fitness.total, chromosome: elite.chromosome },
      individuals: order.map((i) => ({ index: i, fitness: results[i].fitness.total, ...(results[i].failed ? { failed: results[i].failed } : {}), chromosome: chromosomes[i] })),
      shown: order.length,
    };
    for (const f of run.watchers) f('population', run.population);
  }

  /** @param {Run} run */
  function unpause(run) {
    if (!run.paused) return;
    run.paused.resolve();
    run.paused = null;
    run.state = 'running';
    announce(run, { type: 'state', data: { state: 'running' } });
  }

  const api = {
    async list() {
      const records = await store.listRuns();
      const held = await heldElsewhere();
      const all = records.map((rec) => {
        const run = runs.get(rec.id);
        return summaryOf(run?.record ?? rec, { run, elsewhere: held.has(LOCK(rec.id)), error: trusted(rec).error });
      });
      return all.sort((a, b) => Number(b.live) - Number(a.live) || b.updated - a.updated);
    },
    summary,
    /**
     * POST /api/estimate: how long that run would take in this page, part of its
     * first generation timed on workers of its own (lib/run/estimate.js), as many as a run gets.
     */
    /** @param {unknown} body */
    async estimate(body) {
      const { model, config, watch } = checkRunRequest(body);
      const engine = await pageEngine();
      const eigen = OPTIMIZERS[config.optimizer]?.needsEigen ? await loadEigen() : undefined;
      const evaluator = createWorkerEvaluator({ model, simulation: simulationOptions(config), engine, workers });
      try {
        // a run starts workers of its own too: their start is part of its time
        return await estimateRun({ model, config, evaluator, workers, cold: true, ...(eigen ? { eigen } : {}) });
      } finally {
        await evaluator.close();
      }
    },
    /** POST /api/runs: checked as the server checks it (lib/run/run-request.js), then run here. */
    /** @param {unknown} body */
    async start(body) {
      if (liveCount() >= MAX_LIVE_RUNS) throw fail(`this page is running ${liveCount()} runs, as many as it runs at once (${MAX_LIVE_RUNS}): stop one, or wait for one to finish`, { status: 503 });
      const { model, config, watch } = checkRunRequest(body);
      const base = `${slug(model.name)}-${stamp(new Date())}`;
      let id = base;
      for (let n = 2; runs.has(id) || await store.getRun(id); n++) id = `${base}-${n}`;
      const now = Date.now();
      const record = { id, creature: model.name, skeleton: model.document, config, created: now, updated: now, state: 'running', generations: 0, generation: null, bestFitness: null, firstGoalGeneration: null };
      await store.putRun(record);
      const run = launch({ record, model, config });
      if (watch) run.gate.watch(true);
      return summaryOf(run.record, { run });
    },
    /** @param {string} id */
    async skeleton(id) {
      const { record } = await recordOf(id);
      const t = trusted(record);
      if (t.error !== undefined) throw fail(`run "${id}" cannot be read: ${t.error}`, { status: 404 });
      return t.model.document;
    },
    /** An improved elite's document: from memory, else the store, checked within the studio's limits. */
    /**
     * @param {string} id
     * @param {number} generation
     */
    async elite(id, generation) {
      const doc = runs.get(id)?.elites.get(generation) ?? (await store.line(id, 'elite', generation))?.data;
      if (!doc) throw fail(`run "${id}" has no elite from generation ${generation}`, { status: 404 });
      parseStudioElite(doc);
      return doc;
    },
    /**
     * @param {unknown} doc
     * @param {{ echo?: boolean }} [o]
     */
    async replay(doc, { echo = false } = {}) {
      parseStudioElite(doc);
      return replayReply(doc, await pageEngine(), { echo });
    },
    /** @param {string} id */
    async pause(id) {
      const run = runs.get(id);
      if (run?.state !== 'running') throw fail(`run "${id}" is not running: only a running run can be paused`, { status: 409 });
      let resolve = /** @type {() => void} */ (() => {});
      run.paused = { promise: new Promise((r) => { resolve = r; }), resolve };
      run.state = 'paused';
      announce(run, { type: 'state', data: { state: 'paused' } });
      return summaryOf(run.record, { run });
    },
    /** @param {string} id */
    async stop(id) {
      const run = runs.get(id);
      if (!run || !LIVE.has(run.state)) return summary(id);
      run.controller.abort();
      unpause(run);
      return summaryOf(run.record, { run });
    },
    /** Watch mode on or off for a live run of this page: as the server's (lib/node/studio/runs.js). */
    /**
     * @param {string} id
     * @param {unknown} on
     */
    async watch(id, on) {
      if (typeof on !== 'boolean') throw fail('on: expected true or false (whether the run waits for the view)', { status: 400 });
      const run = runs.get(id);
      if (!run || !LIVE.has(run.state)) throw fail(`run "${id}" is not running: only a running run can wait for its view`, { status: 409 });
      run.gate.watch(on);
      return { id, watching: run.gate.watching };
    },
    /** The view has shown generation `generation` of run `id`. */
    /**
     * @param {string} id
     * @param {number} generation
     */
    async shown(id, generation) {
      const run = runs.get(id);
      if (run && LIVE.has(run.state)) run.gate.shown(generation);
      else await summary(id);
      return { id, shown: generation };
    },
    /** A paused run goes on; a stopped one continues from its last generation's state, to the result it would have had. */
    /** @param {string} id */
    async resume(id) {
      const live = runs.get(id);
      if (live && LIVE.has(live.state)) { unpause(live); return summaryOf(live.record, { run: live }); }
      const s = await summary(id);
      if (s.state === 'elsewhere') throw fail(`run "${id}" is running in another tab of this browser: it cannot be resumed here until that ends`, { status: 409 });
      if (s.state === 'finished') throw fail(`run "${id}" has finished all ${s.planned} generations: nothing to resume`, { status: 409 });
      if (!s.resumable) throw fail(`run "${id}" cannot be resumed: ${s.error ?? 'it stopped before finishing a generation'}`, { status: 409 });
      if (liveCount() >= MAX_LIVE_RUNS) throw fail(`this page is running ${liveCount()} runs, as many as it runs at once (${MAX_LIVE_RUNS})`, { status: 503 });
      const record = await store.getRun(id);
      // resumable, so readable: an unreadable record's summary is not resumable
      const t = /** @type {Readable} */ (trusted(record));
      const cp = await store.checkpoint(id);
      if (!cp || cp.generation !== record.generations - 1) throw fail(`run "${id}" cannot be resumed: its state after generation ${record.generations - 1} is not in this browser`, { status: 409 });
      const log = await history(record, t.config);
      const run = launch({ record: { ...record, state: 'running' }, model: t.model, config: t.config, resume: cp, log });
      // elites found before the stop are read from the store when asked for
      return summaryOf(run.record, { run });
    },
    /** @param {string} id */
    async remove(id) {
      const run = runs.get(id);
      if (run && LIVE.has(run.state)) throw fail(`run "${id}" is ${run.state}: stop it before deleting it`, { status: 409 });
      if ((await summary(id)).state === 'elsewhere') throw fail(`run "${id}" is running in another tab of this browser: it cannot be deleted until that ends`, { status: 409 });
      await store.deleteRun(id);
      runs.delete(id);
      return { id, deleted: true };
    },
    /**
     * A run's events: what it has done so far, then live, then its end.
     * @param {string} id
     * @param {Listener} onEvent
     * @param {() => void} onError
     * @returns {Promise<() => void>}  unsubscribes
     */
    async subscribe(id, onEvent, onError) {
      const run = runs.get(id);
      if (run) {
        for (const e of run.log) onEvent(e.type, e.data);
        if (!LIVE.has(run.state)) { onEvent(endEvent(run).type, endEvent(run).data); return () => {}; }
        run.listeners.add(onEvent);
        return () => run.listeners.delete(onEvent);
      }
      const record = await store.getRun(id);
      if (!record) { onError(); return () => {}; }
      const t = trusted(record);
      if (t.error !== undefined) { onEvent('failed', { error: t.error }); return () => {}; }
      for (const e of await history(record, t.config)) onEvent(e.type, e.data);
      const s = await summary(id);
      if (s.state !== 'elsewhere') onEvent('done', { state: s.state, generations: record.generations, firstGoalGeneration: record.firstGoalGeneration, dir: id });
      return () => {};
    },
    /**
     * The population view's feed of a run this page runs (or has run since it opened): the latest generation, then each one after.
     * @param {string} id
     * @param {Listener} onEvent
     * @returns {(() => void) | null}  unsubscribes; null: no feed (the run is not in this page's memory)
     */
    population(id, onEvent) {
      const run = runs.get(id);
      if (!run) return null;
      if (run.population) onEvent('population', run.population);
      if (!LIVE.has(run.state)) { onEvent('done', { state: run.state }); return () => {}; }
      run.watchers.add(onEvent);
      return () => run.watchers.delete(onEvent);
    },
    /** Every run this page is running, stopped at once (the page is going). */
    get live() { return [...runs.values()].filter((r) => LIVE.has(r.state)); },
    /**
     * A run folder uploaded back (a download of this page's, or a CLI's run): checked file by file within the
     * studio's limits (run-folder-read.js), then kept as a run of this browser's, to open and replay.
     * @param {{ name: string, text: string }[]} files
     */
    async importFolder(files) {
      const { folder, model, config, reports, elites } = readRunFolder(files, fail);
      const base = slug(folder || model.name);
      let id = base;
      for (let n = 2; runs.has(id) || await store.getRun(id); n++) id = `${base}-${n}`;
      const last = reports.at(-1);
      const firstGoal = reports.find((r) => r.goalReached);
      const now = Date.now();
      const done = runIsComplete(config, reports.length, { goalReached: Boolean(elites.at(-1)?.goalReached) });
      const record = {
        id, creature: model.name, skeleton: model.document, config, created: now, updated: now, state: done ? 'finished' : 'stopped',
        generations: reports.length, generation: last?.generation ?? null, bestFitness: last?.elite ?? null, firstGoalGeneration: firstGoal?.generation ?? null,
        imported: true,
      };
      await store.putRun(record);
      // one generation at a time, as a run writes them: a checkpoint-less run is listed, opened and replayed, never resumed
      for (const report of reports) {
        const elite = elites.find((e) => e.generation === report.generation) ?? null;
        await store.addGeneration(record, { report, elite, checkpoint: { generation: -1, state: null } });
      }
      return summary(id);
    },
    /**
     * A MAP-Elites run's archive.json, as the CLI writes it: made from the state after its last generation,
     * which the store keeps with that generation (so a run's archive survives a reload as its checkpoint does).
     * @param {string} id
     */
    async archive(id) {
      const { record, run } = await recordOf(id);
      if (run && LIVE.has(run.state)) throw fail(`run "${id}" is still going: its archive is written when it ends`, { status: 404 });
      const t = trusted(record);
      if (t.error !== undefined) throw fail(`run "${id}" cannot be read: ${t.error}`, { status: 404 });
      if (!OPTIMIZERS[t.config.optimizer]?.archive) throw fail(`run "${id}" has no archive (only MAP-Elites runs write one)`, { status: 404 });
      const cp = await store.checkpoint(id);
      if (!cp?.state) throw fail(`run "${id}" has no archive in this browser (an imported run keeps none)`, { status: 404 });
      const key = `${id}@${cp.generation}`;
      if (lastArchive.key !== key) {
        const made = (async () => {
          // the state was read back from IndexedDB, which any script of this origin can write: the document is checked as the CLI checks a file
          try {
            return checkArchiveShape(archiveDocument({ model: t.model, config: t.config, engine: await pageEngine(), state: /** @type {any} */ (cp.state) }), 'archive.json');
          } catch (e) {
            throw fail(`run "${id}": its archive cannot be made from its stored state: ${/** @type {{ message?: unknown } | null | undefined} */ (e)?.message ?? e}`, { status: 404 });
          }
        })();
        lastArchive = { key, doc: made };
        made.catch(() => { if (lastArchive.doc === made) lastArchive = { key: '', doc: null }; });
      }
      return lastArchive.doc;
    },
    /** What a downloaded run folder is made of (run-folder.js). */
    /**
     * GET /api/runs/ID/champions: each generation's champion from generation `from` on, a page at a
     * time, as the server answers from a run's champions.jsonl (lib/node/studio/champions.js).
     * @param {string} id
     * @param {number} from
     */
    async champions(id, from) {
      const { record } = await recordOf(id);
      const limit = (trusted(record).config?.generations ?? 0) + 1;
      const lines = (await store.lines(id, 'champions', limit)).map((l) => l.data).filter((v) => v.generation >= from);
      if (!lines.length) {
        // a run kept before its champions were (or imported from a folder): its improved elites, each its generation's best
        const elites = (await store.lines(id, 'elite', limit)).map((l) => l.data).filter((d) => d.generation >= from);
        const shown = elites.slice(0, CHAMPIONS_PAGE).map((d) => ({ generation: d.generation, fitness: d.fitness.total, chromosome: d.chromosome }));
        return { source: 'elites', stride: 1, champions: shown, more: elites.length > shown.length };
      }
      const page = lines.slice(0, CHAMPIONS_PAGE);
      const champions = page.map((v) => ({ generation: v.generation, fitness: v.champions[0].fitness, chromosome: v.champions[0].chromosome, spread: v.spread }));
      return { source: 'champions', stride: champions.length ? championStride(/** @type {{ generation: number }} */ (champions.at(-1)).generation) : 1, champions, more: lines.length > page.length };
    },
    /** @param {string} id */
    async folderParts(id) {
      const { record } = await recordOf(id);
      const t = trusted(record);
      if (t.error !== undefined) throw fail(`run "${id}" cannot be read: ${t.error}`, { status: 404 });
      const limit = t.config.generations + 1;
      const [gens, elites, champions] = await Promise.all(['generation', 'elite', 'champions'].map((kind) => store.lines(id, kind, limit)));
      const cp = await store.checkpoint(id);
      return {
        record, model: t.model, config: t.config, reports: gens.map((l) => l.data), elites: elites.map((l) => l.data), champions: champions.map((l) => l.data), engine: await pageEngine(),
        checkpoint: cp ? { generation: cp.generation, state: cp.state } : null,
        // a MAP-Elites run's folder holds its archive.json, for `skelevo replay --cell N`
        archive: OPTIMIZERS[t.config.optimizer]?.archive && cp?.state ? await api.archive(id) : null,
      };
    },
  };
  return api;
}
