// One evolution of the locomotion benchmark, in a process of its own
// (bench/locomotion.js runs several at once, so that each run's wall time is
// its own): the final elite's walk verdict, and when the run first had a
// walking elite (a walk by its feet, and natural) and a natural one. Run as a script, it takes its task as JSON in argv[2] and
// prints its result as JSON.
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import {
  evolveGenerations, loadPreset, loadSkeletonFile, loadEngine, createEliteDocument, withTerrain, measureRobustness, replayElite, walkVerdict,
} from '../../lib/internals.js';

const engine = await loadEngine('box2d-wasm');

/**
 * @param {{ creature: string, config: object, workers?: number | 'auto', elitesDir?: string, terrain?: { kind: string, seed?: number },
 *   pushes?: number, unseen?: number[] }} task
 *   creature: a preset's name or a skeleton file; terrain: the ground it is bred on; pushes: disturbed replays of
 *   the final elite to count (replay --perturb-trials); unseen: terrain seeds to replay the final elite on, each judged
 */
export default async function runOne({ creature, config, workers = 1, elitesDir, terrain, pushes = 0, unseen = [] }) {
  const drawn = creature.endsWith('.json') ? loadSkeletonFile(creature) : loadPreset(creature);
  const model = terrain ? withTerrain(drawn, terrain) : drawn;
  const t0 = performance.now();
  let first = null;
  let firstWalk = null;
  let last = null;
  let evaluations = 0;
  for await (const step of evolveGenerations({ model, engine: workers === 1 ? engine : 'box2d-wasm', workers, config })) {
    evaluations = step.evaluations;
    last = step;
    if (!first && step.elite.walk?.natural) first = { evaluations, seconds: (performance.now() - t0) / 1000, generation: step.report.generation };
    if (!firstWalk && step.elite.walk?.natural && step.elite.walk.gait === 'walk') firstWalk = { evaluations, seconds: (performance.now() - t0) / 1000 };
  }
  const seconds = (performance.now() - t0) / 1000;
  const { elite } = last;
  const doc = createEliteDocument({ model, elite, config: last.config, engine });
  if (elitesDir) {
    mkdirSync(elitesDir, { recursive: true });
    writeFileSync(join(elitesDir, `${model.name}-seed${config.seed}.json`), `${JSON.stringify(doc)}\n`);
  }
  const robustness = pushes > 0 ? measureRobustness(doc, engine, { trials: pushes, seed: 1 }) : null;
  // each unseen track, judged as the walk verdict judges the elite's own
  const watched = last.config.maxSteps * last.config.timeStep;
  const gravity = Math.hypot(...model.world.gravity) || 10;
  const tracks = unseen.map((terrainSeed) => {
    const w = walkVerdict(/** @type {any} */ (replayElite(doc, engine, { terrainSeed, recordEvery: 1, contacts: true }).result.trajectory), { seconds: watched, gravity });
    return { seed: terrainSeed, survived: w.survived, natural: w.natural, gait: w.gait ?? null };
  });
  return {
    walk: elite.walk ?? null, fitness: elite.fitness, speed: elite.gait?.speed ?? null, steps: elite.steps,
    eliteGeneration: elite.generation, evaluations, seconds,
    firstNaturalEvaluations: first?.evaluations ?? null, firstNaturalSeconds: first?.seconds ?? null,
    firstWalkEvaluations: firstWalk?.evaluations ?? null, firstWalkSeconds: firstWalk?.seconds ?? null,
    ...(robustness ? { robustness: robustness.walk ?? null } : {}), ...(unseen.length ? { unseen: tracks } : {}),
  };
}

if (process.argv[1] === new URL(import.meta.url).pathname) {
  const result = await runOne(JSON.parse(process.argv[2]));
  process.stdout.write(`${JSON.stringify(result)}\n`);
}
