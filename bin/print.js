// What the commands print about fitness, gaits, walks and loops, in one
// place, so that replay, render and evolve say it alike.
import { SkelevoError, WALK_BARS, GAIT_BARS, findGaitLoop, loopPlaySeconds, goalWords, formatMass, formatLength } from '../lib/internals.js';

/** @typedef {{ write: (s: string) => unknown }} Out  a stream the commands print to */

/** @param {number} x */
export const fmt = (x) => (Number.isInteger(x) ? String(x) : x.toFixed(2));

/**
 * A fitness's terms in print order: the profile's, then the total.
 * @param {import('../lib/fitness/index.js').FitnessTerms} f
 */
export const termsOf = (f) => [...Object.keys(f).filter((k) => k !== 'total'), 'total'];

/** @param {Out} out @param {import('../lib/fitness/index.js').FitnessTerms} f */
export function printFitness(out, f) {
  for (const k of termsOf(f)) out.write(`  ${k.padEnd(12)}${f[k].toFixed(4).padStart(14)}\n`);
}

/**
 * An evolved body against the one drawn: the whole body, then bone by bone
 * (bodySizes' of each), so that a replay says which body it replayed.
 * @param {{ write: (s: string) => unknown }} out
 * @param {{ mode: string, range: number, drawn: ReturnType<typeof import('../lib/internals.js').bodySizes>, evolved: ReturnType<typeof import('../lib/internals.js').bodySizes> }} body
 */
export function printBody(out, { mode, range, drawn, evolved }) {
  out.write(`body: evolved (${mode}, within ±${Math.round(range * 100)}% of the drawn), mass ${formatMass(evolved.mass)} (drawn ${formatMass(drawn.mass)}), `
    + `size ${formatLength(evolved.size)} (drawn ${formatLength(drawn.size)})\n`);
  const ids = Object.keys(evolved.bones);
  const w = Math.max(4, ...ids.map((id) => id.length));
  /** @param {string} e @param {string} d */
  const cell = (e, d) => `${e} (${d})`.padEnd(20);
  out.write(`  ${'bone'.padEnd(w)}  ${cell('length', 'drawn')}${cell('width', 'drawn')}${'mass (drawn)'}\n`);
  for (const id of ids) {
    const e = evolved.bones[id], d = drawn.bones[id];
    out.write(`  ${id.padEnd(w)}  ${cell(formatLength(e.length), formatLength(d.length))}${cell(formatLength(e.width), formatLength(d.width))}${formatMass(e.mass)} (${formatMass(d.mass)})\n`);
  }
}

/**
 * The gait metrics, one per line, in their units.
 * @param {Out} out
 * @param {import('../lib/gait/metrics.js').GaitMetrics} g
 */
export function printGait(out, g, words = goalWords()) {
  /** @param {number | null} x @param {number} d */
  const n = (x, d) => (x === null ? '—' : x.toFixed(d));
  out.write('gait:\n');
  out.write(`  upright     ${n(g.upright, 3)}  (share of steps with the head at 60% of its height or more)\n`);
  out.write(`  maxTilt     ${n(g.maxTilt, 1)}°  (largest torso rotation)\n`);
  out.write(`  speed       ${n(g.speed, 3)} m/s\n`);
  // the field's name is the file's; under locomotion the line it counts to is a marker, and says so
  const marker = words.lineName === 'marker';
  out.write(`  stepsToGoal ${g.stepsToGoal ?? `— (not ${marker ? 'passed' : 'reached'})`}${marker && g.stepsToGoal !== null ? '  (steps until the head passed the distance marker)' : ''}\n`);
  out.write(`  costOfTransport ${n(g.costOfTransport, 3)}\n`);
  out.write(`  period      ${g.period === null ? '— (not periodic)' : `${g.period.toFixed(3)} s`}\n`);
  const duty = Object.entries(g.dutyFactors).map(([b, d]) => `${b} ${d.toFixed(2)}`).join(', ');
  out.write(`  dutyFactors ${duty || '— (no bone touched the ground)'}\n`);
}

/**
 * The walk verdict, each field against its bar.
 * @param {Out} out
 * @param {import('../lib/gait/walk.js').WalkVerdict | null | undefined} w  none: nothing to print
 */
