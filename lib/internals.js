// skelevo/internals: everything of lib/index.js and lib/core-internals.js,
// and the Node modules' internals the CLI uses. No promise of stability: a
// name here may change or go in any release; the public API is lib/index.js.

export * from './index.js';
export * from './core-internals.js';
// Node's evolve shadows the core's (index.js exports it; core-internals.js,
// through core.js, the core's), so it is named here or neither would be.
export { evolve, evolveGenerations } from './node/runs/evolve.js';
export { loadSkeletonFile, DEFAULT_PRESET } from './node/runs/presets.js';
export { DEFAULT_ENGINE, BUILTIN_ADAPTERS } from './node/engines/engine-loader.js';
export { readCheckpoint } from './node/runs/run.js';
export { isPreparedRun, defaultRunDir } from './node/runs/prepare.js';
export { readArchiveFile } from './node/documents/archive-file.js';
export { renderArchiveHeatmap, renderGallery, writeArchiveMedia } from './node/render/archive-media.js';
export { readArchiveCell } from './node/documents/elite-file.js';
export { POOL_DEFAULTS } from './node/evaluation/pool-evaluator.js';
export { WORKER_POOL_DEFAULTS } from './node/evaluation/worker-pool.js';
export { redactUrl } from './node/queue/redact.js';
export { checkWorkers, maxWorkers } from './node/evaluation/worker-count.js';
export { pngFrameName, svgFrameName, gifPalette, RENDER_DEFAULTS } from './node/render/render.js';
export { SPRITE_FRAME, MAX_ATLAS_SIDE } from './node/render/spritesheet.js';
export { FILM_DEFAULTS } from './node/render/film.js';
export { runFile } from './node/documents/run-file.js';
export { goalLevelOf, goalWordsOf, plotTitle } from './node/render/plot.js';
export { validateFile, FILE_KINDS } from './node/documents/validate.js';
export { checkEnvironment } from './node/doctor.js';
