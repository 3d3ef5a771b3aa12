// File I/O with user-facing errors: reading JSON names the file and where it
// broke; writing is atomic (temp file, fsync, rename) so that a crash or a
// kill leaves either the old file or the new one, never half of one. Only
// regular files are read (a FIFO would block the thread until someone wrote
// to it, a device never end), and what skelevo writes never goes through a
// link planted in its place: temp files have names no one can guess and are
// created exclusively, and the files a run appends to are opened without
// following a link.
import {
  openSync, fsyncSync, closeSync, renameSync, rmSync, readSync, writeSync, fstatSync, ftruncateSync, statSync, mkdirSync, constants,
} from 'node:fs';
import { randomBytes } from 'node:crypto';
import { dirname, basename, join, resolve } from 'node:path';
import { FileFormatError, FileSystemError, SkelevoError } from '../../support/errors.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';
import { textDepthBeyond } from '../../support/json-depth.js';

const MiB = 1024 * 1024;
/** @param {number} bytes */
const sizeOf = (bytes) => (bytes % MiB === 0 ? `${bytes / MiB} MiB` : `${bytes} bytes`);
// Where a platform has no such flag (O_NOFOLLOW and O_NONBLOCK on Windows), it is 0: open as usual.
const { O_RDONLY, O_WRONLY, O_RDWR, O_CREAT, O_EXCL, O_TRUNC, O_APPEND } = constants;
const O_NOFOLLOW = constants.O_NOFOLLOW ?? 0;
const O_NONBLOCK = constants.O_NONBLOCK ?? 0;

/** What a file system error means, in the words of a one-line message. */
const REASONS = Object.freeze({
  ENOENT: 'no such file or directory', EACCES: 'permission denied', EPERM: 'not permitted', EROFS: 'a read-only file system',
  ENOSPC: 'no space left on the device', EDQUOT: 'the disk quota is used up', ELOOP: 'a loop of symbolic links',
  ENAMETOOLONG: 'the name is too long', ENOTDIR: 'a part of the path is not a directory', EISDIR: 'is a directory', EEXIST: 'already exists',
  EMFILE: 'too many open files', ENFILE: 'too many open files', EIO: 'an input/output error', EBUSY: 'busy', ETXTBSY: 'busy',
});

/**
 * An error of the file system in words (its code where it has no words here).
 * @param {any} e
 */
export function fsReason(e) {
  return /** @type {Record<string, string | undefined>} */ (REASONS)[e?.code] ?? e?.code ?? String(e?.message ?? e);
}

/**
 * What kind of thing a stat is, for a refusal: "a FIFO", "a directory".
 * @param {import('node:fs').Stats} st
 */
function kindOf(st) {
  if (st.isDirectory()) return 'a directory';
  if (st.isFIFO()) return 'a FIFO (a named pipe)';
  if (st.isCharacterDevice() || st.isBlockDevice()) return 'a device';
  if (st.isSocket()) return 'a socket';
  if (st.isSymbolicLink()) return 'a symbolic link';
  return 'not a regular file';
}

/**
 * Opens a file for reading, only if it is a regular file: opened without
 * blocking (a FIFO opens at once, and is then refused), and without
 * following a last symbolic link when `links` is "refuse".
 * @param {string} file
 * @param {{ links?: 'follow' | 'refuse' }} [options]
 * @returns {number} the descriptor
 */
function openRegular(file, { links = 'follow' } = {}) {
  let fd;
  try {
    fd = openSync(file, O_RDONLY | O_NONBLOCK | (links === 'refuse' ? O_NOFOLLOW : 0));
  } catch (e) {
    if (/** @type {NodeJS.ErrnoException} */ (e).code === 'ENOENT') throw new FileFormatError('no such file', { file });
    if (/** @type {NodeJS.ErrnoException} */ (e).code === 'ELOOP' && links === 'refuse') throw new FileFormatError('is a symbolic link: a run\'s files are read only as skelevo wrote them, never through a link', { file });
    throw new FileFormatError(`cannot be read (${fsReason(e)})`, { file });
  }
  const st = fstatSync(fd);
  if (!st.isFile()) {
    closeSync(fd);
    throw new FileFormatError(`is ${kindOf(st)}, expected a regular file`, { file });
  }
  return fd;
}

/**
 * A file's text, read up to a limit: a file far larger than any document
 * is refused once the limit is passed, not read into memory until it runs
 * out; anything but a regular file (a FIFO, /dev/zero) before a byte is read.
 * @param {string} file
 * @param {{ maxBytes?: number, links?: 'follow' | 'refuse' }} [options]  maxBytes: default the library's limit on one
 *   document; links: "refuse" for a file that skelevo wrote itself (a run's), which is never a link
 * @returns {string}
 */