export function printWalk(out, w, words = goalWords()) {
  if (!w) return;
  /** @param {number | null} x @param {number} d */
  const n = (x, d) => (x === null ? '—' : x.toFixed(d));
  const b = WALK_BARS;
  const legged = Array.isArray(w.feet) && w.feet.length > 0;
  // under locomotion nothing ends at the marker: the walk is the run's own; otherwise the goal is moved out of reach
  out.write(`walk over ${w.seconds} s${words.lineName === 'marker' ? '' : ' with the goal out of reach'}: ${w.natural ? 'natural' : 'not natural'}${w.gait ? (w.gait === 'none' ? ' (no gait)' : ` (a ${w.gait})`) : ''}${w.headRidesLow ? ' (its head rides on the ground: head contact and height are not judged)' : ''}\n`);
  out.write(`  survived    ${n(w.survived, 2)} s  (of ${w.seconds})\n`);
  out.write(legged
    ? `  froude      ${n(w.froude, 3)}  (at least ${b.froudeMin}: v²/(g h) of the torso's mean speed after ${b.settle} s, h the leg length; below ${b.runFroude} a walk, from it a walk or a run)\n`
    : `  froude      ${n(w.froude, 3)}  (${b.froudeMin} to ${b.froudeMax}: v²/(g h) of the torso's mean speed after ${b.settle} s${w.gait !== undefined ? ", h the torso's height: it has no legs" : ''})\n`);
  if (legged) printFeet(out, w);
  out.write(`  tiltRms     ${w.tiltRms === null ? '—' : `${n(w.tiltRms, 1)}°`}  (at most ${b.tiltRms}°)\n`);
  out.write(`  headBob     ${n(w.headBob, 3)}  (at most ${b.headBob} of the head's starting height)\n`);
  out.write(`  headLow     ${n(w.headLow, 3)}  (at least ${b.headLow})\n`);
  out.write(`  loopSeam    ${w.loopSeam === null ? '— (no gait cycle)' : `${(w.loopSeam * 100).toFixed(2)}%`}  (at most ${b.loopSeam * 100}% of its size)\n`);
}

/**
 * What the feet did, each measure against what a walk does.
 * @param {Out} out
 * @param {import('../lib/gait/walk.js').WalkVerdict} w  a legged creature's: it has feet
 */
function printFeet(out, w) {
  /** @param {number | null | undefined} x */
  const pc = (x) => (x === null || x === undefined ? '—' : `${(x * 100).toFixed(0)}%`);
  /** @param {number | null | undefined} x @param {number} d */
  const n = (x, d) => (x === null || x === undefined ? '—' : x.toFixed(d));
  const g = GAIT_BARS;
  out.write(`  gait        ${w.gait ?? '—'}  (walk, run, hop, skip, crawl or none, from the feet below)\n`);
  out.write(`  feet        ${/** @type {{ id: string, duty: number }[]} */ (w.feet).map((f) => `${f.id} ${f.duty.toFixed(2)}`).join(', ')}  (each foot's share of the time on the ground; a walk's are ${g.walkDuty} or more)\n`);
  out.write(`  flight      ${pc(w.flight)}  (no foot on the ground; a walk's is ${g.walkFlight * 100}% at most)\n`);
  const phase = w.phase && w.phase.length > 1 ? w.phase.slice(1).map((p) => n(p, 2)).join(', ') : '—';
  out.write(`  phase       ${phase}  (where in the first foot's stride each other foot lands; a walk's footfalls are evenly spaced)\n`);
  if (w.passes !== null && w.passes !== undefined) out.write(`  passes      ${n(w.passes, 2)} a stride  (the feet passing each other; a walk's pass twice a stride)\n`);
  out.write(`  stride      ${n(w.strideLength, 2)} leg lengths at ${n(w.strideFrequency, 2)} Hz  (Alexander's 2.3 Fr^0.3: ${n(w.strideLengthExpected, 2)})\n`);
  out.write(`  other       ${pc(w.otherContact)}  (something other than a foot on the ground; a walk's is ${g.walkOther * 100}% at most)\n`);
}

/**
 * Where `--loop` cuts its loop from: the motion as it goes on past the goal
 * (prepareReplay's pastTheGoal; a fast walker reaches the goal barely past
 * its settling time), or the recorded replay, which ends at the goal.
 */
export const LOOP_CUTS = ['past-goal', 'before-goal'];

/**
 * A replay's gait loop, reported on `out`; a refusal names the elite's file.
 * @param {{ write: (s: string) => unknown }} out
 * @param {import('../lib/run/render-replay.js').Replay} replay
 * @param {string} file
 * @param {number} tolerance
 */
export function gaitLoopOf(out, replay, file, tolerance) {
  let loop;
  try {
    loop = findGaitLoop(replay.trajectory, { tolerance });
  } catch (e) {
    if (e instanceof SkelevoError) e.file ??= file;
    throw e;
  }
  // One length, the one every output plays (loopPlaySeconds), and where it comes from: the recorded
  // steps' own length is rarely whole centiseconds, and the pose's period is not the cut's length.
  const played = loopPlaySeconds(loop);
  const steps = Math.abs(played - loop.duration) > 1e-9 ? `its ${loop.length} steps last ${loop.duration.toFixed(3)} s: rounded to whole centiseconds` : `${loop.length} steps`;
  out.write(`gait loop: frames ${loop.startFrame}–${loop.startFrame + loop.length} of the replay (${(loop.startFrame * replay.trajectory.timeStep).toFixed(2)} s on), `
    + `${loop.cycles} cycle${loop.cycles === 1 ? '' : 's'}, one pass ${played.toFixed(2)} s in every output (${steps}), ${loop.speed.toFixed(3)} m/s; `
    + `seam pose error ${(loop.seamError * 1000).toFixed(1)} mm = ${((loop.seamError / loop.size) * 100).toFixed(2)}% of the creature's size `
    + `(${(loop.relativeSeamError * 100).toFixed(2)}% with the motion through the seam, tolerance ${(tolerance * 100).toFixed(1)}%)\n`);
  return loop;
}
