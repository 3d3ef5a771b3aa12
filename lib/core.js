// skelevo's engine-agnostic core: no Node built-ins, no physics engine, so it
// also runs in a browser. `skelevo` (lib/index.js) re-exports all of it.

export { validateSkeleton, bodyLength, SKELETON_DEFAULTS } from './skeleton.js';
export { GENES, GENES_PER_JOINT, GENE, geneAt } from './genes.js';
export { randomChromosome, validateChromosome, describeChromosome } from './chromosome.js';
export { createRandom, fromState } from './random.js';
export { mutateUniform } from './mutation.js';
export { twoPointCrossover } from './crossover.js';
export { rouletteWeights, rouletteSelect } from './roulette.js';
export { createGeneticAlgorithm, GA_DEFAULTS } from './genetic-algorithm.js';
export { createController } from './controller.js';
export { computeFitness, DEFAULT_FITNESS_WEIGHTS } from './fitness.js';
export { simulate, motorTorques, SIMULATION_DEFAULTS } from './simulate.js';
export { trajectoryHash } from './trajectory.js';
export { DEFAULT_CONFIG, resolveConfig } from './config.js';
export { createInlineEvaluator } from './evaluator.js';
export { evolve, evolveGenerations } from './evolve.js';
export { createEliteDocument, parseEliteDocument } from './elite.js';
export { replayElite, assertReplayMatches, FITNESS_TERMS } from './replay.js';
export { engineIdentity, sameEngine, describeEngine } from './engine-identity.js';
export { runtimeIdentity } from './runtime.js';
export { checkAdapterModule } from './physics-adapter.js';
export * from './errors.js';
export { VERSION } from './version.js';
export { drawFrame } from './render/draw.js';
export { planFrames, createCamera } from './render/view.js';
export { DEFAULT_STYLE } from './render/style.js';
