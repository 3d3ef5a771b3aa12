// What a page is told of a replayed elite: its check against the recorded
// fitness, its gait and walk, its footfalls, and its trajectory as plain JSON
// (every other step, which is what the page draws). One module for both of
// the studio's homes: the server's simulation threads encode it for the
// page, and the static page builds it on its own engine, so that a replay
// reads the same whichever answers.
import { replayElite, judgeWalk } from './replay.js';
import { footfallDiagram, footfallRuns } from '../render/footfalls.js';
import { gravityOf } from '../creature/scale.js';
import { bodySizes } from '../creature/body.js';

/** A trajectory as plain JSON for the page (typed arrays become arrays). @param {import('../simulation/trajectory.js').Trajectory} t */
export function packTrajectory(t) {
  return { ...t, steps: Array.from(t.steps), poses: Array.from(t.poses, (v) => Math.round(v * 1e5) / 1e5), headContact: Array.from(t.headContact),
    terrain: t.terrain && { ...t.terrain, ground: Array.from(t.terrain.ground), obstacles: t.terrain.obstacles.map((o) => Array.from(o)) } };
}

/**
 * Every other frame of a trajectory recorded every step (and its last), as a
 * replay recorded every two steps has them, without its contacts: what the
 * page draws.
 * @param {import('../simulation/trajectory.js').Trajectory} t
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

/**
 * The reply to a replay of elite document `doc` (checked by the caller, within its limits).
 * @param {unknown} doc
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {{ echo?: boolean }} [options]  echo: the reply carries the elite document too (an elite the page did not send)
 */
export function replayReply(doc, engine, { echo = false } = {}) {
  // every step, with the feet's contacts: the walk verdict and the footfall diagram read them
  const r = replayElite(doc, engine, { file: 'elite', recordEvery: 1, contacts: true, gait: true });
  const t = /** @type {import('../simulation/trajectory.js').Trajectory} */ (r.result.trajectory);
  const diagram = footfallDiagram(t, gravityOf(r.elite.model));
  // the fields of the checked elite document read here
  const d = /** @type {{ config: import('./config.js').RunConfig, skeleton: object, drawnSkeleton?: object }} */ (r.elite.document);
  return {
    ...(echo ? { elite: doc } : {}),
    matches: r.matches, differences: r.differences, fitness: r.result.fitness, recorded: r.recorded, gait: r.result.gait,
    // judged as the CLI judges it: for the whole time, with the goal out of reach
    walk: judgeWalk(r.elite, engine, { trajectory: t }),
    // the feet, step by step, for the page's footfall diagram (null without legs)
    footfalls: diagram && footfallRuns(diagram),
    name: r.elite.model.name, generation: r.elite.generation, trajectory: packTrajectory(everyOther(t)),
    // an evolved body beside the body as drawn, as replay --json gives them
    ...(r.elite.drawnModel ? { body: { mode: d.config.body, range: d.config.bodyRange, drawn: bodySizes(r.elite.drawnModel), evolved: bodySizes(r.elite.model),
      documents: { drawn: d.drawnSkeleton, evolved: d.skeleton } } } : {}),
  };
}
