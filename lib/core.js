// skelevo's engine-agnostic core: no Node built-ins, no physics engine, so it
// also runs in a browser. `skelevo` (lib/index.js) re-exports all of it.

export { validateSkeleton, bodyLength, SKELETON_DEFAULTS } from './skeleton.js';
export { GENES, GENES_PER_JOINT, GENE, geneAt } from './genes.js';
export { randomChromosome, validateChromosome, describeChromosome } from './chromosome.js';
export { createRandom, fromState } from './random.js';
export { mutateUniform } from './mutation.js';
export { twoPointCrossover } from './crossover.js';
export { rouletteWeights, rouletteSelect } from './roulette.js';
export { rankWeights, rankSelect, tournamentSelect, SELECTIONS, RANK_PRESSURE, TOURNAMENT_SIZE } from './selection.js';
export { createGeneticAlgorithm, GA_DEFAULTS } from './optimizers/genetic-algorithm.js';
export { OPTIMIZERS, OPTIMIZER_NAMES, createRunOptimizer } from './optimizers/index.js';
export { createCmaes, CMAES_DEFAULTS, cmaesParameters, integerStdLowerBound } from './optimizers/cmaes.js';
export { createMapElites, MAP_ELITES_DEFAULTS } from './optimizers/map-elites.js';
export { createGridArchive } from './optimizers/archive.js';
export { createIsoLineEmitter } from './optimizers/emitters.js';
export { createScheduler } from './optimizers/scheduler.js';
export { MEASURES, DEFAULT_DESCRIPTOR, createDescriber } from './optimizers/descriptors.js';
export { createGeneSpace } from './optimizers/gene-space.js';
export { createBoundTransform } from './optimizers/bound-transform.js';
export { createController } from './controller.js';
export { CONTROLLERS, CONTROLLER_NAMES, DEFAULT_CONTROLLER, controllerGenes, controllerSpec, createControllerFor, validateControllerChromosome } from './controllers/index.js';
export { randomGenes, validateGenes } from './chromosome.js';
export { drawPerturbations, PERTURBATION_DEFAULTS } from './perturbation.js';
export { measureRobustness, disturbedReplay, walks, WALK } from './robustness.js';
export { computeFitness, DEFAULT_FITNESS_WEIGHTS, PROFILES, TERMS, resolveProfile, resolveScoring, composeProfile } from './fitness/index.js';
export { gaitMetrics } from './gait.js';
export { findGaitLoop, poseError, jointAnglesOf, LOOP_DEFAULTS } from './loop.js';
export { keyframeAnimation, spineAnimation, poseAt, reduceKeys, KEYFRAME_DEFAULTS, ANIMATION_FORMAT_VERSION, SPINE_VERSION } from './animation.js';
export { simulate, motorTorques, SIMULATION_DEFAULTS } from './simulate.js';
export { TERRAIN_KINDS, SEEDED_KINDS, buildTerrain, surfaceHeight } from './terrain/index.js';
export { terrainFor, withTerrain, sampleSeeds } from './terrain/model.js';
export { TASKS, TASK_NAMES, resolveTask } from './tasks.js';
export { trajectoryHash } from './trajectory.js';
export { DEFAULT_CONFIG, resolveConfig, simulationOptions } from './config.js';
export { LIMITS, LIMIT_PROFILES, limitsFor } from './limits.js';
export { checkRunLimits } from './limit-checks.js';
export { createInlineEvaluator } from './evaluator.js';
export { evolve, evolveGenerations } from './evolve.js';
export { createEliteDocument, parseEliteDocument } from './elite.js';
export { replayElite, assertReplayMatches, judgeWalk, FITNESS_TERMS } from './replay.js';
export { walkVerdict, WALK_BARS } from './walk.js';
export { LOCOMOTION_DEFAULTS, targetSpeed } from './fitness/locomotion.js';
export { engineIdentity, sameEngine, describeEngine } from './engine-identity.js';
export { runtimeIdentity } from './runtime.js';
export { checkAdapterModule } from './physics-adapter.js';
export * from './errors.js';

// The public types, re-exported for TypeScript users (JSDoc typedefs are a
// module's own types; these make them the entry's).
/** @typedef {import('./skeleton.js').SkeletonModel} SkeletonModel */
/** @typedef {import('./skeleton.js').BoneModel} BoneModel */
/** @typedef {import('./config.js').RunConfig} RunConfig */
/** @typedef {import('./fitness/index.js').FitnessTerms} FitnessTerms */
/** @typedef {import('./fitness/index.js').FitnessProfile} FitnessProfile */
/** @typedef {import('./gait.js').GaitMetrics} GaitMetrics */
/** @typedef {import('./walk.js').WalkVerdict} WalkVerdict */
/** @typedef {import('./fitness/report.js').FitnessWeights} FitnessWeights */
/** @typedef {import('./genes.js').Gene} Gene */
/** @typedef {import('./random.js').Random} Random */
/** @typedef {import('./optimizers/genetic-algorithm.js').Individual} Individual */
/** @typedef {import('./optimizers/genetic-algorithm.js').GeneticAlgorithmOptions} GeneticAlgorithmOptions */
/** @typedef {import('./optimizers/genetic-algorithm.js').GeneticAlgorithmState} GeneticAlgorithmState */
/** @typedef {import('./optimizers/index.js').Optimizer} Optimizer */
/** @typedef {import('./optimizers/cmaes.js').CmaesSettings} CmaesSettings */
/** @typedef {import('./optimizers/cmaes.js').CmaesState} CmaesState */
/** @typedef {import('./optimizers/cmaes.js').SymmetricEigen} SymmetricEigen */
/** @typedef {import('./optimizers/map-elites.js').MapElitesSettings} MapElitesSettings */
/** @typedef {import('./optimizers/map-elites.js').MapElitesState} MapElitesState */
/** @typedef {import('./optimizers/archive.js').DescriptorSpec} DescriptorSpec */
/** @typedef {import('./evolve.js').GenerationReport} GenerationReport */
/** @typedef {import('./evolve.js').GenerationStep} GenerationStep */
/** @typedef {import('./evolve.js').Elite} Elite */
/** @typedef {import('./evolve.js').EvolveOptions} EvolveOptions */
/** @typedef {import('./evolve.js').RunSummary} RunSummary */
/** @typedef {import('./evaluator.js').Evaluator} Evaluator */
/** @typedef {import('./evaluator.js').EvaluationResult} EvaluationResult */
/** @typedef {import('./simulate.js').SimulationOptions} SimulationOptions */
/** @typedef {import('./simulate.js').SimulationResult} SimulationResult */
/** @typedef {import('./trajectory.js').Trajectory} Trajectory */
/** @typedef {import('./terrain/index.js').Terrain} Terrain */
/** @typedef {import('./tasks.js').Task} Task */
/** @typedef {import('./elite.js').ParsedElite} ParsedElite */
/** @typedef {import('./replay.js').ReplayResult} ReplayResult */
/** @typedef {import('./engine-identity.js').EngineIdentity} EngineIdentity */
/** @typedef {import('./runtime.js').RuntimeIdentity} RuntimeIdentity */
/** @typedef {import('./physics-adapter.js').Engine} Engine */
/** @typedef {import('./physics-adapter.js').World} World */
/** @typedef {import('./physics-adapter.js').AdapterModule} AdapterModule */
/** @typedef {import('./render/style.js').RenderStyle} RenderStyle */
export { VERSION } from './version.js';
export { drawFrame } from './render/draw.js';
export { planFrames, createCamera } from './render/view.js';
export { DEFAULT_STYLE } from './render/style.js';
