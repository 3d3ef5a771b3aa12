// One evolution of the terrain benchmark, on a worker thread (bench/terrain.js
// runs several at once): breeds an elite on a terrain (one track, or
// `terrainSamples` of them), then says how it does on its own track and on
// unseen seeds of the same kind (replay --terrain-seed).
import { evolveGenerations, loadPreset, loadEngine, withTerrain, replayElite, createEliteDocument, resolveConfig } from '../../lib/internals.js';

const engine = await loadEngine('box2d-wasm');

/**
 * @param {{ creature: string, kind: string, terrainSeed: number, config: object, unseen: number[] }} job
 */
export default async function runOne({ creature, kind, terrainSeed, config, unseen }) {
  const model = withTerrain(loadPreset(creature), kind === 'flat' ? {} : { kind, seed: terrainSeed });
  const t0 = performance.now();
  let first = null;
  let last = null;
  for await (const { report, elite } of evolveGenerations({ model, engine, workers: 1, config })) {
    last = { generation: report.generation, elite };
    if (first === null && elite.goalReached) first = report.generation;
  }
  const doc = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: last.elite, config: resolveConfig(config), engine })));
  // its own track, once (with terrainSamples > 1 the elite's goal means every sample)
  const own = replayElite(doc, engine, { gait: true, ...(config.terrainSamples > 1 ? { terrainSeed } : {}) });
  const g = own.result.gait;
  const unseenGoals = unseen.map((s) => replayElite(doc, engine, { terrainSeed: s }).result.goalReached);
  if (process.env.SKELEVO_BENCH_ELITES) {
    const { writeFileSync, mkdirSync } = await import('node:fs');
    mkdirSync(process.env.SKELEVO_BENCH_ELITES, { recursive: true });
    writeFileSync(`${process.env.SKELEVO_BENCH_ELITES}/${creature}-${kind}-${config.task ?? 'distance'}-${config.fitness ?? 'report'}-s${config.terrainSamples ?? 1}-seed${config.seed}.json`, JSON.stringify(doc));
  }
  return {
    goal: own.result.goalReached, firstGoalGeneration: first, fitness: last.elite.fitness,
    upright: g.upright, maxTilt: g.maxTilt, speed: g.speed, costOfTransport: g.costOfTransport, period: g.period, stepsToGoal: g.stepsToGoal,
    unseen: unseenGoals.length ? unseenGoals.filter(Boolean).length : null, unseenCount: unseenGoals.length,
    seconds: (performance.now() - t0) / 1000,
  };
}
