// File I/O with user-facing errors: reading JSON names the file and where it
// broke; writing is atomic (temp file, fsync, rename) so that a crash or a
// kill leaves either the old file or the new one, never half of one.
import { readFileSync, writeFileSync, openSync, fsyncSync, closeSync, renameSync, rmSync, appendFileSync } from 'node:fs';
import { dirname, basename, join } from 'node:path';
import { FileFormatError } from '../errors.js';

/**
 * @param {string} file
 * @returns {unknown}
 */
export function readJsonFile(file) {
  let text;
  try {
    text = readFileSync(file, 'utf8');
  } catch (e) {
    const why = e.code === 'ENOENT' ? 'no such file' : e.code === 'EISDIR' ? 'is a directory, expected a JSON file' : e.message;
    throw new FileFormatError(why, { file });
  }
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

/** Appends one JSON line. */
export function appendJsonLine(file, value) {
  appendFileSync(file, `${JSON.stringify(value)}\n`);
}
