// How robust an elite's gait is: replay it under N seeded disturbances
// (lib/simulation/perturbation.js, the replay stream, never the one training used) and
// count the trials that still reach the goal, and those that still walk.
import { parseEliteDocument } from './elite.js';
import { simulate } from '../simulation/simulate.js';
import { simulationOptions } from './config.js';
import { drawPerturbations } from '../simulation/perturbation.js';
import { resolveScoring } from '../fitness/index.js';
import { walkVerdict } from '../gait/walk.js';
import { gravityOf } from '../creature/scale.js';

/** A natural gait: the goal reached with the head up ≥ 90% of the steps and the torso never past 45°. */
export const WALK = Object.freeze({ upright: 0.9, maxTilt: 45 });

/**
 * Whether a result's gait is a natural walk to the goal.
 * @type {(r: { goalReached: boolean, gait?: { upright: number, maxTilt: number } | null }) => boolean}
 */
export const walks = (r) => Boolean(r.goalReached && r.gait && r.gait.upright >= WALK.upright && r.gait.maxTilt <= WALK.maxTilt);

/**
 * @typedef {object} Robustness
 * @property {number} trials
 * @property {number} reached   trials that reached the goal
 * @property {number} walked    trials that reached it with a natural gait (WALK)
 * @property {number} seed      the disturbances' seed
 * @property {{ upright: number, maxTilt: number, speed: number }} gait  means over the trials (maxTilt: the largest)
 * @property {{ stayedUp: number, walking: number, gaits: Record<string, number> }} [walk]  under a profile that
 *   judges walks (locomotion): the trials that stayed up the whole time without a fall, those still walking
 *   (the walk verdict natural, its gait a walk or a run), and each trial's gait by name
 */

/** One trial each, disturbed by the replay's draws (not the training's worst-of-K). @param {import('./elite.js').ParsedElite} elite */
function trialOptions(elite) {
  const { perturbTrain, ...sim } = simulationOptions(elite.config);
  return sim;
}

/**
 * One of the disturbed replays measureRobustness() runs: trial `trial`
 * (0-based) of `seed`, with its perturbation, e.g. to render it.
 * @param {unknown} doc
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {{ trial: number, seed?: number, recordEvery?: number }} options
 * @returns {{ result: import('../simulation/simulate.js').SimulationResult, perturbation: import('../simulation/perturbation.js').Perturbation }}
 */
export function disturbedReplay(doc, engine, { trial, seed = 1, recordEvery }) {
  const elite = parseEliteDocument(doc);
  const sim = trialOptions(elite);
  const perturbation = drawPerturbations(elite.model, { trials: trial + 1, seed, timeStep: sim.timeStep, stream: 'replay' })[trial];
  return { result: simulate(engine, elite.model, elite.chromosome, { ...sim, perturbation, recordEvery, gait: true }), perturbation };
}

/**
 * @param {unknown} doc  an elite document, or what parseEliteDocument returned
 * @param {import('../simulation/physics-adapter.js').Engine} engine
 * @param {{ trials: number, seed?: number }} options
 * @returns {Robustness}
 */
export function measureRobustness(doc, engine, { trials, seed = 1 }) {
  const elite = parseEliteDocument(doc);
  const sim = trialOptions(elite);
  const draws = drawPerturbations(elite.model, { trials, seed, timeStep: sim.timeStep, stream: 'replay' });
  // a profile that judges walks (its evaluations last a fixed time) is asked whether each trial still walks
  const judged = Boolean(resolveScoring(elite.config.fitness, elite.config.task).judgesWalk);
  const seconds = elite.config.maxSteps * elite.config.timeStep;
  let reached = 0, walked = 0, upright = 0, speed = 0, maxTilt = 0;
  const walk = { stayedUp: 0, walking: 0, gaits: /** @type {Record<string, number>} */ ({}) };
  for (const perturbation of draws) {
    const r = simulate(engine, elite.model, elite.chromosome, { ...sim, perturbation, gait: true, ...(judged ? { recordEvery: 1, contacts: true } : {}) });
    if (r.goalReached) reached += 1;
    if (walks(r)) walked += 1;
    // measured (gait: true)
    upright += /** @type {import('../gait/metrics.js').GaitMetrics} */ (r.gait).upright;
    speed += /** @type {import('../gait/metrics.js').GaitMetrics} */ (r.gait).speed;
    maxTilt = Math.max(maxTilt, /** @type {import('../gait/metrics.js').GaitMetrics} */ (r.gait).maxTilt);
    if (judged) {
      const v = walkVerdict(/** @type {any} */ (r.trajectory), { seconds, gravity: gravityOf(elite.model) });
      if (v.survived >= seconds - elite.config.timeStep / 2) walk.stayedUp += 1;
      if (v.natural && (v.gait === 'walk' || v.gait === 'run' || v.gait === undefined)) walk.walking += 1;
      const name = v.gait ?? 'none';
      walk.gaits[name] = (walk.gaits[name] ?? 0) + 1;
    }
  }
  const n = Math.max(1, trials);
  return { trials, reached, walked, seed, gait: { upright: upright / n, maxTilt, speed: speed / n }, ...(judged ? { walk } : {}) };
}
