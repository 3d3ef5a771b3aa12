// Runs in the studio: ordinary run directories written by runEvolution (so
// the CLI can resume, replay or render them), plus the event log each page
// subscribes to over Server-Sent Events. A page that goes away never stops
// or corrupts its run. Running and paused runs stay in memory; of the
// finished ones only the last few do (each holds every event and improved
// elite), the rest are read from their directories (run-directory.js), as
// are the CLI's runs in the same folder. Every run evaluates on one pool of
// worker threads that the studio shares out (the lanes take whichever run's
// individuals are waiting), and at most `maxRuns` go at once.
import { join } from 'node:path';
import { existsSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { runEvolution, readCheckpoint } from '../runs/run.js';
import { createPoolEvaluator } from '../evaluation/pool-evaluator.js';
import { createWorkerPool } from '../evaluation/worker-pool.js';
import { deleteRunDirectory, isMarkedRun } from '../runs/run-files.js';
import { slug } from '../runs/slug.js';
import { SkelevoError } from '../../support/errors.js';
import { createEliteDocument } from '../../run/elite.js';
import { simulationOptions } from '../../run/config.js';
import { HttpError } from './http-error.js';
import { goalLevelFor } from '../../fitness/index.js';
import { readArchiveFile } from '../runs/archive-files.js';
import { createPopulationFeed } from './population-feed.js';
import { runDirOf, readRunDirectory, listRunDirectories, eliteOnDisk, eventsOnDisk, skeletonOnDisk, terrainOf } from './run-directory.js';

export const KEEP_FINISHED_RUNS = 20;

const stamp = (d) => [d.getFullYear(), d.getMonth() + 1, d.getDate()].map((n) => String(n).padStart(2, '0')).join('')
  + `-${[d.getHours(), d.getMinutes(), d.getSeconds()].map((n) => String(n).padStart(2, '0')).join('')}`;

/**
 * @param {{ engine: any, runsDir: string, workers?: number, maxRuns?: number, keepFinished?: number }} options
 *   workers: threads of the pool every run evaluates on (default: one per core); maxRuns: runs going at
 *   once (default: one per core; one more gets a 503); keepFinished: finished runs kept in memory (older
 *   ones are dropped, their files stay)
 */
export function createRunManager({ engine, runsDir, workers = availableParallelism(), maxRuns = availableParallelism(), keepFinished = KEEP_FINISHED_RUNS }) {
  const runs = new Map();
  const finished = [];
  // Started with the first run, kept for the studio's life (its threads hold
  // their engines); a pool whose threads cannot start the engine is replaced.
  let pool = null;
  const sharedPool = () => {
    if (!pool || pool.broken) {
      pool?.close().catch(() => {});
      pool = createWorkerPool({ engine, workers });
    }
    return pool;
  };

  /** Closes the pool once no run is going: its threads' engines are most of an idle studio's memory. */
  function releasePool() {
    if (!pool || [...runs.values()].some((r) => r.live())) return;
    const idle = pool;
    pool = null;
    idle.close().catch(() => {});
  }

  /** Refuses one run more than the studio runs at once. */
  function checkCapacity() {
    const live = [...runs.values()].filter((r) => r.live()).length;
    if (live >= maxRuns) {
      throw new HttpError(503, `the studio is running ${live} runs, as many as it runs at once (${maxRuns}): stop one, or wait for one to finish`, { 'retry-after': '10' });
    }
  }

  function retire(run) {
    // a resumed run finishes again under the same id: counted once
    if (finished.includes(run.id)) finished.splice(finished.indexOf(run.id), 1);
    finished.push(run.id);
    while (finished.length > keepFinished) {
      const old = runs.get(finished.shift());
      if (!old || old.live()) continue; // resumed since, or deleted
      runs.delete(old.id);
      old.disconnect();
    }
  }

  /** A new run's directory: named after the creature and the time, never an existing one. */
  function newRunId(model) {
    const base = `${slug(model.name)}-${stamp(new Date())}`;
    let id = base;
    for (let n = 2; runs.has(id) || existsSync(join(runsDir, id)); n++) id = `${base}-${n}`;
    return id;
  }

  /**
   * Starts runEvolution for a new run or a resumed one, with its event log.
   * @param {object} o
   * @param {string} o.id
   * @param {any} o.model
   * @param {any} o.config
   * @param {boolean} [o.resume]
   * @param {Map<number, object>} [o.elites]  elites of the run's earlier part, for a resumed run
   */
  function launch({ id, model, config, resume = false, elites = new Map() }) {
    const outDir = join(runsDir, id);
    const controller = new AbortController();
    const events = [];
    const clients = new Set();
    let paused = null;
    let state = 'running';
    let error;
    let last = null;
    let firstGoalGeneration = null;
    let generations = 0;
    let updated = Date.now();
    const emit = (type, data) => {
      const e = { id: events.length, type, data };
      events.push(e);
      updated = Date.now();
      if (type === 'generation') {
        generations += 1;
        last = data;
        if (firstGoalGeneration === null && data.goalReached) firstGoalGeneration = data.generation;
      }
      for (const res of clients) send(res, e);
    };
    // Off the server's thread, always: inline evaluations would hold every request.
    const pooled = createPoolEvaluator({ model, simulation: simulationOptions(config), pool: sharedPool() });
    // The population view's feed sees what each generation evaluated: the
    // evaluator is the one place that has the chromosomes with their results.
    const population = createPopulationFeed();
    let evaluated = null;
    const evaluator = Object.create(pooled);
    evaluator.evaluate = async (chromosomes, options) => {
      const results = await pooled.evaluate(chromosomes, options);
      evaluated = { chromosomes, results };
      return results;
    };
    const done = runEvolution({
      ...(resume ? { resume: true, engine } : { model, engine, config }),
      outDir, signal: controller.signal, evaluator,
      // A resumed run's page sees the whole run: the generations before the
      // stop are read back once resume has cut generations.jsonl to its checkpoint.
      onStart: () => {
        if (!resume) return;
        for (const r of readRunDirectory(outDir)?.reports ?? []) {
          emit('generation', r);
          const e = elites.get(r.generation);
          if (e) emit('elite', { generation: e.generation, fitness: e.fitness, goalReached: e.goalReached });
        }
      },
      onGeneration: async (step) => {
        emit('generation', step.report);
        if (evaluated) population.add({ generation: step.report.generation, ...evaluated, elite: step.elite });
        evaluated = null;
        if (step.improved) {
          const doc = createEliteDocument({ model, elite: step.elite, config, engine });
          elites.set(step.elite.generation, doc);
          emit('elite', { generation: step.elite.generation, fitness: step.elite.fitness, goalReached: step.elite.goalReached });
        }
        if (paused) await paused.promise;
      },
    }).then((r) => {
      state = r.stopped ? 'stopped' : 'finished';
      emit('done', { state, generations: r.generations, firstGoalGeneration: r.firstGoalGeneration, dir: outDir });
    }, (e) => {
      state = 'failed';
      error = String(e);
      emit('failed', { error });
    }).finally(async () => {
      population.end(state);
      await pooled.close();
      retire(run);
      releasePool();
    });
    // The page draws the goal level on its chart; it is the run's, not a constant.
    const goal = goalLevelFor(config);
    const run = {
      id,
      dir: outDir,
      done,
      live: () => state === 'running' || state === 'paused',
      /** @returns {import('./run-directory.js').RunSummary} */
      summary: () => ({
        id, dir: outDir, creature: model.name, state, generations, planned: config.generations,
        generation: last?.generation ?? null, bestFitness: last?.elite ?? null, firstGoalGeneration, goal, seed: config.seed,
        config, terrain: terrainOf(model.document),
        resumable: state === 'stopped', live: run.live(), updated, ...(error ? { error } : {}),
      }),
      elite: (generation) => elites.get(generation),
      skeleton: model.document,
      elites,
      population,
      subscribe(req, res) {
        res.writeHead(200, { 'content-type': 'text/event-stream', 'cache-control': 'no-store', connection: 'keep-alive' });
        // A reconnecting EventSource sends the last id it saw; anything but
        // an event id (a page's first connection) gets the whole run.
        const lastId = req.headers['last-event-id'];
        const from = /^\d+$/.test(lastId ?? '') ? Number(lastId) + 1 : 0;
        for (const e of events.slice(from)) send(res, e);
        clients.add(res);
        req.on('close', () => clients.delete(res));
      },
      /** Ends the event streams of a run dropped from memory: a reconnect then reads its directory. */
      disconnect() {
        for (const res of clients) res.end();
        clients.clear();
      },
      pause() {
        if (state === 'running' && !paused) {
          let resolve;
          paused = { promise: new Promise((r) => { resolve = r; }), resolve };
          state = 'paused';
          emit('state', { state });
        }
        return run.summary();
      },
      unpause() {
        if (paused) {
          paused.resolve();
          paused = null;
          state = 'running';
          emit('state', { state });
        }
        return run.summary();
      },
      stop() {
        controller.abort();
        run.unpause();
        return run.summary();
      },
    };
    runs.set(id, run);
    return run;
  }

  /** The directory of a run this studio can see (a marked one: run-files.js), or a 404. */
  function dirOf(id) {
    const dir = runDirOf(runsDir, id);
    if (!dir || !readRunDirectory(dir)) throw new HttpError(404, `no run "${id}" in ${runsDir}`);
    return dir;
  }

  const summary = (id) => runs.get(id)?.summary() ?? readRunDirectory(dirOf(id)).summary;

  return {
    keepFinished,
    runsDir,
    /** threads of the shared pool now (0 while no run is going) */
    get threads() { return pool ? workers : 0; },
    summary,
    /** @returns {import('./run-directory.js').RunSummary} */
    start(model, config) {
      checkCapacity();
      return launch({ id: newRunId(model), model, config }).summary();
    },
    /** A run in memory (live, or recently finished): its events and every improved elite. */
    get: (id) => runs.get(id),
    /** Every run: this studio's in memory, and every run directory on disk. */
    list() {
      const mine = [...runs.values()].map((r) => r.summary());
      const seen = new Set(mine.map((s) => s.id));
      const all = [...mine, ...listRunDirectories(runsDir).filter((s) => !seen.has(s.id))];
      return all.sort((a, b) => Number(b.live) - Number(a.live) || b.updated - a.updated);
    },
    subscribe(id, req, res) {
      const run = runs.get(id);
      if (run) return run.subscribe(req, res);
      // A run on disk is over: its whole story at once, then the end.
      const events = eventsOnDisk(dirOf(id));
      res.writeHead(200, { 'content-type': 'text/event-stream', 'cache-control': 'no-store' });
      for (const e of events) send(res, e);
      return res.end();
    },
    /**
     * The live population view's feed of run `id` (population-feed.js): a
     * run in memory only, since no run directory keeps its generations' genomes.
     */
    population(id, req, res) {
      const run = runs.get(id);
      if (!run) {
        dirOf(id); // a 404 of its own for a run that does not exist at all
        throw new HttpError(404, `run "${id}" is not in this studio's memory: only a run it is running (or has just run) has a population to show`);
      }
      return run.population.subscribe(req, res);
    },
    /** The skeleton document run `id` evolves, for a page that opens it; a 404 if no file has it. */
    skeleton(id) {
      const doc = runs.get(id)?.skeleton ?? skeletonOnDisk(dirOf(id));
      if (!doc) throw new HttpError(404, `run "${id}" has no skeleton on disk (neither elite.json nor checkpoint.json can be read)`);
      return doc;
    },
    elite(id, generation) {
      const doc = runs.get(id)?.elite(generation) ?? eliteOnDisk(dirOf(id), generation);
      if (!doc) throw new HttpError(404, `run "${id}" has no elite from generation ${generation} (a run on disk keeps its best one only)`);
      return doc;
    },
    /**
     * A MAP-Elites run's archive (archive.json, written when the run ends or
     * stops), or a 404 for a run that has none.
     */
    archive(id) {
      const run = runs.get(id);
      if (run?.live()) throw new HttpError(404, `run "${id}" is still going: its archive is written when it ends`);
      const file = join(dirOf(id), 'archive.json');
      if (!existsSync(file)) throw new HttpError(404, `run "${id}" has no archive (only MAP-Elites runs write one)`);
      return readArchiveFile(file);
    },
    pause(id) {
      const run = runs.get(id);
      if (!run?.live()) throw new HttpError(409, `run "${id}" is not running: only a running run can be paused`);
      return run.pause();
    },
    stop(id) {
      const run = runs.get(id);
      if (!run?.live()) return summary(id); // stopping what has stopped is no error
      return run.stop();
    },
    /**
     * Continues a paused run, or a stopped one (from its checkpoint, as
     * `skelevo evolve --resume` does: to the result it would have had).
     */
    resume(id) {
      const run = runs.get(id);
      if (run?.live()) return run.unpause();
      checkCapacity();
      const dir = dirOf(id);
      const s = readRunDirectory(dir).summary;
      if (s.state === 'finished') throw new HttpError(409, `run "${id}" has finished all ${s.planned} generations: nothing to resume`);
      if (!s.resumable) throw new HttpError(409, `run "${id}" cannot be resumed: ${s.error ?? 'it has no checkpoint (it stopped before finishing a generation)'}`);
      const cp = readCheckpoint(dir);
      const elites = run?.elites ?? new Map();
      const onDisk = eliteOnDisk(dir);
      if (onDisk && !elites.has(onDisk.generation)) elites.set(onDisk.generation, onDisk);
      return launch({ id, model: cp.model, config: cp.config, resume: true, elites }).summary();
    },
    /**
     * Deletes a run's directory, file by file: only a marked one, and only
     * when it holds nothing but what a run writes (run-files.js). A live run
     * must be stopped first.
     */
    remove(id) {
      const run = runs.get(id);
      if (run?.live()) throw new HttpError(409, `run "${id}" is ${run.summary().state}: stop it before deleting it`);
      const dir = runDirOf(runsDir, id);
      if (!dir || !isMarkedRun(dir)) throw new HttpError(404, `no run "${id}" in ${runsDir}`);
      try {
        deleteRunDirectory(dir);
      } catch (e) {
        if (e instanceof SkelevoError) throw new HttpError(409, String(e));
        throw e;
      }
      runs.delete(id);
      if (finished.includes(id)) finished.splice(finished.indexOf(id), 1);
      return { id, deleted: true };
    },
    async stopAll() {
      for (const r of runs.values()) r.stop();
      await Promise.all([...runs.values()].map((r) => r.done));
      await pool?.close();
      pool = null;
    },
  };
}

function send(res, e) {
  res.write(`id: ${e.id}\nevent: ${e.type}\ndata: ${JSON.stringify(e.data)}\n\n`);
}
