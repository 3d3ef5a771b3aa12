// The JSON-lines files a run appends to (generations.jsonl, elites.jsonl).
// skelevo appends one whole line at a time, so a kill can leave only one
// kind of damage: a last line cut short, with no newline yet. That one is
// set apart, to be ignored or cut off; any other line that is not JSON (a
// line in the middle, or a complete last line) was damaged or edited, and
// the file is refused, never silently cut back to before it.
import { existsSync } from 'node:fs';
import { readTextFile } from './files.js';
import { FileFormatError } from '../../support/errors.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';

/**
 * @typedef {object} JsonLines
 * @property {any[]} values   the complete lines, parsed
 * @property {string[]} lines  the complete lines as written, each with its newline
 * @property {number[]} ends  the byte offset after each complete line's newline
 * @property {boolean} torn   whether a last line without its newline follows them
 * @property {string} text    the whole file
 */

/**
 * @param {string} file
 * @param {{ check?: (value: any) => string | null, missing?: "empty" | "error" }} [options]
 *   check: why a line's value is not what the file holds, or null; missing: a file that is
 *   not there reads as empty (the default) or is an error
 * @returns {JsonLines}
 */
export function readJsonLines(file, { check, missing = 'empty' } = {}) {
  if (missing === 'empty' && !existsSync(file)) return { values: [], lines: [], ends: [], torn: false, text: '' };
  const text = readTextFile(file, { maxBytes: LIBRARY_LIMITS.linesBytes });
  const values = [];
  const lines = [];
  const ends = [];
  let offset = 0;
  let bytes = 0;
  for (;;) {
    const nl = text.indexOf('\n', offset);
    if (nl < 0) break;
    const line = text.slice(offset, nl);
    let value;
    try {
      value = JSON.parse(line);
    } catch {
      throw new FileFormatError(`line ${values.length + 1} is not valid JSON: only a last line can be cut short (by a kill as it was written), `
        + 'so this file was damaged or edited', { file });
    }
    const problem = check?.(value);
    if (problem) throw new FileFormatError(`line ${values.length + 1} ${problem}`, { file });
    values.push(value);
    lines.push(`${line}\n`);
    bytes += Buffer.byteLength(line) + 1;
    ends.push(bytes);
    offset = nl + 1;
  }
  return { values, lines, ends, torn: offset < text.length, text };
}
