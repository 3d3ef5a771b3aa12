// File I/O with user-facing errors: reading JSON names the file and where it
// broke; writing is atomic (temp file, fsync, rename) so that a crash or a
// kill leaves either the old file or the new one, never half of one.
import { writeFileSync, openSync, fsyncSync, closeSync, renameSync, rmSync, appendFileSync, readSync, statSync, mkdirSync } from 'node:fs';
import { dirname, basename, join, resolve } from 'node:path';
import { FileFormatError, SkelevoError } from '../../support/errors.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';

const MiB = 1024 * 1024;
const sizeOf = (bytes) => (bytes % MiB === 0 ? `${bytes / MiB} MiB` : `${bytes} bytes`);

/**
 * A file's text, read up to a limit: a device that never ends (/dev/zero)
 * or a file far larger than any document is refused once the limit is
 * passed, not read into memory until it runs out.
 * @param {string} file
 * @param {{ maxBytes?: number }} [options]  default: the library's limit on one document
 * @returns {string}
 */
export function readTextFile(file, { maxBytes = LIBRARY_LIMITS.documentBytes } = {}) {
  let fd;
  try {
    fd = openSync(file, 'r');
  } catch (e) {
    throw new FileFormatError(e.code === 'ENOENT' ? 'no such file' : `cannot be read (${e.code ?? e.message})`, { file });
  }
  try {
    const chunks = [];
    let size = 0;
    for (;;) {
      const chunk = Buffer.allocUnsafe(Math.min(MiB, maxBytes + 1 - size));
      let n;
      try {
        n = readSync(fd, chunk, 0, chunk.length, null);
      } catch (e) {
        throw new FileFormatError(e.code === 'EISDIR' ? 'is a directory, expected a JSON file' : `cannot be read (${e.code ?? e.message})`, { file });
      }
      if (n === 0) break;
      size += n;
      if (size > maxBytes) throw new FileFormatError(`is larger than ${sizeOf(maxBytes)} (skelevo's limit for one file it reads)`, { file });
      chunks.push(chunk.subarray(0, n));
    }
    return Buffer.concat(chunks, size).toString('utf8');
  } finally {
    closeSync(fd);
  }
}

/**
 * @param {string} file
 * @param {{ maxBytes?: number }} [options]  default: the library's limit on one document
 * @returns {unknown}
 */
export function readJsonFile(file, { maxBytes } = {}) {
  return parseJson(readTextFile(file, { maxBytes }), { file });
}

/**
 * JSON text as readJsonFile parses it, with the same one-line error naming
 * where it breaks.
 * @param {string} text
 * @param {{ file?: string }} [where]
 * @returns {unknown}
 */
export function parseJson(text, { file } = {}) {
  if (text.trim() === '') throw new FileFormatError('is empty, expected JSON', { file });
  try {
    return JSON.parse(text);
  } catch (e) {
    const offset = jsonErrorOffset(text);
    const before = text.slice(0, offset);
    const line = before.split('\n').length;
    const column = offset - before.lastIndexOf('\n');
    const near = JSON.stringify(text.slice(Math.max(0, offset - 12), offset + 8));
    throw new FileFormatError(`not valid JSON at line ${line}, column ${column} (near ${near})`, { file });
  }
}

/**
 * The offset of the first character that makes `text` invalid JSON. V8
 * names a position for some errors and not for others, so find it directly:
 * a prefix of the text that stops before the bad character fails only for
 * running out of input, and every longer prefix fails for the bad character,
 * so a binary search over prefix lengths finds it.
 * @param {string} text
 */
export function jsonErrorOffset(text) {
  const failsInside = (k) => {
    try {
      JSON.parse(text.slice(0, k));
      return false;
    } catch (e) {
      if (/Unexpected end/.test(e.message)) return false;
      const m = /position (\d+)/.exec(e.message);
      return !(m && Number(m[1]) >= k);
    }
  };
  let lo = 0;
  let hi = text.length;
  if (!failsInside(hi)) return text.length; // only the end was missing
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (failsInside(mid + 1)) hi = mid; else lo = mid + 1;
  }
  return lo;
}

function fsyncPath(path, flags) {
  const fd = openSync(path, flags);
  try { fsyncSync(fd); } finally { closeSync(fd); }
}

/**
 * Replaces `file` with `text` atomically.
 * @param {string} file
 * @param {string | Uint8Array} text
 */
export function writeFileAtomic(file, text) {
  const tmp = join(dirname(file), `.${basename(file)}.${process.pid}.tmp`);
  try {
    writeFileSync(tmp, text);
    fsyncPath(tmp, 'r+');
    renameSync(tmp, file);
  } catch (e) {
    rmSync(tmp, { force: true });
    throw e;
  }
  try { fsyncPath(dirname(file), 'r'); } catch { /* some filesystems cannot fsync a directory */ }
}

/** Writes a value as pretty JSON, atomically. */
export function writeJsonAtomic(file, value) {
  writeFileAtomic(file, `${JSON.stringify(value, null, 2)}\n`);
}

/**
 * Appends one JSON line.
 * @returns {string} the line, with its newline
 */
export function appendJsonLine(file, value) {
  const line = `${JSON.stringify(value)}\n`;
  appendFileSync(file, line);
  return line;
}

/**
 * Makes sure `dir` is a directory, creating it and its missing parents. Each
 * is created on its own, never with a recursive mkdir: that one loops for
 * ever where a parent exists but refuses children (/proc). A path that is a
 * file, or that cannot be created, is refused in one line naming it.
 * @param {string} dir
 * @returns {boolean} whether it was created
 */
export function ensureDirectory(dir) {
  const missing = [];
  let at = resolve(dir);
  for (;;) {
    const st = statOrNull(at);
    if (st) {
      if (!st.isDirectory()) {
        throw new SkelevoError(at === resolve(dir) ? 'is not a directory (a file of that name is in the way)' : `cannot be created: ${at} is not a directory`, { file: dir });
      }
      break;
    }
    missing.unshift(at);
    const up = dirname(at);
    if (up === at) break;
    at = up;
  }
  for (const d of missing) {
    try {
      mkdirSync(d);
    } catch (e) {
      if (e.code === 'EEXIST' && statOrNull(d)?.isDirectory()) continue;
      throw new SkelevoError(`cannot be created (${e.code ?? e.message}${d === resolve(dir) ? '' : ` at ${d}`})`, { file: dir });
    }
  }
  return missing.length > 0;
}

/**
 * A path's stat, or null where there is nothing: no entry, or a parent that
 * is a file (ENOTDIR, which statSync's throwIfNoEntry does not cover).
 * @param {string} path
 */
export function statOrNull(path) {
  try {
    return statSync(path, { throwIfNoEntry: false }) ?? null;
  } catch (e) {
    if (e.code === 'ENOTDIR') return null;
    throw e;
  }
}
