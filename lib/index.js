// skelevo's public API: the core (skelevo/core) and what needs Node (files,
// presets, engines by name, worker threads, rendering with node-canvas). What
// is exported here is the documented surface (docs/library.md lists it) and
// changes only with a major version; the CLI, the benchmarks and the tests
// also use lib/internals.js (`skelevo/internals`), which may change in any
// release.

export * from './core.js';

/** @typedef {import('./node/runs/evolve.js').NodeEvolveOptions} NodeEvolveOptions */
/** @typedef {import('./node/runs/run.js').RunOptions} RunOptions */
/** @typedef {import('./node/runs/run.js').RunOnDisk} RunOnDisk */
/** @typedef {import('./node/runs/run.js').CompleteRunOnDisk} CompleteRunOnDisk */
/** @typedef {import('./node/documents/run-layout.js').RunFiles} RunFiles */
/** @typedef {import('./node/render/render.js').Replay} Replay */
export { listPresets, loadPreset } from './node/runs/presets.js';
export { loadEngine } from './node/engines/engine-loader.js';
export { runEvolution } from './node/runs/run.js';
// A run as a user asks for it, checked once and frozen: what runEvolution(), the CLI and the studio start.
export { prepareRun } from './node/runs/prepare.js';
// CMA-ES's eigendecomposition (ml-matrix), which the core takes as an option.
export { symmetricEigen } from './node/engines/eigen.js';
export { readEliteFile, replayEliteFile, engineForElite } from './node/documents/elite-file.js';
// Node's evolve: engines by name, worker-thread evaluation (shadows the core's).
export { evolve, evolveGenerations } from './node/runs/evolve.js';
export { createPoolEvaluator } from './node/evaluation/pool-evaluator.js';
// Worker threads kept warm across runs (the studio, a queue worker, sweeps).
export { createWorkerPool } from './node/evaluation/worker-pool.js';
// Distributed evaluation (BullMQ and ioredis are loaded only when it is used).
export { startQueueWorker } from './node/queue/lazy.js';
export { QUEUE_DEFAULTS, QUEUE_WORKER_DEFAULTS } from './node/queue/defaults.js';
// Rendering and plotting (node-canvas is loaded only when they are called).
export { renderFrames, renderPngSequence, renderSvgSequence, renderGif, GIF_MAX_FPS } from './node/render/render.js';
export { renderSpriteSheet, SPRITE_STYLE } from './node/render/spritesheet.js';
export { renderFilm } from './node/render/film.js';
export { readRunElites } from './node/documents/run-elites.js';
export { writeAnimationFiles } from './node/render/animation-files.js';
export { plotGenerations } from './node/render/plot.js';
export { readGenerations } from './node/documents/generations-file.js';
export { CanvasMissingError } from './node/render/canvas.js';
export { checkDocument } from './support/documents.js';
export { readConfigFile } from './node/documents/config-file.js';
export { startStudio } from './node/studio/server.js';
export { checkAdapter } from './node/testing/conformance.js';
