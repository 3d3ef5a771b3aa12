// What a run directory holds, by name: the files a run writes and the marker
// only skelevo writes (`.skelevo-run`). The run writes them
// (lib/node/runs/), `skelevo validate` and the studio read them.
import { join } from 'node:path';
import { ARCHIVE_FILES } from './archive-file.js';
import { OPTIMIZERS } from '../../optimizers/index.js';

/** The marker: a directory with this file was made by skelevo for a run. */
export const RUN_MARKER = '.skelevo-run';

/** The files of a run, beside its marker. */
export const RUN_FILES = Object.freeze(['config.json', 'elite.json', 'elites.jsonl', 'generations.jsonl', 'champions.jsonl', 'checkpoint.json', ...ARCHIVE_FILES]);

/**
 * The paths of the files a run writes in its directory (docs/runs.md says
 * what each holds).
 * @typedef {object} RunFiles
 * @property {string} config       config.json: the run's settings, engine and runtime
 * @property {string} elite        elite.json: the best individual so far, replayable on its own
 * @property {string} elites       elites.jsonl: one line per improved elite (what the evolution film replays)
 * @property {string} generations  generations.jsonl: one report per finished generation
 * @property {string} champions    champions.jsonl: each generation's best few and its spread (lib/run/champions.js)
 * @property {string} checkpoint   checkpoint.json: what resume continues from
 * @property {string} [archive]    archive.json: MAP-Elites' archive (only under that optimizer)
 */

/**
 * The files of the run in `dir`.
 * @param {string} dir
 * @param {{ optimizer: string }} [config]  with an optimizer that keeps an archive (MAP-Elites), its archive too
 * @returns {RunFiles}
 */
export function runFilesOf(dir, config) {
  return {
    config: join(dir, 'config.json'),
    elite: join(dir, 'elite.json'),
    elites: join(dir, 'elites.jsonl'),
    generations: join(dir, 'generations.jsonl'),
    champions: join(dir, 'champions.jsonl'),
    checkpoint: join(dir, 'checkpoint.json'),
    ...(OPTIMIZERS[config?.optimizer ?? '']?.archive ? { archive: join(dir, 'archive.json') } : {}),
  };
}
