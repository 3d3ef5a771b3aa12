// A studio simulation thread: replays a posted elite and returns the reply's
// JSON, or renders its GIF and returns the bytes. The server checks every
// document (and the studio's limits) before it gets here; this thread does
// the long part, so that the server keeps answering meanwhile.
import { workerData } from 'node:worker_threads';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Piscina } from 'piscina';
import { replayElite, judgeWalk } from '../../run/replay.js';
import { footfallDiagram, footfallRuns } from '../../render/footfalls.js';
import { gravityOf } from '../../creature/scale.js';
import { bodySizes } from '../../creature/body.js';
import { renderGif } from '../render/render.js';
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

/** A trajectory as plain JSON for the page (typed arrays become arrays). */
export function packTrajectory(t) {
  return { ...t, steps: Array.from(t.steps), poses: Array.from(t.poses, (v) => Math.round(v * 1e5) / 1e5), headContact: Array.from(t.headContact),
    terrain: t.terrain && { ...t.terrain, ground: Array.from(t.terrain.ground), obstacles: t.terrain.obstacles.map((o) => Array.from(o)) } };
}

/**
 * Every other frame of a trajectory recorded every step (and its last), as a
 * replay recorded every two steps has them, without its contacts: what the
 * page draws.
 * @param {import('../../simulation/trajectory.js').Trajectory} t
 */
function everyOther(t) {
  const keep = [];
  for (let f = 0; f < t.frameCount; f++) if (t.steps[f] % 2 === 0 || f === t.frameCount - 1) keep.push(f);
  const per = t.bodies.length * 3;
  const poses = new Float64Array(keep.length * per);
  keep.forEach((f, k) => poses.set(t.poses.subarray(f * per, (f + 1) * per), k * per));
  const { contacts: _contacts, ...rest } = t;
  return { ...rest, every: 2, frameCount: keep.length, steps: Int32Array.from(keep, (f) => t.steps[f]), poses, headContact: Uint8Array.from(keep, (f) => t.headContact[f]) };
}

/** The reply to a replay, encoded here: for a long one, stringifying alone would hold the server's thread. */
function replayReply(doc, echo) {
  // every step, with the feet's contacts: the walk verdict and the footfall diagram read them
  const r = replayElite(doc, engine, { file: 'elite', recordEvery: 1, contacts: true, gait: true });
  const t = /** @type {import('../../simulation/trajectory.js').Trajectory} */ (r.result.trajectory);
  const diagram = footfallDiagram(t, gravityOf(r.elite.model));
  const reply = {
    ...(echo ? { elite: doc } : {}),
    matches: r.matches, differences: r.differences, fitness: r.result.fitness, recorded: r.recorded, gait: r.result.gait,
    // judged as the CLI judges it: for the whole time, with the goal out of reach
    walk: judgeWalk(r.elite, engine, { trajectory: t }),
    // the feet, step by step, for the page's footfall diagram (null without legs)
    footfalls: diagram && footfallRuns(diagram),
    name: r.elite.model.name, generation: r.elite.generation, trajectory: packTrajectory(everyOther(t)),
    // an evolved body beside the body as drawn, as replay --json gives them
    ...(r.elite.drawnModel ? { body: { mode: r.elite.document.config.body, range: r.elite.document.config.bodyRange, drawn: bodySizes(r.elite.drawnModel), evolved: bodySizes(r.elite.model),
      documents: { drawn: r.elite.document.drawnSkeleton, evolved: r.elite.document.skeleton } } } : {}),
  };
  return new TextEncoder().encode(JSON.stringify(reply));
}

async function gif(doc) {
  const r = replayElite(doc, engine, { file: 'elite', recordEvery: 1 });
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-studio-gif-'));
  try {
    const file = join(dir, 'replay.gif');
    await renderGif({ trajectory: r.result.trajectory, name: r.elite.model.name, generation: r.elite.generation, fitness: r.result.fitness },
      file, { width: 480, height: 270, fps: 20 });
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
    return /** @type {Uint8Array} */ (Piscina.move(task.kind === 'gif' ? await gif(task.elite) : replayReply(task.elite, task.echo)));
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
