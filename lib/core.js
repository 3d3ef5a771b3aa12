// skelevo/core, the public engine-agnostic part: no Node built-ins, no physics
// engine, so it also runs in a browser. `skelevo` (lib/index.js) re-exports
// all of it. What is exported here is the documented surface
// (docs/library.md lists it) and changes only with a major version; the rest
// of lib/ is reached through lib/core-internals.js and `skelevo/internals`,
// which may change in any release.

export { validateSkeleton, bodyLength } from './creature/skeleton.js';
export { GENES } from './controllers/open-loop/genes.js';
export { createRandom } from './support/random.js';
export { mutateUniform } from './optimizers/ga/mutation.js';
export { twoPointCrossover } from './optimizers/ga/crossover.js';
export { rouletteWeights, rouletteSelect } from './optimizers/ga/roulette.js';
export { GA_DEFAULTS } from './optimizers/ga/genetic-algorithm.js';
export { createGeneticAlgorithm } from './run/report-ga.js';
export { createController } from './controllers/open-loop/controller.js';
export { randomGenes } from './genome/chromosome.js';
export { measureRobustness } from './run/robustness.js';
export { computeFitness } from './fitness/index.js';
export { findGaitLoop } from './gait/loop.js';
export { simulate } from './simulation/simulate.js';
export { withTerrain } from './creature/ground.js';
export { DEFAULT_CONFIG, resolveConfig, simulationOptions } from './run/config.js';
export { RECIPES, RECIPE_NAMES } from './recipes/index.js';
export { limitsFor } from './support/limits.js';
export { checkRunLimits } from './run/run-limits.js';
export { evolve, evolveGenerations } from './run/evolve.js';
export { parseEliteDocument } from './run/elite.js';
export { replayElite } from './run/replay.js';
export { prepareReplay } from './run/render-replay.js';
export { sameEngine } from './simulation/engine-identity.js';
export { VERSION } from './support/version.js';
export { drawFrame } from './render/draw.js';
export { DEFAULT_STYLE } from './render/style.js';
export * from './support/errors.js';

// The public types, re-exported for TypeScript users (JSDoc typedefs are a
// module's own types; these make them the entry's).
/** @typedef {import('./creature/skeleton.js').SkeletonModel} SkeletonModel */
/** @typedef {import('./creature/skeleton.js').BoneModel} BoneModel */
/** @typedef {import('./run/config.js').RunConfig} RunConfig */
/** @typedef {import('./fitness/index.js').FitnessTerms} FitnessTerms */
/** @typedef {import('./fitness/index.js').FitnessProfile} FitnessProfile */
/** @typedef {import('./gait/metrics.js').GaitMetrics} GaitMetrics */
/** @typedef {import('./gait/walk.js').WalkVerdict} WalkVerdict */
/** @typedef {import('./fitness/report.js').FitnessWeights} FitnessWeights */
/** @typedef {import('./genome/gene.js').Gene} Gene */
/** @typedef {import('./support/random.js').Random} Random */
/** @typedef {import('./optimizers/ga/genetic-algorithm.js').Individual} Individual */
/** @typedef {import('./optimizers/ga/genetic-algorithm.js').GeneticAlgorithmOptions} GeneticAlgorithmOptions */
/** @typedef {import('./optimizers/ga/genetic-algorithm.js').GeneticAlgorithmState} GeneticAlgorithmState */
/** @typedef {import('./optimizers/index.js').Optimizer} Optimizer */
/** @typedef {import('./optimizers/cmaes/cmaes.js').CmaesSettings} CmaesSettings */
/** @typedef {import('./optimizers/cmaes/cmaes.js').CmaesState} CmaesState */
/** @typedef {import('./optimizers/cmaes/cmaes.js').SymmetricEigen} SymmetricEigen */
/** @typedef {import('./optimizers/map-elites/map-elites.js').MapElitesSettings} MapElitesSettings */
/** @typedef {import('./optimizers/map-elites/map-elites.js').MapElitesState} MapElitesState */
/** @typedef {import('./optimizers/map-elites/archive.js').DescriptorSpec} DescriptorSpec */
/** @typedef {import('./run/evolve.js').GenerationReport} GenerationReport */
/** @typedef {import('./run/evolve.js').GenerationStep} GenerationStep */
/** @typedef {import('./run/evolve.js').Elite} Elite */
/** @typedef {import('./run/evolve.js').EvolveOptions} EvolveOptions */
/** @typedef {import('./run/evolve.js').RunSummary} RunSummary */
/** @typedef {import('./run/evaluator.js').Evaluator} Evaluator */
/** @typedef {import('./run/evaluator.js').EvaluationResult} EvaluationResult */
/** @typedef {import('./simulation/simulate.js').SimulationOptions} SimulationOptions */
/** @typedef {import('./simulation/simulate.js').SimulationResult} SimulationResult */
/** @typedef {import('./simulation/trajectory.js').Trajectory} Trajectory */
/** @typedef {import('./terrain/index.js').Terrain} Terrain */
/** @typedef {import('./fitness/tasks.js').Task} Task */
/** @typedef {import('./run/elite.js').ParsedElite} ParsedElite */
/** @typedef {import('./run/replay.js').ReplayResult} ReplayResult */
/** @typedef {import('./simulation/engine-identity.js').EngineIdentity} EngineIdentity */
/** @typedef {import('./support/runtime.js').RuntimeIdentity} RuntimeIdentity */
/** @typedef {import('./simulation/physics-adapter.js').Engine} Engine */
/** @typedef {import('./simulation/physics-adapter.js').World} World */
/** @typedef {import('./simulation/physics-adapter.js').AdapterModule} AdapterModule */
/** @typedef {import('./render/style.js').RenderStyle} RenderStyle */
