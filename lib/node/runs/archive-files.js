// Split into lib/node/documents/archive-file.js (reading archive.json) and
// lib/node/render/archive-media.js (its pictures). run.js, being rewritten on
// another branch, still imports this path: once that work is merged, point
// its import there and delete this file (the branch "rooms" says how).
export { archiveDocument } from '../../run/archive-document.js';
export { writeArchiveMedia } from '../render/archive-media.js';
