// One evolution of the gait benchmark, on a worker thread (bench/gaits.js
// runs several at once): returns when the elite first reached the goal, and
// the elite's gait then and at the end.
import { evolveGenerations, loadPreset, loadSkeletonFile, loadEngine, simulate, simulationOptions, resolveConfig } from '../../lib/internals.js';

const engine = await loadEngine('box2d-wasm');

/**
 * @param {{ creature: string, config: object }} task  creature: a preset's name or a skeleton file
 */
export default async function runOne({ creature, config }) {
  const model = creature.endsWith('.json') ? loadSkeletonFile(creature) : loadPreset(creature);
  const t0 = performance.now();
  let first = null;
  let last = null;
  let evaluations = 0;
  for await (const { report, elite } of evolveGenerations({ model, engine, workers: 1, config })) {
    evaluations += report.evaluations;
    last = { generation: report.generation, elite, evaluations };
    if (!first && elite.goalReached) first = { generation: report.generation, stepsToGoal: elite.gait.stepsToGoal, evaluations };
  }
  const g = last.elite.gait;
  // How far the elite gets upright before it first falls, whatever profile
  // made it: its natural progress term (1 = the goal line, upright).
  const natural = simulate(engine, model, last.elite.chromosome, simulationOptions(resolveConfig({ ...config, fitness: 'natural', fitnessWeights: undefined })));
  return {
    uprightProgress: natural.fitness.progress / 100000,
    goal: last.elite.goalReached, firstGoalGeneration: first?.generation ?? null, firstGoalEvaluations: first?.evaluations ?? null,
    stepsToGoalFirst: first?.stepsToGoal ?? null, stepsToGoalFinal: g.stepsToGoal,
    upright: g.upright, maxTilt: g.maxTilt, speed: g.speed, costOfTransport: g.costOfTransport, period: g.period,
    fitness: last.elite.fitness.total, terms: last.elite.fitness, eliteGeneration: last.elite.generation, seconds: (performance.now() - t0) / 1000,
  };
}