export function readTextFile(file, { maxBytes = LIBRARY_LIMITS.documentBytes, links } = {}) {
  const fd = openRegular(file, { links });
  try {
    const chunks = [];
    let size = 0;
    for (;;) {
      const chunk = Buffer.allocUnsafe(Math.min(MiB, maxBytes + 1 - size));
      let n;
      try {
        n = readSync(fd, chunk, 0, chunk.length, null);
      } catch (e) {
        throw new FileFormatError(`cannot be read (${fsReason(e)})`, { file });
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
 * The bytes of a regular file from `offset`: `length` of them, fewer at its end.
 * @param {string} file
 * @param {number} offset
 * @param {number} length
 * @param {{ links?: 'follow' | 'refuse' }} [options]
 * @returns {Buffer}
 */
export function bytesAt(file, offset, length, { links } = {}) {
  const fd = openRegular(file, { links });
  try {
    const b = Buffer.alloc(length);
    let n = 0;
    for (let k; n < length && (k = readSync(fd, b, n, length - n, offset + n)) > 0;) n += k;
    return b.subarray(0, n);
  } finally {
    closeSync(fd);
  }
}

/**
 * The lines of a file, one at a time, each with its newline, read in
 * chunks: a file of any size is read in the memory of its longest line.
 * A last line without its newline comes last, as it is.
 * @param {string} file
 * @param {{ maxLineBytes: number, links?: 'follow' | 'refuse', start?: number, chunkBytes?: number }} options  a longer
 *   line is refused; start: the byte to begin at (a line's first)
 * @returns {Generator<string>}
 */
export function* fileLines(file, { maxLineBytes, links, start = 0, chunkBytes = MiB }) {
  const fd = openRegular(file, { links });
  try {
    const chunk = Buffer.allocUnsafe(chunkBytes);
    let pending = [];
    let pendingBytes = 0;
    let position = start;
    for (;;) {
      let n;
      try {
        n = readSync(fd, chunk, 0, chunk.length, position);
        position += n;
      } catch (e) {
        throw new FileFormatError(`cannot be read (${fsReason(e)})`, { file });
      }
      if (n === 0) break;
      let from = 0;
      for (let nl = chunk.indexOf(10, 0); nl >= 0 && nl < n; nl = chunk.indexOf(10, from)) {
        pending.push(Buffer.from(chunk.subarray(from, nl + 1)));
        yield Buffer.concat(pending).toString('utf8');
        pending = [];
        pendingBytes = 0;
        from = nl + 1;
      }
      if (from < n) {
        pending.push(Buffer.from(chunk.subarray(from, n)));
        pendingBytes += n - from;
        if (pendingBytes > maxLineBytes) throw new FileFormatError(`holds a line longer than ${sizeOf(maxLineBytes)} (skelevo's limit for one line it reads)`, { file });
      }
    }
    if (pending.length) yield Buffer.concat(pending).toString('utf8');
  } finally {
    closeSync(fd);
  }
}

/**
 * @param {string} file
 * @param {{ maxBytes?: number, links?: 'follow' | 'refuse' }} [options]  as readTextFile's
 * @returns {unknown}
 */
export function readJsonFile(file, { maxBytes, links } = {}) {
  return parseJson(readTextFile(file, { maxBytes, links }), { file });
}

/**
 * JSON text as readJsonFile parses it, with the same one-line error naming
 * where it breaks.
 * @param {string} text
 * @param {{ file?: string }} [where]
 * @returns {unknown}
 */
export function parseJson(text, { file } = {}) {
  // A byte-order mark is no part of JSON, but some editors write one.
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  if (text.trim() === '') throw new FileFormatError('is empty, expected JSON', { file });
  const tooDeep = textDepthBeyond(text, LIBRARY_LIMITS.jsonDepth);
  if (tooDeep >= 0) {
    const before = text.slice(0, tooDeep);
    const line = before.split('\n').length;
    throw new FileFormatError(`nests arrays and objects more than ${LIBRARY_LIMITS.jsonDepth} deep at line ${line}, column ${tooDeep - before.lastIndexOf('\n')} (skelevo's limit): skelevo writes none so deep`, { file });
  }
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
  /** @param {number} k */
  const failsInside = (k) => {
    try {
      JSON.parse(text.slice(0, k));
      return false;
    } catch (e) {
      if (/Unexpected end/.test(/** @type {SyntaxError} */ (e).message)) return false;
      const m = /position (\d+)/.exec(/** @type {SyntaxError} */ (e).message);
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

/**
 * Writes all of `data` to a descriptor (a write may take less than it is given).
 * @param {number} fd
 * @param {string | Uint8Array} data
 */
function writeAll(fd, data) {
  const bytes = typeof data === 'string' ? Buffer.from(data) : data;
  for (let at = 0; at < bytes.length;) at += writeSync(fd, bytes, at, bytes.length - at);
}

/**
 * A write that failed, as the one line that says why.
 * @param {unknown} e
 * @param {string} file
 */
const writeError = (e, file) => (e instanceof SkelevoError ? e : new FileSystemError(`cannot be written (${fsReason(e)})`, { file, cause: e }));

/**
 * Replaces `file` with `text` atomically: a temp file beside it, with a name
 * no one can guess, created exclusively (a link planted under any name is
 * never written through), fsynced, then renamed over the file (which
 * replaces a link there rather than following it).
 * @param {string} file
 * @param {string | Uint8Array} text
 */
export function writeFileAtomic(file, text) {
  const tmp = join(dirname(file), `.${basename(file)}.${randomBytes(8).toString('hex')}.tmp`);
  let fd;
  try {
    fd = openSync(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0o666);
    writeAll(fd, text);
    fsyncSync(fd);
    closeSync(fd);
    fd = undefined;
    renameSync(tmp, file);
  } catch (e) {
    if (fd !== undefined) closeSync(fd);
    rmSync(tmp, { force: true });
    throw writeError(e, file);
  }
  try {
    const dir = openSync(dirname(file), O_RDONLY);
    try { fsyncSync(dir); } finally { closeSync(dir); }
  } catch { /* some filesystems cannot fsync a directory */ }
}

/**
 * Writes a value as JSON, atomically: pretty, for a person to read, unless
 * `compact` (a run's checkpoint, read by resume alone, whose size the limits
 * bound number by number).
 * @param {string} file
 * @param {unknown} value
 * @param {{ compact?: boolean }} [options]
 */
export function writeJsonAtomic(file, value, { compact = false } = {}) {
  writeFileAtomic(file, `${compact ? JSON.stringify(value) : JSON.stringify(value, null, 2)}\n`);
}

/**
 * Opens one of a run's own files for writing, never through a link.
 * @param {string} file
 * @param {number} flags
 */
function openOwn(file, flags) {
  try {
    return openSync(file, O_WRONLY | O_NOFOLLOW | flags, 0o666);
  } catch (e) {
    if (/** @type {NodeJS.ErrnoException} */ (e).code === 'ELOOP') throw new FileSystemError('is a symbolic link: skelevo writes a run\'s files only as files of their own, never through a link', { file, cause: e });
    throw writeError(e, file);
  }
}

/**
 * Does `use` with one of a run's own files open (openOwn), and closes it; an
 * error names the file.
 * @param {string} file
 * @param {number} flags
 * @param {(fd: number) => void} use
 */
function withOwnFile(file, flags, use) {
  const fd = openOwn(file, flags);
  try {
    use(fd);
  } catch (e) {
    throw writeError(e, file);
  } finally {
    closeSync(fd);
  }
}

/**
 * Appends one JSON line.
 * @param {string} file
 * @param {unknown} value
 * @returns {string} the line, with its newline
 */
export function appendJsonLine(file, value) {
  const line = `${JSON.stringify(value)}\n`;
  withOwnFile(file, O_CREAT | O_APPEND, (fd) => writeAll(fd, line));
  return line;
}

/**
 * Makes `file` an empty file (creating it, or cutting it to nothing).
 * @param {string} file
 */
export function createEmptyFile(file) {
  closeSync(openOwn(file, O_CREAT | O_TRUNC));
}

/**
 * Cuts `file` back to its first `bytes` bytes.
 * @param {string} file
 * @param {number} bytes
 */
export function truncateFile(file, bytes) {
  withOwnFile(file, 0, (fd) => {
    const st = fstatSync(fd);
    if (!st.isFile()) throw new FileSystemError(`is ${kindOf(st)}, expected a regular file`, { file });
    if (st.size > bytes) ftruncateSync(fd, bytes);
  });
}

/**
 * Makes sure `dir` is a directory, creating it and its missing parents. Each
 * is created on its own, never with a recursive mkdir: that one loops for
 * ever where a parent exists but refuses children (/proc). A path that is a
 * file, or that cannot be created, is refused in one line naming it.
 * @param {string} dir
 * @returns {boolean} whether this call created it (not another process meanwhile)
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
  let made = false;
  for (const d of missing) {
    try {
      mkdirSync(d);
      made = d === resolve(dir);
    } catch (e) {
      // made meanwhile by another process: there, and not this one's
      if (/** @type {NodeJS.ErrnoException} */ (e).code === 'EEXIST' && statOrNull(d)?.isDirectory()) continue;
      throw new SkelevoError(`cannot be created (${fsReason(e)}${d === resolve(dir) ? '' : ` at ${d}`})`, { file: dir });
    }
  }
  return made;
}

/**
 * A path's stat, or null where there is nothing: no entry, or a parent that
 * is a file (ENOTDIR, which statSync's throwIfNoEntry does not cover). A
 * path that cannot be looked at (a loop of links, a name too long, no
 * permission) is refused in one line naming it.
 * @param {string} path
 */
export function statOrNull(path) {
  try {
    return statSync(path, { throwIfNoEntry: false }) ?? null;
  } catch (e) {
    if (/** @type {NodeJS.ErrnoException} */ (e).code === 'ENOTDIR') return null;
    throw new SkelevoError(`cannot be looked at (${fsReason(e)})`, { file: path, cause: e });
  }
}
