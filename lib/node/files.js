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
  try {
    return JSON.parse(text);
  } catch (e) {
    // V8 says "... at position N"; turn that into a line and column.
    const m = /position (\d+)/.exec(e.message);
    let where = '';
    if (m) {
      const before = text.slice(0, Number(m[1]));
      const line = before.split('\n').length;
      where = ` at line ${line}, column ${Number(m[1]) - before.lastIndexOf('\n')}`;
    }
    throw new FileFormatError(`not valid JSON${where}: ${e.message.replace(/ in JSON at position \d+.*$/, '')}`, { file });
  }
}

function fsyncPath(path, flags) {
  const fd = openSync(path, flags);
  try { fsyncSync(fd); } finally { closeSync(fd); }
}

/**
 * Replaces `file` with `text` atomically.
 * @param {string} file
 * @param {string} text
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
