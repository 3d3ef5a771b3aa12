// What a run directory holds: the files a run writes, and a marker that
// only skelevo writes (`.skelevo-run`), so that a folder of the user's own
// that happens to hold a config.json is never taken for a run. The studio
// lists, resumes and deletes marked directories only, and deletes only the
// files a run writes: a directory that also holds anything else is refused
// whole, so that nothing of the user's is ever removed with it.
import { readdirSync, lstatSync, existsSync, rmSync, rmdirSync, renameSync } from 'node:fs';
import { randomBytes } from 'node:crypto';
import { join, dirname, basename } from 'node:path';
import { RUN_MARKER, RUN_FILES } from '../documents/run-layout.js';
import { writeJsonAtomic, readJsonFile, fsReason } from '../io/files.js';
import { lockRun, isLockFile } from './run-lock.js';
import { SkelevoError, FileSystemError } from '../../support/errors.js';
import { VERSION } from '../../support/version.js';

// The directory's layout is a document's (lib/node/documents/run-layout.js:
// `skelevo validate` reads it too); run.js, prepare.js and the studio name
// it through here, beside what a run does to its directory.
export { RUN_MARKER, RUN_FILES, runFilesOf } from '../documents/run-layout.js';
/** @typedef {import('../documents/run-layout.js').RunFiles} RunFiles */

/** Folders a run writes: its renders (evolve --render-every), and the runs --force moved aside. */
const RENDER = /^generation-\d{5,}\.gif$/;
const REPLACED = /^replaced-\d+$/;
/** A file being written atomically when a kill came (files.js: `.NAME.RANDOM.tmp`; before, `.NAME.PID.tmp`). */
/** @param {string} name */
const TEMPORARY = (name) => new RegExp(`^\\.${name.replace(/\./g, '\\.')}\\.(\\d+|[0-9a-f]{16})\\.tmp$`);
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
  try {
    if (!lstatSync(join(dir, RUN_MARKER), { throwIfNoEntry: false })?.isFile()) return false;
    return /** @type {any} */ (readJsonFile(join(dir, RUN_MARKER), { links: 'refuse' }))?.kind === 'skelevo-run';
  } catch {
    return false;
  }
}

/**
 * Whether `dir` is a run's own directory: a directory itself, not a link to
 * one (whose target, wherever it is, is no run of this folder's), that
 * holds skelevo's marker.
 * @param {string} dir
 */
export function isRunDirectory(dir) {
  let st;
  try {
    st = lstatSync(dir, { throwIfNoEntry: false });
  } catch {
    return false;
  }
  return Boolean(st?.isDirectory()) && isMarkedRun(dir);
}

/**
 * The state of a run's files, as one string: each file's size, time and
 * inode. Two reads of it differ if anything was written between them (an
 * append changes the size, an atomic replace the inode).
 * @param {string} dir
 */
export function runFilesState(dir) {
  return [...RUN_FILES, RUN_MARKER].map((f) => {
    const st = lstatSync(join(dir, f), { throwIfNoEntry: false, bigint: true });
    return st ? `${f}:${st.size}:${st.mtimeNs}:${st.ino}` : `${f}:-`;
  }).join('|');
}

/** Whether a directory holds (part of) a run, as the CLI decides it: one of its files, marked or not. */
/** @param {string} dir */
export const holdsRun = (dir) => RUN_FILES.some((f) => existsSync(join(dir, f)));

/**
 * The entries under `dir` that no run writes, as paths relative to it.
 * @param {string} dir
 * @returns {string[]}
 */
export function foreignEntries(dir) {
  /** @type {string[]} */
  const foreign = [];
  /** @param {string} at @param {string} rel  `at` relative to `dir` @param {boolean} top  whether `at` is `dir` */
  const visit = (at, rel, top) => {
    for (const d of readdirSync(at, { withFileTypes: true })) {
      const name = `${rel}${d.name}`;
      if (d.isFile() && (RUN_FILES.includes(d.name) || (top && (d.name === RUN_MARKER || isLockFile(d.name))) || TEMPORARIES.some((t) => t.test(d.name)))) continue;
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
 * Deletes a marked run directory, and nothing else: only a directory itself
 * (never through a link), that holds nothing but what a run writes, and
 * that no run is writing (the deleter holds its lock meanwhile). It is
 * first renamed out of sight, in one step, and then emptied: a refusal, or
 * a failure of that rename, deletes nothing.
 * @param {string} dir
 */
export function deleteRunDirectory(dir) {
  if (lstatSync(dir, { throwIfNoEntry: false })?.isSymbolicLink()) {
    throw new SkelevoError('is a symbolic link: skelevo deletes only the directories of its own runs, never what a link points to', { file: dir });
  }
  if (!isRunDirectory(dir)) throw new SkelevoError(`holds no ${RUN_MARKER} marker: skelevo deletes only the directories of its own runs`, { file: dir });
  const lock = lockRun(dir, 'delete');
  let away;
  try {
    const foreign = foreignEntries(dir);
    if (foreign.length) {
      const shown = foreign.slice(0, 3).map((f) => JSON.stringify(f)).join(', ');
      throw new SkelevoError(`holds ${foreign.length === 1 ? 'a file' : `${foreign.length} files`} that no run writes (${shown}${foreign.length > 3 ? ', …' : ''}): `
        + 'delete it by hand, or move those out first', { file: dir });
    }
    away = join(dirname(dir), `.${basename(dir)}.deleting-${randomBytes(6).toString('hex')}`);
    try {
      renameSync(dir, away);
    } catch (e) {
      throw new SkelevoError(`could not be deleted (${fsReason(e)}): nothing was deleted`, { file: dir });
    }
  } catch (e) {
    lock.release();
    throw e;
  }
  // Out of sight, and empty of anything but a run's files: emptied file by file.
  /** @param {string} at */
  const removeFiles = (at) => {
    for (const d of readdirSync(at, { withFileTypes: true })) {
      if (d.isDirectory()) {
        removeFiles(join(at, d.name));
        rmdirSync(join(at, d.name));
      } else rmSync(join(at, d.name));
    }
  };
  try {
    removeFiles(away);
    rmdirSync(away);
  } catch (e) {
    throw new FileSystemError(`was moved to ${away} to be deleted, and could not be emptied (${fsReason(e)}): delete that by hand`, { file: dir });
  } finally {
    lock.release(); // its file went with the directory
  }
}
