// What a run directory holds: the files a run writes, and a marker that
// only skelevo writes (`.skelevo-run`), so that a folder of the user's own
// that happens to hold a config.json is never taken for a run. The studio
// lists, resumes and deletes marked directories only, and deletes only the
// files a run writes: a directory that also holds anything else is refused
// whole, so that nothing of the user's is ever removed with it.
import { readdirSync, statSync, existsSync, rmSync, rmdirSync } from 'node:fs';
import { join } from 'node:path';
import { ARCHIVE_FILES } from './archive-files.js';
import { writeJsonAtomic, readJsonFile } from '../io/files.js';
import { SkelevoError } from '../../support/errors.js';
import { VERSION } from '../../support/version.js';

/** The marker: a directory with this file was made by skelevo for a run. */
export const RUN_MARKER = '.skelevo-run';

/** The files of a run, beside its marker. */
export const RUN_FILES = Object.freeze(['config.json', 'elite.json', 'elites.jsonl', 'generations.jsonl', 'checkpoint.json', ...ARCHIVE_FILES]);

/**
 * The files of the run in `dir`.
 * @param {string} dir
 * @param {{ optimizer: string }} [config]  with MAP-Elites, its archive too
 */
export function runFilesOf(dir, config) {
  return {
    config: join(dir, 'config.json'),
    elite: join(dir, 'elite.json'),
    elites: join(dir, 'elites.jsonl'),
    generations: join(dir, 'generations.jsonl'),
    checkpoint: join(dir, 'checkpoint.json'),
    ...(config?.optimizer === 'map-elites' ? { archive: join(dir, 'archive.json') } : {}),
  };
}

/** Folders a run writes: its renders (evolve --render-every), and the runs --force moved aside. */
const RENDER = /^generation-\d{5,}\.gif$/;
const REPLACED = /^replaced-\d+$/;
/** A file being written atomically when a kill came (files.js: `.NAME.PID.tmp`). */
const TEMPORARY = (name) => new RegExp(`^\\.${name.replace(/\./g, '\\.')}\\.\\d+\\.tmp$`);
const TEMPORARIES = [...RUN_FILES, RUN_MARKER].map(TEMPORARY);

/**
 * Marks `dir` as a run's: written when a run starts there, and when an
 * older run (from before the marker) is resumed.
 * @param {string} dir
 */
export function writeRunMarker(dir) {
  writeJsonAtomic(join(dir, RUN_MARKER), { kind: 'skelevo-run', version: 1, skelevo: VERSION });
}

/**
 * Whether `dir` holds skelevo's marker (a directory of the user's own that
 * holds a config.json does not).
 * @param {string} dir
 */
export function isMarkedRun(dir) {
  const file = join(dir, RUN_MARKER);
  if (!statSync(file, { throwIfNoEntry: false })?.isFile()) return false;
  try {
    return /** @type {any} */ (readJsonFile(file))?.kind === 'skelevo-run';
  } catch {
    return false;
  }
}

/** Whether a directory holds (part of) a run, as the CLI decides it: one of its files, marked or not. */
export const holdsRun = (dir) => RUN_FILES.some((f) => existsSync(join(dir, f)));

/**
 * The entries under `dir` that no run writes, as paths relative to it.
 * @param {string} dir
 * @returns {string[]}
 */
export function foreignEntries(dir) {
  const foreign = [];
  const visit = (at, rel, top) => {
    for (const d of readdirSync(at, { withFileTypes: true })) {
      const name = `${rel}${d.name}`;
      if (d.isFile() && (RUN_FILES.includes(d.name) || (top && d.name === RUN_MARKER) || TEMPORARIES.some((t) => t.test(d.name)))) continue;
      if (d.isDirectory() && d.name === 'renders') {
        for (const r of readdirSync(join(at, d.name), { withFileTypes: true })) {
          if (!(r.isFile() && RENDER.test(r.name))) foreign.push(`${name}/${r.name}`);
        }
        continue;
      }
      if (d.isDirectory() && top && REPLACED.test(d.name)) {
        visit(join(at, d.name), `${name}/`, false);
        continue;
      }
      foreign.push(name);
    }
  };
  visit(dir, '', true);
  return foreign;
}

/**
 * Deletes a marked run directory: the files a run writes, then the
 * folders, one by one. A directory that holds anything else is refused with
 * what it holds, and nothing is deleted.
 * @param {string} dir
 */
export function deleteRunDirectory(dir) {
  if (!isMarkedRun(dir)) throw new SkelevoError(`holds no ${RUN_MARKER} marker: skelevo deletes only the directories of its own runs`, { file: dir });
  const foreign = foreignEntries(dir);
  if (foreign.length) {
    const shown = foreign.slice(0, 3).map((f) => JSON.stringify(f)).join(', ');
    throw new SkelevoError(`holds ${foreign.length === 1 ? 'a file' : `${foreign.length} files`} that no run writes (${shown}${foreign.length > 3 ? ', …' : ''}): `
      + 'delete it by hand, or move those out first', { file: dir });
  }
  const removeFiles = (at) => {
    for (const d of readdirSync(at, { withFileTypes: true })) {
      if (d.isDirectory()) {
        removeFiles(join(at, d.name));
        rmdirSync(join(at, d.name));
      } else if (d.name !== RUN_MARKER || at !== dir) rmSync(join(at, d.name));
    }
  };
  try {
    removeFiles(dir);
    // the marker last: a delete cut short leaves a directory that is still known as a run's
    rmSync(join(dir, RUN_MARKER));
    rmdirSync(dir);
  } catch (e) {
    // a file that appeared meanwhile stays, and so does the directory around it
    throw new SkelevoError(`could not be deleted completely (${e.code ?? e.message})`, { file: dir });
  }
}
