// A checkpoint's integrity hash: SHA-256 over its own content and over the
// run files it vouches for, so that resume refuses a checkpoint or a run file
// that was edited, truncated or damaged, instead of continuing silently to
// another result. The run files are hashed as they grow: each JSON-lines
// file as a chain (each line's hash covers the hash before it), so that
// sealing a checkpoint costs the same at generation 10 as at 10^6, and
// elite.json without its `config` (a resume with a new limit rewrites that).
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { readJsonLines } from '../io/jsonl.js';
import { readJsonFile } from '../io/files.js';
import { FileFormatError } from '../../support/errors.js';

const sha256 = (text) => createHash('sha256').update(text).digest('hex');

/** The chain of an empty file. */
const CHAIN_START = sha256('skelevo-lines');

/**
 * @typedef {object} LineChain  a JSON-lines file as far as it was written
 * @property {number} lines
 * @property {number} bytes
 * @property {string} chain  the hash of its lines, each over the one before
 */

/** @returns {LineChain} */
export const emptyChain = () => ({ lines: 0, bytes: 0, chain: CHAIN_START });

/**
 * The chain with one more line.
 * @param {LineChain} c
 * @param {string} line  as appended, its newline included
 * @returns {LineChain}
 */
export const extendChain = (c, line) => ({ lines: c.lines + 1, bytes: c.bytes + Buffer.byteLength(line), chain: sha256(c.chain + line) });

/** The hash of an elite document as resume compares it: without its config, which resume may rewrite. */
export function eliteHash(doc) {
  const { config: _config, ...rest } = /** @type {any} */ (doc);
  return sha256(JSON.stringify(rest));
}

/** The hash of a checkpoint's content: everything but its integrity block. */
function contentHash(doc) {
  const { integrity: _integrity, ...rest } = doc;
  return sha256(JSON.stringify(rest));
}

/**
 * A checkpoint document with its integrity block.
 * @param {object} doc  the checkpoint without one
 * @param {{ generations: LineChain, elites: LineChain | null, elite: string | null }} files
 *   the run's files as written when it is sealed (elites: null for a run without elites.jsonl;
 *   elite: eliteHash of elite.json, null before there is one)
 */
export function sealCheckpoint(doc, { generations, elites, elite }) {
  return {
    ...doc,
    integrity: {
      algorithm: 'sha256',
      content: contentHash(doc),
      files: {
        'generations.jsonl': generations,
        ...(elites ? { 'elites.jsonl': elites } : {}),
        ...(elite ? { 'elite.json': elite } : {}),
      },
    },
  };
}

const changed = (what) => `${what}: was it edited by hand, or damaged? (resume changes nothing until the run's files agree with their checkpoint)`;

/**
 * Refuses a checkpoint whose content does not match its integrity hash.
 * @param {any} doc  as read (a version without an integrity block is not checked here)
 * @param {string} file
 */
export function verifyCheckpointContent(doc, file) {
  if (!doc.integrity) return;
  const i = doc.integrity;
  if (i.algorithm !== 'sha256' || typeof i.content !== 'string') throw new FileFormatError('expected { algorithm: "sha256", content, files }', { file, path: 'integrity' });
  if (contentHash(doc) !== i.content) throw new FileFormatError(changed('its content does not match its integrity hash'), { file, path: 'integrity.content' });
}

/**
 * A JSON-lines file cut back to the lines a checkpoint vouches for: checked
 * against its chain when the checkpoint has one, else line by line (every
 * kept line JSON, each `keep(value, index)`). A line the checkpoint does not
 * vouch for (written after it, perhaps torn) is cut off by the caller.
 * @param {string} file
 * @param {{ lines?: number, recorded?: LineChain, keep: (value: any, index: number) => boolean, name: string }} o
 *   lines: exactly this many kept (generations.jsonl); otherwise those `keep` accepts, in order
 * @returns {LineChain}  the kept lines' chain, to continue from
 */
export function verifyLines(file, { lines, recorded, keep, name }) {
  const read = readJsonLines(file);
  let kept = 0;
  while (kept < read.values.length && (lines === undefined ? keep(read.values[kept], kept) : kept < lines)) kept += 1;
  if (lines !== undefined && kept < lines) throw new FileFormatError(`holds ${kept} complete lines, the checkpoint vouches for ${lines}`, { file });
  if (lines !== undefined) read.values.slice(0, kept).forEach((v, k) => { if (!keep(v, k)) throw new FileFormatError(`line ${k + 1} is not generation ${k}'s report`, { file }); });
  let chain = emptyChain();
  for (let k = 0; k < kept; k++) chain = extendChain(chain, read.lines[k]);
  if (recorded && (recorded.lines !== chain.lines || recorded.bytes !== chain.bytes || recorded.chain !== chain.chain)) {
    throw new FileFormatError(changed(`its first ${recorded.lines} lines do not match the checkpoint's hash of ${name}`), { file });
  }
  return chain;
}

/**
 * Refuses an elite.json that is neither the one the checkpoint vouches for
 * nor one found after it (which resume finds again, and writes anew).
 * @param {string} dir
 * @param {any} doc  the checkpoint
 */
export function verifyElite(dir, doc) {
  const file = join(dir, 'elite.json');
  const recorded = doc.integrity?.files?.['elite.json'];
  if (!doc.integrity || !existsSync(file)) {
    if (recorded) throw new FileFormatError(changed('is missing, and the checkpoint vouches for it'), { file });
    return;
  }
  const elite = /** @type {any} */ (readJsonFile(file));
  if (recorded && eliteHash(elite) === recorded) return;
  if (Number.isInteger(elite?.generation) && elite.generation >= doc.state.generation) return; // found after the checkpoint
  throw new FileFormatError(changed('does not match the checkpoint\'s hash of it'), { file });
}
