// Runs in the studio: ordinary run directories written by runEvolution (so
// the CLI can resume, replay or render them), whose events each page reads
// over Server-Sent Events (event-streams.js): the history from the run's
// files, then what is announced live. A page that goes away never stops or
// corrupts its run. Running and paused runs stay in memory; of the finished
// ones only the last few do (each holds its summary and its population
// view's last generation, never its history), the rest are read from their
// directories (run-directory.js), as are the CLI's runs in the same folder.
// A run another process writes (its lock: run-lock.js) is listed as running
// elsewhere, and is neither resumed nor deleted here. Every run evaluates on one pool of
// worker threads that the studio shares out (the lanes take whichever run's
// individuals are waiting), and at most `maxRuns` go at once.
import { join } from 'node:path';
import { existsSync, statSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { runEvolution } from '../runs/run.js';
import { prepareRun } from '../runs/prepare.js';
import { STUDIO_LIMITS } from '../../run/studio-limits.js';
import { atPageField } from '../../run/run-request.js';
import { createPoolEvaluator } from '../evaluation/pool-evaluator.js';
import { createWorkerPool } from '../evaluation/worker-pool.js';
import { deleteRunDirectory, isRunDirectory, runFilesOf } from '../runs/run-files.js';
import { runLockHolder, describeHolder } from '../runs/run-lock.js';
import { slug } from '../runs/slug.js';
import { SkelevoError, FileSystemError } from '../../support/errors.js';
import { simulationOptions } from '../../run/config.js';
import { HttpError } from './http-error.js';
import { goalLevelFor } from '../../fitness/index.js';
import { readArchiveFile } from '../documents/archive-file.js';
import { createPopulationFeed } from './population-feed.js';
import { createChampions, championsOnDisk } from './champions.js';
import { runDirOf, readRunDirectory, listRunDirectories, eliteOnDisk, skeletonOnDisk, cursorId } from './run-directory.js';
import { groundOfDocument } from '../../terrain/index.js';
import { createEventStreams } from './event-streams.js';
import { estimateRun, needsEigen } from '../../run/estimate.js';
import { symmetricEigen } from '../engines/eigen.js';
import { createViewGate } from '../../run/view-gate.js';

/** @typedef {import('./run-directory.js').RunSummary} RunSummary */
/**
 * @typedef {object} Run  a run this studio is running, or has run lately
 * @property {string} id
 * @property {string} dir
 * @property {Promise<void>} done  settles when it ends, whatever the end
 * @property {() => boolean} live  running or paused
 * @property {() => RunSummary} summary
 * @property {(generation: number) => ReturnType<typeof eliteOnDisk>} elite
 * @property {unknown} skeleton  the skeleton document it evolves
 * @property {ReturnType<typeof createPopulationFeed>} population
 * @property {ReturnType<typeof createChampions>} champions
 * @property {import('./event-streams.js').EventSourceOfRun} source
 * @property {() => RunSummary} pause
 * @property {() => RunSummary} unpause
 * @property {() => RunSummary} stop
 * @property {ReturnType<typeof createViewGate>} gate
 */

export const KEEP_FINISHED_RUNS = 20;

/** @param {Date} d */
const stamp = (d) => [d.getFullYear(), d.getMonth() + 1, d.getDate()].map((n) => String(n).padStart(2, '0')).join('')
  + `-${[d.getHours(), d.getMinutes(), d.getSeconds()].map((n) => String(n).padStart(2, '0')).join('')}`;

/**
 * @param {{ engine: any, runsDir: string, workers?: number, maxRuns?: number, keepFinished?: number,
 *   streams?: Partial<typeof import('./event-streams.js').EVENT_STREAMS> }} options
 *   workers: threads of the pool every run evaluates on (default: one per core); maxRuns: runs going at
 *   once (default: one per core; one more gets a 503); keepFinished: finished runs kept in memory (older
 *   ones are dropped, their files stay); streams: the bounds of the event streams (event-streams.js)
 */
export function createRunManager({ engine, runsDir, workers = availableParallelism(), maxRuns = availableParallelism(), keepFinished = KEEP_FINISHED_RUNS, streams: streamBounds }) {
  /** @type {Map<string, Run>} */
  const runs = new Map();
  const streams = createEventStreams(streamBounds);
  /** @type {string[]} ids of the finished runs kept, oldest first */
  const finished = [];
  // Started with the first run, kept for the studio's life (its threads hold
  // their engines); a pool whose threads cannot start the engine is replaced.
  /** @type {ReturnType<typeof createWorkerPool> | null} */
  let pool = null;
  /** the estimate being measured (estimate()), or a settled promise */
  /** @type {Promise<void>} */
  let estimating = Promise.resolve();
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

  /** @param {Run} run */
  function retire(run) {
    // a resumed run finishes again under the same id: counted once
    if (finished.includes(run.id)) finished.splice(finished.indexOf(run.id), 1);
    finished.push(run.id);
    while (finished.length > keepFinished) {
      const old = runs.get(/** @type {string} */ (finished.shift())); // (longer than keepFinished)
      if (!old || old.live()) continue; // resumed since, or deleted
      runs.delete(old.id);
      streams.disconnect(old.id);
    }
  }

  /** ids of new runs being prepared: two started in one second are not given the same directory */
  const reserved = new Set();

  /**
   * A new run's directory: named after the creature and the time, never an existing one.
   * @param {{ name: string }} model
   */
  function newRunId(model) {
    const base = `${slug(model.name)}-${stamp(new Date())}`;
    let id = base;
    for (let n = 2; runs.has(id) || reserved.has(id) || existsSync(join(runsDir, id)); n++) id = `${base}-${n}`;
    return id;
  }

  /**
   * Starts runEvolution for a prepared run, new or resumed. Its history is its
   * files (run-directory.js); what the page learns live is announced to its
   * event streams as each generation's lines are written.
   * @param {object} o
   * @param {string} o.id
   * @param {Readonly<import('../runs/prepare.js').PreparedRun>} o.prepared
   * @param {boolean} [o.watch]  in watch mode from the start
   * @returns {Run}
   */
  function launch({ id, prepared, watch = false }) {
    const { model, config, outDir } = prepared;
    const resume = Boolean(prepared.resume);
    const files = runFilesOf(outDir);
    const controller = new AbortController();
    /** @type {{ promise: Promise<unknown>, resolve: () => void } | null} */
    let paused = null;
    // watch mode: a page that asks for it holds the run until it has shown each generation (bounded)
    const gate = createViewGate();
    if (watch) gate.watch(true);
    let state = 'running';
    /** @type {string | undefined} */
    let error;
    /** @type {{ generation: number, elite: number | null } | null} */
    let last = null;
    /** @type {number | null} */
    let firstGoalGeneration = null;
    let generations = 0;
    // the last generation whose lines are on disk and announced: a stream reads its history up to it
    let announced = -1;
    // elites.jsonl's size before the last generation's elite, if it improved: the generation's
    // event is before its elite's, so that a page that reconnects between them gets the elite
    let elitesBytes = 0;
    let updated = Date.now();
    /** @param {string} file */
    const sizeOf = (file) => statSync(file, { throwIfNoEntry: false })?.size ?? 0;
    /** @param {{ type: string, data: unknown, cursor?: import('./run-directory.js').Cursor }} e */
    const announce = (e) => {
      updated = Date.now();
      streams.announce(id, e.cursor ? { ...e, id: cursorId(e.cursor) } : e);
    };
    // Off the server's thread, always: inline evaluations would hold every request.
    const pooled = createPoolEvaluator({ model, simulation: simulationOptions(config), pool: sharedPool() });
    // The population view's feed sees what each generation evaluated: the
    // evaluator is the one place that has the chromosomes with their results.
    const population = createPopulationFeed();
    // and the timelapse keeps each generation's champion (champions.js), watched or not
    const champions = createChampions();
    /** @type {{ chromosomes: number[][], results: import('../../run/evaluator.js').EvaluationResult[] } | null} */
    let evaluated = null;
    const evaluator = Object.create(pooled);
    /** @param {number[][]} chromosomes @param {{ signal?: AbortSignal }} [options] */
    evaluator.evaluate = async (chromosomes, options) => {
      const results = await pooled.evaluate(chromosomes, options);
      evaluated = { chromosomes, results };
      return results;
    };
    const done = runEvolution({
      run: prepared, signal: controller.signal, evaluator,
      // A resumed run's page sees the whole run: the generations before the
      // stop are on disk, as far as resume cut them back.
      onStart: () => {
        if (!resume) return;
        const read = readRunDirectory(outDir)?.summary;
        generations = read?.generations ?? 0;
        announced = generations - 1;
        elitesBytes = sizeOf(files.elites);
        firstGoalGeneration = read?.firstGoalGeneration ?? null;
        if (read?.generation !== null && read?.generation !== undefined) last = { generation: read.generation, elite: read.bestFitness };
      },
      onGeneration: async (step) => {
        const g = step.report.generation;
        generations += 1;
        last = step.report;
        if (firstGoalGeneration === null && step.report.goalReached) firstGoalGeneration = g;
        if (evaluated) {
          population.add({ generation: g, ...evaluated, elite: step.elite });
          champions.add({ generation: g, ...evaluated });
        }
        evaluated = null;
        announced = g;
        const cursor = { generation: g, lines: sizeOf(files.generations), elites: elitesBytes };
        announce({ type: 'generation', data: step.report, cursor });
        if (step.improved) {
          elitesBytes = sizeOf(files.elites);
          announce({ type: 'elite', data: { generation: step.elite.generation, fitness: step.elite.fitness, goalReached: step.elite.goalReached }, cursor: { ...cursor, elites: elitesBytes } });
        }
        await gate.wait(g, controller.signal);
        if (paused) await paused.promise;
      },
    }).then((r) => {
      state = r.stopped ? 'stopped' : 'finished';
    }, (e) => {
      state = 'failed';
      error = String(e);
    }).finally(async () => {
      updated = Date.now();
      streams.finish(id, endEvent());
      population.end(state);
      await pooled.close();
      retire(run);
      releasePool();
    });
    const endEvent = () => (state === 'failed' ? { type: 'failed', data: { error } }
      : { type: 'done', data: { state, generations, firstGoalGeneration, dir: outDir } });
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
        config, terrain: groundOfDocument(model.document),
        resumable: state === 'stopped', live: run.live(), updated, ...(error ? { error } : {}),
      }),
      /** An improved elite of this run, from its files (none is kept in memory). @param {number} generation */
      elite: (generation) => eliteOnDisk(outDir, generation),
      skeleton: model.document,
      population,
      champions,
      /** What its event streams read. */
      source: {
        id, dir: outDir, announced: () => announced, live: () => run.live(), end: () => endEvent(),
      },
      pause() {
        if (state === 'running' && !paused) {
          let resolve;
          // (the executor sets it at once, which the checker cannot see)
          paused = { promise: new Promise((r) => { resolve = r; }), resolve: /** @type {() => void} */ (/** @type {unknown} */ (resolve)) };
          state = 'paused';
          announce({ type: 'state', data: { state } });
        }
        return run.summary();
      },
      unpause() {
        if (paused) {
          paused.resolve();
          paused = null;
          state = 'running';
          announce({ type: 'state', data: { state } });
        }
        return run.summary();
      },
      stop() {
        controller.abort();
        run.unpause();
        return run.summary();
      },
      gate,
    };
    runs.set(id, run);
    return run;
  }

  /**
   * The directory of a run this studio can see (a marked one, and no link: run-files.js), or a 404.
   * @param {string} id
   */
  function dirOf(id) {
    const dir = runDirOf(runsDir, id);
    if (!dir || !readRunDirectory(dir)) throw new HttpError(404, `no run "${id}" in ${runsDir}`);
    return dir;
  }

  // (a directory dirOf() found is a run's)
  /** @param {string} id */
  const summary = (id) => runs.get(id)?.summary() ?? /** @type {{ summary: RunSummary }} */ (readRunDirectory(dirOf(id))).summary;

  /**
   * Refuses to act on a run another process is writing (a `skelevo evolve` of it, another studio).
   * @param {string} dir
   * @param {string} id
   * @param {string} what  what it cannot be: "resumed", "deleted"
   */
  function refuseElsewhere(dir, id, what) {
    const writer = runLockHolder(dir);
    if (writer && !writer.self) throw new HttpError(409, `run "${id}" is running elsewhere (${describeHolder(writer)}): it cannot be ${what} until that ends; nothing was changed`);
  }

  return {
    keepFinished,
    runsDir,
    /** threads of the shared pool now (0 while no run is going) */
    get threads() { return pool ? workers : 0; },
    /** event streams open now */
    get streams() { return streams.count; },
    summary,
    /**
     * Prepares a new run within the studio's limits (prepareRun, as the CLI
     * does, so that a run is checked and composed in one place) and starts it.
     * @param {ReturnType<typeof import('../../run/run-request.js').readRunRequest>['request']} request  the page's
     *   creature, ground and settings (readRunRequest)
     * @param {{ watch?: boolean }} [how]  watch: wait for the page's view from the first generation
     * @returns {Promise<import('./run-directory.js').RunSummary>}
     */
    async start(request, { watch = false } = {}) {
      checkCapacity();
      const id = newRunId(request.model);
      reserved.add(id);
      try {
        const prepared = await prepareRun({ ...request, engine, outDir: join(runsDir, id), limits: STUDIO_LIMITS }).catch((e) => { throw atPageField(e); });
        checkCapacity(); // again: another run may have started while this one was prepared
        return launch({ id, prepared, watch }).summary();
      } finally {
        reserved.delete(id);
      }
    },
    /**
     * How long a run of `model` and `config` would take here: part of its
     * first generation timed on the pool its run would use (estimate.js).
     * One measurement at a time: two at once would each time half the pool.
     * @param {import('../../creature/skeleton.js').SkeletonModel} model  checked by checkRunRequest
     * @param {import('../../run/config.js').RunConfig} config  resolved by it
     */
    estimate(model, config) {
      const measure = async () => {
        const cold = !pool;
        const evaluator = createPoolEvaluator({ model, simulation: simulationOptions(config), pool: sharedPool() });
        try {
          return await estimateRun({ model, config, evaluator, workers: evaluator.workers, cold, ...(needsEigen(config) ? { eigen: symmetricEigen } : {}) });
        } finally {
          await evaluator.close();
          releasePool();
        }
      };
      const next = estimating.then(measure, measure);
      estimating = next.then(() => {}, () => {});
      return next;
    },
    /** A run in memory (live, or recently finished). @param {string} id */
    get: (id) => runs.get(id),
    /** Every run: this studio's in memory, and every run directory on disk. */
    list() {
      const mine = [...runs.values()].map((r) => r.summary());
      const seen = new Set(mine.map((s) => s.id));
      const all = [...mine, ...listRunDirectories(runsDir).filter((s) => !seen.has(s.id))];
      return all.sort((a, b) => Number(b.live) - Number(a.live) || b.updated - a.updated);
    },
    /**
     * The run's events: its history from the page's cursor, then live (event-streams.js).
     * @param {string} id
     * @param {import('node:http').IncomingMessage} req
     * @param {import('node:http').ServerResponse} res
     */
    subscribe(id, req, res) {
      const run = runs.get(id);
      if (run) return streams.open(run.source, req, res);
      const dir = dirOf(id);
      // A run on disk is over, unless another process writes it: then the stream ends where
      // its files do, and the page's reconnect reads on from there.
      return streams.open({
        id, dir, announced: () => Infinity, live: () => false,
        end: () => {
          const s = readRunDirectory(dir)?.summary;
          if (!s || s.state === 'elsewhere') return null;
          if (s.state === 'unreadable') return { type: 'failed', data: { error: s.error } };
          return { type: 'done', data: { state: s.state, generations: s.generations, firstGoalGeneration: s.firstGoalGeneration, dir } };
        },
      }, req, res);
    },
    /**
     * The live population view's feed of run `id` (population-feed.js): a
     * run in memory only, since no run directory keeps its generations' genomes.
     * @param {string} id
     * @param {import('node:http').IncomingMessage} req
     * @param {import('node:http').ServerResponse} res
     */
    population(id, req, res) {
      const run = runs.get(id);
      if (!run) {
        dirOf(id); // a 404 of its own for a run that does not exist at all
        throw new HttpError(404, `run "${id}" is not in this studio's memory: only a run it is running (or has just run) has a population to show`);
      }
      return run.population.subscribe(req, res);
    },
    /**
     * Each generation's champion of run `id` from generation `from` on, for
     * the timelapse (champions.js): its champions.jsonl, live or not; for a
     * run from before that file, a run in memory's own list, with the
     * improved elites of its directory for the generations before it (a
     * resumed run's, or a run this studio did not start), and a run on
     * disk's improved elites.
     * @param {string} id
     * @param {number} from
     */
    champions(id, from) {
      const run = runs.get(id);
      const dir = run?.dir ?? dirOf(id);
      const disk = championsOnDisk(dir, from);
      if (!run || disk.source === 'champions') return disk;
      const first = run.champions.first;
      if (first !== null && first <= from) return run.champions.from(from);
      const before = disk.champions.filter((c) => first === null || c.generation < first);
      if (before.length === disk.champions.length && disk.more) return { ...disk, more: true };
      const mem = first === null ? { champions: [], more: false, stride: 1 } : run.champions.from(first);
      const champions = [...before, ...mem.champions].slice(0, before.length + mem.champions.length);
      return { source: before.length ? (mem.champions.length ? 'both' : 'elites') : 'memory', stride: mem.stride, champions, more: mem.more };
    },
    /** The skeleton document run `id` evolves, for a page that opens it; a 404 if no file has it. @param {string} id */
    skeleton(id) {
      const doc = runs.get(id)?.skeleton ?? skeletonOnDisk(dirOf(id));
      if (!doc) throw new HttpError(404, `run "${id}" has no skeleton on disk (neither elite.json nor checkpoint.json can be read)`);
      return doc;
    },
    /**
     * An improved elite of run `id`, from its files: elite.json, or its generation's line of elites.jsonl.
     * @param {string} id
     * @param {number} generation
     */
    elite(id, generation) {
      const doc = eliteOnDisk(runs.get(id)?.dir ?? dirOf(id), generation);
      if (!doc) throw new HttpError(404, `run "${id}" has no elite from generation ${generation}`);
      return doc;
    },
    /**
     * A MAP-Elites run's archive (archive.json, written when the run ends or
     * stops), or a 404 for a run that has none.
     * @param {string} id
     */
    archive(id) {
      const run = runs.get(id);
      if (run?.live()) throw new HttpError(404, `run "${id}" is still going: its archive is written when it ends`);
      const file = join(dirOf(id), 'archive.json');
      if (!existsSync(file)) throw new HttpError(404, `run "${id}" has no archive (only MAP-Elites runs write one)`);
      return readArchiveFile(file);
    },
    /** @param {string} id */
    pause(id) {
      const run = runs.get(id);
      if (!run?.live()) throw new HttpError(409, `run "${id}" is not running: only a running run can be paused`);
      return run.pause();
    },
    /** @param {string} id */
    stop(id) {
      const run = runs.get(id);
      if (!run?.live()) return summary(id); // stopping what has stopped is no error
      return run.stop();
    },
    /**
     * Watch mode on or off for a live run: it waits for its page to show each generation (lib/run/view-gate.js).
     * @param {string} id
     * @param {unknown} on  as the request gave it
     */
    watch(id, on) {
      if (typeof on !== 'boolean') throw new HttpError(400, 'on: expected true or false (whether the run waits for the view)');
      const run = runs.get(id);
      if (!run?.live()) throw new HttpError(409, `run "${id}" is not running: only a running run can wait for its view`);
      run.gate.watch(on);
      return { id, watching: run.gate.watching };
    },
    /**
     * The page has shown generation `generation` of run `id`: a watched run may breed the next.
     * @param {string} id
     * @param {number} generation
     */
    shown(id, generation) {
      const run = runs.get(id);
      // a run that has ended waits for nobody: an acknowledgement that comes late is no error
      if (run?.live()) run.gate.shown(generation);
      else dirOf(id);
      return { id, shown: generation };
    },
    /**
     * Continues a paused run, or a stopped one (from its checkpoint, as
     * `skelevo evolve --resume` does: to the result it would have had).
     * @param {string} id
     */
    async resume(id) {
      const run = runs.get(id);
      if (run?.live()) return run.unpause();
      checkCapacity();
      const dir = dirOf(id);
      refuseElsewhere(dir, id, 'resumed');
      const s = /** @type {{ summary: RunSummary }} */ (readRunDirectory(dir)).summary; // (dirOf() found it a run)
      if (s.state === 'finished') throw new HttpError(409, `run "${id}" has finished all ${s.planned} generations: nothing to resume`);
      if (!s.resumable) throw new HttpError(409, `run "${id}" cannot be resumed: ${s.error ?? 'it has no checkpoint (it stopped before finishing a generation)'}`);
      // without the studio's limits: a run the CLI started in this folder resumes here as it would there
      const prepared = await prepareRun({ resume: dir, engine });
      checkCapacity();
      return launch({ id, prepared }).summary();
    },
    /**
     * Deletes a run's directory: only a marked one, no link, that no run is
     * writing, and only when it holds nothing but what a run writes
     * (run-files.js). A live run must be stopped first. A refusal (409)
     * deletes nothing.
     * @param {string} id
     */
    remove(id) {
      const run = runs.get(id);
      if (run?.live()) throw new HttpError(409, `run "${id}" is ${run.summary().state}: stop it before deleting it`);
      const dir = runDirOf(runsDir, id);
      if (!dir || !isRunDirectory(dir)) throw new HttpError(404, `no run "${id}" in ${runsDir}`);
      refuseElsewhere(dir, id, 'deleted');
      try {
        deleteRunDirectory(dir);
      } catch (e) {
        if (e instanceof FileSystemError) throw new HttpError(500, String(e));
        if (e instanceof SkelevoError) throw new HttpError(409, `${e}; nothing was deleted`);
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
