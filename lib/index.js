// skelevo's public API. Everything a program needs is exported here; the CLI
// (bin/skelevo.js) uses nothing else. The browser-safe part is `skelevo/core`.

export * from './core.js';

/** @typedef {import('./node/evolve.js').NodeEvolveOptions} NodeEvolveOptions */
/** @typedef {import('./node/run.js').RunOptions} RunOptions */
/** @typedef {import('./node/render.js').Replay} Replay */
export { listPresets, loadPreset, loadSkeletonFile } from './node/presets.js';
export { loadEngine, DEFAULT_ENGINE, BUILTIN_ADAPTERS } from './node/engine-loader.js';
export { runEvolution, readCheckpoint, defaultRunDir } from './node/run.js';
// CMA-ES's eigendecomposition (ml-matrix), which the core takes as an option.
export { symmetricEigen } from './node/eigen.js';
export { archiveDocument, readArchiveFile, renderArchiveHeatmap, renderGallery, writeArchiveMedia } from './node/archive-files.js';
export { readEliteFile, replayEliteFile, engineForElite } from './node/elite-file.js';
// Node's evolve: engines by name, worker-thread evaluation (shadows the core's).
export { evolve, evolveGenerations } from './node/evolve.js';
export { createPoolEvaluator, POOL_DEFAULTS } from './node/pool-evaluator.js';
// Worker threads kept warm across runs (the studio, a queue worker, sweeps).
export { createWorkerPool, WORKER_POOL_DEFAULTS } from './node/worker-pool.js';
// Distributed evaluation (BullMQ and ioredis are loaded only when it is used).
export { startQueueWorker } from './node/queue/lazy.js';
export { QUEUE_DEFAULTS } from './node/queue/defaults.js';
// Rendering and plotting (node-canvas is loaded only when they are called).
export { prepareReplay, renderFrames, renderPngSequence, renderSvgSequence, renderGif, pngFrameName, svgFrameName, gifPalette, RENDER_DEFAULTS } from './node/render.js';
export { renderSpriteSheet, SPRITE_STYLE, MAX_ATLAS_SIDE } from './node/spritesheet.js';
export { readRunElites, renderFilm, FILM_DEFAULTS } from './node/film.js';
export { runFile } from './node/run-file.js';
export { writeAnimationFiles } from './node/animation-files.js';
export { plotGenerations, readGenerations, goalLevelOf } from './node/plot.js';
export { CanvasMissingError } from './node/canvas.js';
export { checkDocument } from './documents.js';
export { validateFile } from './node/validate.js';
export { readConfigFile } from './node/config-file.js';
export { startStudio } from './node/studio/server.js';
export { checkAdapter } from './node/conformance.js';
