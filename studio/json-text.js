// @ts-check
// JSON a user hands the page (a file opened, text pasted, what storage kept),
// bounded as the CLI bounds a file it reads (docs/limits.md): its size before
// it is read, its nesting before it is parsed. JSON.parse reads any depth, but
// the page's next steps do not: the editor's undo history stringifies what it
// holds and its load clones it, a replay posts it to a worker, and each of
// these recursed out of its stack on a file of nested brackets (a RangeError
// with no message on the page). A refusal is one line naming whose limit it is.
import { textDepthBeyond } from '../lib/support/json-depth.js';
import { whose } from '../lib/support/limits.js';

/** @typedef {import('../lib/support/limits.js').Limits} TextLimits  a profile of limits: whose it is names it in a refusal */

/**
 * A value of JSON text, or why the page will not use it: a sentence to put
 * after the name of where the text came from, and the parser's own words
 * when it is not JSON at all (for a box that says it in its own sentence).
 * @param {string} text
 * @param {TextLimits} limits
 * @returns {{ value: unknown } | { problem: string, syntax?: string }}
 */
export function parseJsonText(text, limits) {
  if (textDepthBeyond(text, limits.jsonDepth) >= 0) {
    return { problem: `nests arrays and objects more than ${limits.jsonDepth} deep (${whose(limits)}): skelevo writes none so deep` };
  }
  try {
    return { value: JSON.parse(text) };
  } catch (e) {
    const syntax = /** @type {SyntaxError} */ (e).message;
    return { problem: `not valid JSON: ${syntax}`, syntax };
  }
}

/**
 * A file's JSON value, its size refused before a byte of it is read.
 * @param {Blob} file
 * @param {TextLimits} limits
 * @returns {Promise<{ value: unknown } | { problem: string }>}
 */
export async function readJsonFile(file, limits) {
  const big = sizeProblem(file, limits);
  return big ? { problem: big } : parseJsonText(await file.text(), limits);
}

/**
 * Why a file is too large to read whole, or null: asked before a byte of it is read.
 * @param {Blob} file
 * @param {TextLimits} limits
 */
export function sizeProblem(file, limits) {
  if (file.size <= limits.documentBytes) return null;
  return `is ${file.size.toLocaleString('en-US')} bytes, more than a document may be (${limits.documentBytes / 1024 / 1024} MiB, ${whose(limits)})`;
}
