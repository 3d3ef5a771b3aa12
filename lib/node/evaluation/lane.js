// A lane: one thread taking work items from the open work blocks
// (work-block.js), one at a time, until none is left, then sleeping on the
// pool's signal word until there is more. A worker thread runs one lane for
// as long as work keeps coming (evaluation-worker.js); the main thread runs
// items the same way while the workers start (pool-evaluator.js).
//
// Why a lane stays in its task between generations instead of returning: a
// piscina task costs a message round trip each way (about 0.2-0.4 ms here);
// waking a lane that waits on the pool's signal word costs 30-50 µs. It
// waits with Atomics.waitAsync rather than Atomics.wait, so that its thread's
// event loop runs V8's own tasks (incremental marking, memory reduction)
// between generations; the two measured the same per generation. A lane that
// has had nothing to do for `idleMs` returns all the same, so that an idle
// pool holds no thread busy and does not keep the process alive.
import { receiveMessageOnPort } from 'node:worker_threads';
import { simulate } from '../../simulation/simulate.js';
import { validateSkeleton } from '../../creature/skeleton.js';
import { engineErrorText, isEngineTrap } from '../../run/evaluator.js';
import { layoutFor } from './result-packing.js';
import { openWorkBlock } from './work-block.js';

// The pool's signal words (worker-pool.js).
export const SIGNAL = 0; // bumped whenever there is something new: a block, an item, a stop
export const STOP = 1;   // 1: every lane returns

/**
 * What a lane needs to evaluate a block's items: the run's skeleton and
 * settings, prepared once per lane.
 * @param {{ skeleton: unknown, simulation: object }} spec
 */
export function prepareSpec({ skeleton, simulation }) {
  return { model: validateSkeleton(skeleton), simulation, layout: layoutFor(simulation) };
}

/**
 * Evaluates item `t`, trying again in place after a throw while the
 * individual has tries left (a throw leaves the engine as it was: see
 * isEngineTrap), and records the outcome in the block.
 * @param {import('../../simulation/physics-adapter.js').Engine} engine
 * @param {ReturnType<typeof prepareSpec>} spec
 * @param {ReturnType<typeof openWorkBlock>} block
 * @param {number} t
 * @returns {'evaluated' | 'threw' | 'trapped'}  after 'trapped' the engine may be corrupt
 */
export function runItem(engine, spec, block, t) {
  const i = block.individualOf(t);
  const chromosome = block.chromosome(t);
  let error;
  while (block.takeTry(i)) {
    let result;
    try {
      result = simulate(engine, spec.model, chromosome, spec.simulation);
    } catch (e) {
      if (isEngineTrap(e)) {
        block.trapped(t, engineErrorText(e));
        return 'trapped';
      }
      error = e;
      block.restart();
      continue;
    }
    try {
      spec.layout.pack(result, block.results, block.resultOffset(i));
    } catch (e) {
      // a result that cannot cross threads is this individual's failure, not the worker's
      block.threw(t, engineErrorText(e));
      return 'threw';
    }
    block.evaluated(t);
    return 'evaluated';
  }
  block.threw(t, engineErrorText(error));
  return 'threw';
}

/**
 * A worker thread's lane. Messages on `port` bring the runs' specs
 * ({ spec: { id, skeleton, simulation } }), blocks ({ block, shape, specId })
 * and the end of a run ({ forget: id }); the signal words say when to look.
 * @param {import('../../simulation/physics-adapter.js').Engine} engine
 * @param {{ lane: number, port: import('node:worker_threads').MessagePort, ctrl: SharedArrayBuffer, idleMs: number }} task
 * @returns {Promise<'parked' | 'stopped'>}
 */
export async function serveLane(engine, { lane, port, ctrl, idleMs }) {
  const words = new Int32Array(ctrl);
  const specs = new Map();
  /** @type {{ block: ReturnType<typeof openWorkBlock>, spec: ReturnType<typeof prepareSpec>, dry: boolean }[]} */
  let open = [];
  try {
    for (;;) {
      // Read the signal before looking for work: whatever is posted after
      // this read changes it, and the wait below then returns at once.
      const seen = Atomics.load(words, SIGNAL);
      if (Atomics.load(words, STOP)) return 'stopped';
      for (let m = receiveMessageOnPort(port); m; m = receiveMessageOnPort(port)) {
        const msg = m.message;
        if (msg.spec) {
          specs.set(msg.spec.id, prepareSpec(msg.spec));
        } else if (msg.forget) {
          specs.delete(msg.forget); // its run is over
        } else {
          open.push({ block: openWorkBlock(msg.block, msg.shape, lane), spec: specs.get(msg.specId), dry: false });
        }
      }
      open = open.filter((e) => !e.block.closed());
      let worked = false;
      for (const entry of open) {
        const t = entry.block.claim();
        if (t < 0) continue;
        if (runItem(engine, entry.spec, entry.block, t) === 'trapped') {
          // A trapped engine may be corrupt: this worker retires, and the
          // pool starts a fresh one. It exits here, inside the lane, so that
          // no other individual is ever run on this engine.
          process.exit(1);
        }
        entry.dry = false;
        worked = true;
        break; // the oldest block first, every time
      }
      if (worked) continue;
      // Nothing to claim: tell each block's owner once (it checks whether
      // its generation is complete), then sleep until something changes.
      for (const entry of open) {
        if (!entry.dry) { entry.dry = true; entry.block.ranDry(); }
      }
      // Waiting asynchronously lets this thread's event loop run V8's own
      // tasks (incremental marking, memory reduction) between generations.
      const w = /** @type {any} */ (Atomics).waitAsync(words, SIGNAL, seen, idleMs);
      if ((w.async ? await w.value : w.value) === 'timed-out') return 'parked';
    }
  } finally {
    port.close();
  }
}
