// skelevo's public API. Everything a program needs is exported here; the CLI
// (bin/skelevo.js) uses nothing else. The browser-safe part is `skelevo/core`.

export * from './core.js';

/** @typedef {import('./node/runs/evolve.js').NodeEvolveOptions} NodeEvolveOptions */
/** @typedef {import('./node/runs/run.js').RunOptions} RunOptions */
/** @typedef {import('./node/runs/run.js').RunOnDisk} RunOnDisk */
/** @typedef {import('./node/runs/run.js').CompleteRunOnDisk} CompleteRunOnDisk */
/** @typedef {import('./node/runs/run-files.js').RunFiles} RunFiles */
/** @typedef {import('./node/render/render.js').Replay} Replay */
export { listPresets, loadPreset, loadSkeletonFile, DEFAULT_PRESET } from './node/runs/presets.js';
export { loadEngine, DEFAULT_ENGINE, BUILTIN_ADAPTERS } from './node/engines/engine-loader.js';
export { runEvolution, readCheckpoint } from './node/runs/run.js';
// A run as a user asks for it, checked once and frozen: what runEvolution(), the CLI and the studio start.
export { prepareRun, isPreparedRun, defaultRunDir } from './node/runs/prepare.js';
// CMA-ES's eigendecomposition (ml-matrix), which the core takes as an option.
export { symmetricEigen } from './node/engines/eigen.js';
export { readArchiveFile, renderArchiveHeatmap, renderGallery, writeArchiveMedia } from './node/runs/archive-files.js';
export { readEliteFile, readArchiveCell, replayEliteFile, engineForElite } from './node/runs/elite-file.js';
// Node's evolve: engines by name, worker-thread evaluation (shadows the core's).
export { evolve, evolveGenerations } from './node/runs/evolve.js';
export { createPoolEvaluator, POOL_DEFAULTS } from './node/evaluation/pool-evaluator.js';
// Worker threads kept warm across runs (the studio, a queue worker, sweeps).
export { createWorkerPool, WORKER_POOL_DEFAULTS } from './node/evaluation/worker-pool.js';
// Distributed evaluation (BullMQ and ioredis are loaded only when it is used).
export { startQueueWorker } from './node/queue/lazy.js';
export { QUEUE_DEFAULTS, QUEUE_WORKER_DEFAULTS } from './node/queue/defaults.js';
// A Redis URL with its password hidden, for anything that shows one.
export { redactUrl } from './node/queue/redact.js';
// The thread counts a machine allows, checked as every pool checks them.
export { checkWorkers, maxWorkers } from './node/evaluation/worker-count.js';
// Rendering and plotting (node-canvas is loaded only when they are called).
export { renderFrames, renderPngSequence, renderSvgSequence, renderGif, pngFrameName, svgFrameName, gifPalette, RENDER_DEFAULTS, GIF_MAX_FPS } from './node/render/render.js';
export { renderSpriteSheet, SPRITE_STYLE, SPRITE_FRAME, MAX_ATLAS_SIDE } from './node/render/spritesheet.js';
export { readRunElites, renderFilm, FILM_DEFAULTS } from './node/runs/film.js';
export { runFile } from './node/runs/run-file.js';
export { writeAnimationFiles } from './node/render/animation-files.js';
export { plotGenerations, readGenerations, goalLevelOf, goalWordsOf, plotTitle } from './node/render/plot.js';
export { CanvasMissingError } from './node/render/canvas.js';
export { checkDocument } from './support/documents.js';
export { validateFile, FILE_KINDS } from './node/runs/validate.js';
export { readConfigFile } from './node/runs/config-file.js';
export { startStudio } from './node/studio/server.js';
export { checkAdapter } from './node/testing/conformance.js';
export { checkEnvironment } from './node/doctor.js';
