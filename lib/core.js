// skelevo's engine-agnostic core: no Node built-ins, no physics engine, so it
// also runs in a browser. `skelevo` (lib/index.js) re-exports all of it.

export { validateSkeleton, bodyLength, SKELETON_DEFAULTS } from './creature/skeleton.js';
export { GENES, GENES_PER_JOINT, GENE, geneAt, genesFor } from './controllers/open-loop/genes.js';
export { randomChromosome, validateChromosome, describeChromosome } from './controllers/open-loop/chromosome.js';
export { createRandom, fromState } from './support/random.js';
export { mutateUniform } from './optimizers/ga/mutation.js';
export { twoPointCrossover } from './optimizers/ga/crossover.js';
export { rouletteWeights, rouletteSelect } from './optimizers/ga/roulette.js';
export { rankWeights, rankSelect, tournamentSelect, SELECTIONS, RANK_PRESSURE, TOURNAMENT_SIZE } from './optimizers/ga/selection.js';
export { GA_DEFAULTS } from './optimizers/ga/genetic-algorithm.js';
// with `jointCount` for the report's gene table, as it always took
export { createGeneticAlgorithm } from './run/report-ga.js';
export { OPTIMIZERS, OPTIMIZER_NAMES } from './optimizers/index.js';
export { createRunOptimizer } from './run/optimizer.js';
export { estimateRun, ESTIMATE } from './run/estimate.js';
export { createCmaes, CMAES_DEFAULTS, cmaesParameters, integerStdLowerBound } from './optimizers/cmaes/cmaes.js';
export { createMapElites, MAP_ELITES_DEFAULTS } from './optimizers/map-elites/map-elites.js';
export { createGridArchive } from './optimizers/map-elites/archive.js';
export { createIsoLineEmitter } from './optimizers/map-elites/emitters.js';
export { createScheduler } from './optimizers/map-elites/scheduler.js';
export { MEASURES, DEFAULT_DESCRIPTOR, createDescriber } from './run/descriptors.js';
export { createGeneSpace } from './genome/gene-space.js';
export { createBoundTransform } from './optimizers/cmaes/bound-transform.js';
export { createController } from './controllers/open-loop/controller.js';
export { CONTROLLERS, CONTROLLER_NAMES, DEFAULT_CONTROLLER, controllerGenes, controllerSpec, createControllerFor, validateControllerChromosome } from './controllers/index.js';
export { BODY_MODES, DEFAULT_BODY_RANGE, MAX_BODY_RANGE, BODY_MEASURES, bodyPlan, bodySpec, bodySizes, drawnBodyValues } from './creature/body.js';
export { chromosomeGenes, validateRunChromosome, splitChromosome } from './run/genes.js';
export { randomGenes, validateGenes } from './genome/chromosome.js';
export { drawPerturbations, PERTURBATION_DEFAULTS } from './simulation/perturbation.js';
export { measureRobustness, disturbedReplay, walks, WALK } from './run/robustness.js';
export { computeFitness, DEFAULT_FITNESS_WEIGHTS, PROFILES, TERMS, resolveProfile, resolveScoring, composeProfile } from './fitness/index.js';
export { goalWords } from './fitness/goal-words.js';
export { gaitMetrics } from './gait/metrics.js';
export { findGaitLoop, poseError, jointAnglesOf, LOOP_DEFAULTS, loopCentiseconds, loopPlaySeconds } from './gait/loop.js';
export { keyframeAnimation, spineAnimation, poseAt, reduceKeys, KEYFRAME_DEFAULTS, ANIMATION_FORMAT_VERSION, SPINE_VERSION } from './animation/keyframes.js';
export { simulate, motorTorques, SIMULATION_DEFAULTS } from './simulation/simulate.js';
export { TERRAIN_KINDS, SEEDED_KINDS, buildTerrain, surfaceHeight } from './terrain/index.js';
export { terrainFor, withTerrain, sampleSeeds } from './creature/ground.js';
export { TASKS, TASK_NAMES, resolveTask } from './fitness/tasks.js';
export { trajectoryHash } from './simulation/trajectory.js';
export { DEFAULT_CONFIG, resolveConfig, simulationOptions } from './run/config.js';
export { registryDescriptors, settingOwner } from './run/registries.js';
// Named settings known to work (walk, reach, explore, jump, climb): config.recipe.
export { RECIPES, RECIPE_NAMES, resolveRecipe, recipeSettings } from './recipes/index.js';
// The run settings a user sets by name (the command line's flags), and the flag an error's path stands for.
export { RUN_FLAGS, flagForPath, configFromFlags } from './run/run-flags.js';
export { LIMITS, LIMIT_PROFILES, limitsFor } from './support/limits.js';
export { checkRunLimits } from './run/run-limits.js';
export { createInlineEvaluator } from './run/evaluator.js';
export { evolve, evolveGenerations } from './run/evolve.js';
export { createViewGate, VIEW_WAIT_MS } from './run/view-gate.js';
export { createEliteDocument, parseEliteDocument } from './run/elite.js';
export { replayElite, assertReplayMatches, judgeWalk, FITNESS_TERMS } from './run/replay.js';
// What the studio's page is told of a replay, and what it may ask for (its column of the limits table), in either of its homes.
export { replayReply, packTrajectory } from './run/replay-reply.js';
// What a renderer draws of an elite, its frames as GIF bytes with a given encoder, and a MAP-Elites run's archive.json:
// the CLI's, and the static page's, which makes its GIFs and archives in the browser.
export { prepareReplay } from './run/render-replay.js';
export { encodeGifFrames, STUDIO_GIF } from './render/gif.js';
export { archiveDocument, checkArchiveShape } from './run/archive-document.js';
export { STUDIO_LIMITS, studioSkeleton, studioConfig, checkStudioRun, parseStudioElite } from './run/studio-limits.js';
export { checkRunRequest } from './run/run-request.js';
export { goalLevelFor } from './fitness/index.js';
export { walkVerdict, WALK_BARS } from './gait/walk.js';
export { readFeet, GAIT_BARS } from './gait/feet.js';
export { recordedConfig } from './run/versions.js';
export { findLegs, legLength } from './creature/legs.js';
export { bodyFacts } from './creature/body-facts.js';
export { LOCOMOTION_DEFAULTS, targetSpeed, froudeHeight } from './fitness/locomotion.js';
export { engineIdentity, sameEngine, describeEngine } from './simulation/engine-identity.js';
export { runtimeIdentity } from './support/runtime.js';
export { formatQuantity, formatMass, formatLength } from './support/units.js';
export { checkAdapterModule } from './simulation/physics-adapter.js';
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
export { VERSION } from './support/version.js';
export { drawFrame } from './render/draw.js';
export { planFrames, createCamera } from './render/view.js';
export { DEFAULT_STYLE } from './render/style.js';
