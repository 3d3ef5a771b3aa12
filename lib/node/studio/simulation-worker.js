// A studio simulation thread: replays a posted elite and returns the reply's
// JSON, or renders its GIF and returns the bytes. The server checks every
// document (and the studio's limits) before it gets here; this thread does
// the long part, so that the server keeps answering meanwhile.
import { workerData } from 'node:worker_threads';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Piscina } from 'piscina';
import { replayElite } from '../../run/replay.js';
import { replayReply } from '../../run/replay-reply.js';
import { renderGif } from '../render/render.js';
import { STUDIO_GIF } from '../../render/gif.js';
import { SkelevoError } from '../../support/errors.js';
import { CanvasMissingError } from '../render/canvas.js';
import { isEngineTrap } from '../../run/evaluator.js';
import { TRAPPED_EXIT } from './simulations.js';

const { adapter, expectEngine } = workerData;

// Top-level await: piscina gives this thread no task until its engine is loaded.
const engine = await (async () => {
  const mod = await import(adapter);
  const e = await mod.createEngine();
  // The server's engine recorded the elites; another build could replay them differently.
  for (const k of ['name', 'version', 'build']) {
    if (expectEngine[k] !== e[k]) throw new Error(`simulation thread loaded engine ${k} "${e[k]}", the studio uses "${expectEngine[k]}"`);
  }
  return e;
})();

/**
 * The reply to a replay, encoded here: for a long one, stringifying alone would hold the server's thread.
 * @param {unknown} doc  an elite document, as the page sent it
 * @param {boolean} [echo]  the reply carries the document too
 */
function encodedReply(doc, echo) {
  return new TextEncoder().encode(JSON.stringify(replayReply(doc, engine, { echo })));
}

/** @param {unknown} doc  an elite document, as the page sent it */
async function gif(doc) {
  const r = replayElite(doc, engine, { file: 'elite', recordEvery: 1 });
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-studio-gif-'));
  try {
    const file = join(dir, 'replay.gif');
    // (recordEvery: 1 records the trajectory)
    await renderGif({ trajectory: /** @type {import('../../simulation/trajectory.js').Trajectory} */ (r.result.trajectory), name: r.elite.model.name, generation: r.elite.generation, fitness: r.result.fitness },
      file, STUDIO_GIF);
    // a copy, so that moving its buffer to the server cannot take a shared Buffer pool along
    return new Uint8Array(readFileSync(file));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * @param {{ kind: 'ping' } | { kind: 'replay', elite: object, echo?: boolean } | { kind: 'gif', elite: object }} task
 * @returns {Promise<true | Uint8Array | { error: string, status: number }>}
 */
export default async function simulate(task) {
  if (task.kind === 'ping') return true;
  try {
    return /** @type {Uint8Array} */ (Piscina.move(task.kind === 'gif' ? await gif(task.elite) : encodedReply(task.elite, task.echo)));
  } catch (e) {
    // An error's class does not cross to the server's thread: decide here
    // which errors are the request's (or a missing renderer) and not a bug.
    if (e instanceof CanvasMissingError) return { error: String(e), status: 501 };
    if (e instanceof SkelevoError) return { error: String(e), status: 400 };
    // A trap leaves the engine's memory as it was mid-call, perhaps corrupt
    // (the next simulation on it may never return): this thread takes no
    // other task. It ends inside the task, so that piscina fails this one
    // task and starts a fresh thread, as the run pool's lanes do.
    if (isEngineTrap(e)) process.exit(TRAPPED_EXIT);
    throw e;
  }
}
