// One evolution of the locomotion benchmark, in a process of its own
// (bench/locomotion.js runs several at once, so that each run's wall time is
// its own): the final elite's walk verdict, and when the run first had a
// walking elite (a walk by its feet, and natural) and a natural one. Run as a script, it takes its task as JSON in argv[2] and
// prints its result as JSON.
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { evolveGenerations, loadPreset, loadSkeletonFile, loadEngine, createEliteDocument } from '../../lib/index.js';

const engine = await loadEngine('box2d-wasm');

/**
 * @param {{ creature: string, config: object, workers?: number | 'auto', elitesDir?: string }} task
 *   creature: a preset's name or a skeleton file
 */
export default async function runOne({ creature, config, workers = 1, elitesDir }) {
  const model = creature.endsWith('.json') ? loadSkeletonFile(creature) : loadPreset(creature);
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
  if (elitesDir) {
    mkdirSync(elitesDir, { recursive: true });
    writeFileSync(join(elitesDir, `${model.name}-seed${config.seed}.json`), `${JSON.stringify(createEliteDocument({ model, elite, config: last.config, engine }))}\n`);
  }
  return {
    walk: elite.walk ?? null, fitness: elite.fitness, speed: elite.gait?.speed ?? null, steps: elite.steps,
    eliteGeneration: elite.generation, evaluations, seconds,
    firstNaturalEvaluations: first?.evaluations ?? null, firstNaturalSeconds: first?.seconds ?? null,
    firstWalkEvaluations: firstWalk?.evaluations ?? null, firstWalkSeconds: firstWalk?.seconds ?? null,
  };
}

if (process.argv[1] === new URL(import.meta.url).pathname) {
  const result = await runOne(JSON.parse(process.argv[2]));
  process.stdout.write(`${JSON.stringify(result)}\n`);
}
