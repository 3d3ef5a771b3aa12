// A MAP-Elites run's archive.json read back: every filled cell with a complete
// elite document, which `skelevo replay` and `render` take as it is. The
// document's shape is the core's (lib/run/archive-document.js), which the
// static page writes too; its pictures are lib/node/render/archive-media.js's.
import { checkArchiveShape } from '../../run/archive-document.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';
import { readJsonFile } from '../io/files.js';

/** Files a MAP-Elites run writes besides the usual ones. */
export const ARCHIVE_FILES = Object.freeze(['archive.json', 'archive.png', 'gallery.gif']);

/**
 * Reads an archive.json, checking its shape (each cell's elite is checked
 * when it is replayed).
 * @param {string} file
 */
export function readArchiveFile(file) {
  return checkArchiveShape(readJsonFile(file, { maxBytes: LIBRARY_LIMITS.checkpointBytes }), file);
}
