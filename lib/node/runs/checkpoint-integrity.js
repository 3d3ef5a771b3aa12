// Moved to lib/node/documents/checkpoint-integrity.js. run.js and prepare.js, being rewritten
// on another branch, still import this path: once that work is merged, point
// their imports there and delete this file (the branch "rooms" says how).
export * from '../documents/checkpoint-integrity.js';
