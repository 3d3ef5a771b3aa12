// Runs started from the studio: ordinary run directories written by
// runEvolution (so the CLI can resume, replay or render them), plus the
// event log each page subscribes to over Server-Sent Events. A page that
// goes away never stops or corrupts its run. Running and paused runs stay in
// memory; of the finished ones only the last few do (each holds every event
// and improved elite), the rest are on disk only.
import { join } from 'node:path';
import { availableParallelism } from 'node:os';
import { runEvolution } from '../run.js';
import { createPoolEvaluator } from '../pool-evaluator.js';
import { createEliteDocument } from '../../elite.js';
import { simulationOptions } from '../../config.js';

export const KEEP_FINISHED_RUNS = 20;

/**
 * @param {{ engine: any, runsDir: string, workers?: number, keepFinished?: number }} options
 *   keepFinished: finished runs kept in memory (older ones are dropped, their files stay)
 */
export function createRunManager({ engine, runsDir, workers: defaultWorkers, keepFinished = KEEP_FINISHED_RUNS }) {
  const runs = new Map();
  const finished = [];
  let counter = 0;

  function retire(run) {
    finished.push(run.id);
    while (finished.length > keepFinished) {
      const old = runs.get(finished.shift());
      runs.delete(old.id);
      old.disconnect();
    }
  }

  function start(model, config, workers = defaultWorkers ?? availableParallelism()) {
    counter += 1;
    const id = `studio-${Date.now().toString(36)}-${counter}`;
    const outDir = join(runsDir, `${model.name}-${id}`);
    const controller = new AbortController();
    const events = [];
    const clients = new Set();
    const elites = new Map();
    let paused = null;
    let state = 'running';
    const emit = (type, data) => {
      const e = { id: events.length, type, data };
      events.push(e);
      for (const res of clients) send(res, e);
    };
    // One worker still evaluates off the server's thread: evolve() would
    // run a single worker's evaluations inline, holding every request.
    const evaluator = workers === 1 ? createPoolEvaluator({ engine, model, simulation: simulationOptions(config), workers: 1 }) : undefined;
    const done = runEvolution({
      model, engine, config, outDir, signal: controller.signal, workers, evaluator,
      onGeneration: async (step) => {
        emit('generation', step.report);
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
      emit('failed', { error: String(e) });
    }).finally(async () => {
      await evaluator?.close();
      retire(run);
    });
    // The page draws the goal level on its chart; it is the run's, not a constant.
    const goal = config.fitnessWeights.goal;
    const run = {
      id,
      dir: outDir,
      done,
      summary: () => ({ id, dir: outDir, state, goal, generations: events.filter((e) => e.type === 'generation').length }),
      elite: (generation) => elites.get(generation),
      subscribe(req, res) {
        res.writeHead(200, { 'content-type': 'text/event-stream', 'cache-control': 'no-store', connection: 'keep-alive' });
        // A reconnecting EventSource sends the last id it saw; anything but
        // an event id (a page's first connection) gets the whole run.
        const last = req.headers['last-event-id'];
        const from = /^\d+$/.test(last ?? '') ? Number(last) + 1 : 0;
        for (const e of events.slice(from)) send(res, e);
        clients.add(res);
        req.on('close', () => clients.delete(res));
      },
      /** Ends the event streams of a run dropped from memory: a reconnect then gets a 404, and stops. */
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
      resume() {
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
        run.resume();
        return run.summary();
      },
    };
    runs.set(id, run);
    return { id, dir: outDir, goal };
  }

  return {
    start,
    keepFinished,
    get: (id) => runs.get(id),
    async stopAll() {
      for (const r of runs.values()) r.stop();
      await Promise.all([...runs.values()].map((r) => r.done));
    },
  };
}

function send(res, e) {
  res.write(`id: ${e.id}\nevent: ${e.type}\ndata: ${JSON.stringify(e.data)}\n\n`);
}
