// @ts-check
// A Web Worker of the page's evaluation pool (worker-evaluator.js): it loads
// box2d-wasm once (the very build Node evaluates on, compiled by the page and
// posted here as a WebAssembly.Module) and then simulates the
// individuals it is sent, one at a time, as a Node pool lane does
// (lib/node/evaluation/lane.js): a throw is tried again in place while the
// individual has tries left, and a trap is reported and ends this worker's
// use, since its engine's memory may be half-updated.
// the modules it uses, not lib/core.js: a worker fetches and parses every module it imports before it can start, 62 here against the core's 113
import { simulate } from '../../lib/simulation/simulate.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { engineErrorText, finiteDistance, isEngineTrap } from '../../lib/run/evaluator.js';
import { createEngine } from '../../adapters/box2d-wasm-browser.js';

/** @type {{ engine: any, model: any, simulation: any } | null} */
let ready = null;

self.onmessage = async (/** @type {MessageEvent} */ e) => {
  const msg = e.data;
  if (msg.init) {
    try {
      const engine = await createEngine({ base: msg.init.base, module: msg.init.module });
      ready = { engine, model: validateSkeleton(msg.init.skeleton), simulation: msg.init.simulation };
      self.postMessage({ ready: true, engine: { name: engine.name, version: engine.version, build: engine.build } });
    } catch (err) {
      self.postMessage({ ready: false, error: err instanceof Error ? err.message : String(err) });
    }
    return;
  }
  const { index, chromosome, tries } = msg;
  // the pool sends individuals only after this worker said it is ready: one sooner is said as a throw, as any other
  if (!ready) { self.postMessage({ index, used: 0, threw: 'the evaluation worker was sent an individual before its init' }); return; }
  const { engine, model, simulation } = ready;
  let error;
  let used = 0;
  while (used < tries) {
    used += 1;
    try {
      const r = simulate(engine, model, chromosome, simulation);
      const { fitness, steps, goalReached, headTouched, finalDistance, failed, descriptor } = /** @type {any} */ (r);
      self.postMessage({ index, used, result: { fitness, steps, goalReached, headTouched, ...finiteDistance(finalDistance), ...(failed ? { failed } : {}), ...(descriptor ? { descriptor } : {}) } });
      return;
    } catch (err) {
      if (isEngineTrap(err)) {
        self.postMessage({ index, used, trapped: engineErrorText(err) });
        return;
      }
      error = err;
    }
  }
  self.postMessage({ index, used, threw: engineErrorText(error) });
};
