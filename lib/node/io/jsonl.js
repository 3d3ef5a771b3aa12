// The JSON-lines files a run appends to (generations.jsonl, elites.jsonl).
// skelevo appends one whole line at a time, so a kill can leave only one
// kind of damage: a last line cut short, with no newline yet. That one is
// set apart, to be ignored or cut off; any other line that is not JSON (a
// line in the middle, or a complete last line) was damaged or edited, and
// the file is refused, never silently cut back to before it.
//
// A run of 10^8 generations writes tens of gigabytes of lines, far past
// what one string can hold (V8's limit is about 512 MiB): the files are read
// a line at a time (eachJsonLine), and read whole (readJsonLines) only up to
// the limit on lines read whole.
import { existsSync } from 'node:fs';
import { fileLines } from './files.js';
import { textDepthBeyond } from '../../support/json-depth.js';
import { FileFormatError } from '../../support/errors.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';

/**
 * @typedef {object} JsonLines
 * @property {any[]} values   the complete lines, parsed
 * @property {string[]} lines  the complete lines as written, each with its newline
 * @property {boolean} torn   whether a last line without its newline follows them
 */

/**
 * @typedef {object} LineOptions
 * @property {(value: any) => string | null} [check]  why a line's value is not what the file holds, or null
 * @property {'follow' | 'refuse'} [links]  "refuse": a file skelevo wrote, never read through a link
 */

/**
 * Calls `each` with every complete line of a JSON-lines file, parsed, in
 * order, holding one line in memory at a time; a line that is not JSON, or
 * fails `check`, is refused with its number. `each` returning true stops
 * the reading after that line.
 * @param {string} file  a missing file has no lines
 * @param {(value: any, line: string, index: number) => boolean | void} each  line: as written, with its newline
 * @param {LineOptions & { start?: number, first?: number }} [options]  start: the byte to begin at (a line's first),
 *   and first: that line's number (0-based, for messages)
 * @returns {{ lines: number, bytes: number, torn: boolean }}  lines and bytes read (complete ones), from start
 */
export function eachJsonLine(file, each, { check, links, start = 0, first = 0 } = {}) {
  if (!existsSync(file)) return { lines: 0, bytes: 0, torn: false };
  let lines = 0;
  let bytes = 0;
  let torn = false;
  // small chunks from a given start: a reader from a cursor reads a page, not the file
  for (const line of fileLines(file, { maxLineBytes: LIBRARY_LIMITS.documentBytes, links, start, chunkBytes: start ? 64 * 1024 : undefined })) {
    if (!line.endsWith('\n')) { torn = true; break; }
    const number = first + lines + 1;
    if (textDepthBeyond(line, LIBRARY_LIMITS.jsonDepth) >= 0) {
      throw new FileFormatError(`line ${number} nests arrays and objects more than ${LIBRARY_LIMITS.jsonDepth} deep (skelevo's limit): skelevo writes none so deep`, { file });
    }
    let value;
    try {
      value = JSON.parse(line);
    } catch {
      throw new FileFormatError(`line ${number} is not valid JSON: only a last line can be cut short (by a kill as it was written), `
        + 'so this file was damaged or edited', { file });
    }
    const problem = check?.(value);
    if (problem) throw new FileFormatError(`line ${number} ${problem}`, { file });
    const stop = each(value, line, first + lines);
    lines += 1;
    bytes += Buffer.byteLength(line);
    if (stop === true) break;
  }
  return { lines, bytes, torn };
}

/**
 * Every complete line of a JSON-lines file, parsed: for a file read whole
 * (a film's elites), up to the library's limit on lines read whole.
 * @param {string} file
 * @param {LineOptions & { missing?: 'empty' | 'error' }} [options]  missing: a file that is not there reads as
 *   empty (the default) or is an error
 * @returns {JsonLines}
 */
export function readJsonLines(file, { check, links, missing = 'empty' } = {}) {
  if (missing === 'error' && !existsSync(file)) throw new FileFormatError('no such file', { file });
  /** @type {JsonLines['values']} */
  const values = [];
  /** @type {string[]} */
  const lines = [];
  let total = 0;
  const { torn } = eachJsonLine(file, (value, line) => {
    total += line.length;
    if (total > LIBRARY_LIMITS.linesBytes) {
      throw new FileFormatError(`holds more than ${LIBRARY_LIMITS.linesBytes / 1024 / 1024} MiB of lines (skelevo's limit for lines it reads whole)`, { file });
    }
    values.push(value);
    lines.push(line);
  }, { check, links });
  return { values, lines, torn };
}
