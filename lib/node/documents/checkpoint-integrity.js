// A checkpoint's integrity hash: SHA-256 over its own content and over the
// run files it vouches for, so that resume refuses a checkpoint or a run file
// that was edited, truncated or damaged, instead of continuing silently to
// another result. The run files are hashed as they grow: each JSON-lines
// file as a chain (each line's hash covers the hash before it), so that
// sealing a checkpoint costs the same at generation 10 as at 10^6, and
// elite.json without its `config` (a resume with a new limit rewrites that).
//
// Version 4 hashes the list of files with the content, so that deleting an
// entry breaks the hash; version 3 hashed the content alone, and is held to a
// complete list instead (every file a run of its generations has). A
// checkpoint of either without its integrity block is refused: only versions
// 1 and 2, written before the hash, go without one.
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { eachJsonLine } from '../io/jsonl.js';
import { readJsonFile } from '../io/files.js';
import { FileFormatError, SkelevoError } from '../../support/errors.js';
import { parseEliteDocument } from '../../run/elite.js';
import { sameEngine } from '../../simulation/engine-identity.js';

/** @param {string} text */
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

/**
 * The hash of an elite document as resume compares it: without its config, which resume may rewrite.
 * @param {unknown} doc
 */
export function eliteHash(doc) {
  const { config: _config, ...rest } = /** @type {any} */ (doc);
  return sha256(JSON.stringify(rest));
}

/**
 * The hash of a checkpoint's content: everything but the hash itself
 * (version 4: the list of files it vouches for with it); version 3's,
 * everything but its integrity block.
 * @param {{ version?: unknown, integrity?: { algorithm?: string, content?: string, files?: unknown } }} doc
 */
function contentHash(doc) {
  const { integrity, ...rest } = doc;
  if (doc.version === 3) return sha256(JSON.stringify(rest));
  const { content: _content, ...list } = integrity ?? {};
  return sha256(JSON.stringify({ ...rest, integrity: list }));
}

/**
 * A checkpoint document with its integrity block.
 * @param {object} doc  the checkpoint without one
 * @param {{ generations: LineChain, elites: LineChain | null, champions?: LineChain | null, elite: string | null }} files
 *   the run's files as written when it is sealed (elites, champions: null for a run from before that file;
 *   elite: eliteHash of elite.json, null before there is one)
 */
export function sealCheckpoint(doc, { generations, elites, champions = null, elite }) {
  const integrity = {
    algorithm: 'sha256',
    files: {
      'generations.jsonl': generations,
      ...(elites ? { 'elites.jsonl': elites } : {}),
      ...(champions ? { 'champions.jsonl': champions } : {}),
      ...(elite ? { 'elite.json': elite } : {}),
    },
  };
  return { ...doc, integrity: { algorithm: integrity.algorithm, content: contentHash({ ...doc, integrity }), files: integrity.files } };
}

/** @param {string} what */
const changed = (what) => `${what}: was it edited by hand, or damaged? (resume changes nothing until the run's files agree with their checkpoint)`;

/**
 * Refuses a checkpoint whose content does not match its integrity hash, or
 * that should have one and has none, or whose list of files leaves out one
 * its run has written.
 * @param {any} doc  as read (versions 1 and 2, written before the hash, have none)
 * @param {string | undefined} file
 */
export function verifyCheckpointContent(doc, file) {
  if (!doc.integrity) {
    if (doc.version >= 3) throw new FileFormatError(changed(`has no integrity block, which every version-${doc.version} checkpoint has`), { file, path: 'integrity' });
    return;
  }
  const i = doc.integrity;
  if (i.algorithm !== 'sha256' || typeof i.content !== 'string') throw new FileFormatError('expected { algorithm: "sha256", content, files }', { file, path: 'integrity' });
  if (contentHash(doc) !== i.content) throw new FileFormatError(changed('its content does not match its integrity hash'), { file, path: 'integrity.content' });
  // a run that has finished a generation has its lines and an elite: a list without them had an entry taken out
  const need = ['generations.jsonl', ...(doc.state.generation > 0 ? ['elite.json'] : [])];
  const left = need.find((f) => !Object.hasOwn(i.files ?? {}, f));
  if (left) throw new FileFormatError(changed(`its integrity block vouches for no ${left}, which its run has written`), { file, path: 'integrity.files' });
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
  // one line at a time: a run of 10^8 generations has more lines than one string can hold
  let chain = emptyChain();
  let stopped = false;
  eachJsonLine(file, (value, line, k) => {
    if (stopped) return; // past the lines vouched for: each still JSON, cut off by the caller
    if (lines === undefined ? !keep(value, k) : k >= lines) { stopped = true; return; }
    if (lines !== undefined && !keep(value, k)) throw new FileFormatError(`line ${k + 1} is not generation ${k}'s report`, { file });
    chain = extendChain(chain, line);
  }, { links: 'refuse' });
  if (lines !== undefined && chain.lines < lines) throw new FileFormatError(`holds ${chain.lines} complete lines, the checkpoint vouches for ${lines}`, { file });
  if (recorded && (recorded.lines !== chain.lines || recorded.bytes !== chain.bytes || recorded.chain !== chain.chain)) {
    throw new FileFormatError(changed(`its first ${recorded.lines} lines do not match the checkpoint's hash of ${name}`), { file });
  }
  return chain;
}

/** A config as the elites of one run share it: a resume may change its limits. */
/** @param {Record<string, unknown> | null | undefined} config  as read */
const runSettings = (config) => {
  const { generations: _g, evaluations: _e, ...rest } = config ?? {};
  return JSON.stringify(rest);
};

/**
 * What resume makes of elite.json: the run's own elite, parsed as an elite,
 * and either the one the checkpoint vouches for ("vouched": its hash, or,
 * before the hash, one of the checkpoint's best individuals), or one its run
 * found after the checkpoint ("after": same skeleton, settings and engine, of
 * a generation the checkpoint has not reached), which resume replaces with
 * the checkpoint's own elite and then finds again. Anything else (another
 * run's elite, an edited one, a document that is no elite) is refused.
 * @param {string} dir
 * @param {any} doc  the checkpoint
 * @param {object[]} own  the elite documents of the checkpoint's best individuals, best first
 * @returns {'vouched' | 'after' | 'none'}  none: there is no elite.json (a run before its first generation)
 */
export function verifyElite(dir, doc, own) {
  const file = join(dir, 'elite.json');
  const recorded = doc.integrity?.files?.['elite.json'];
  if (!existsSync(file)) {
    if (recorded) throw new FileFormatError(changed('is missing, and the checkpoint vouches for it'), { file });
    return 'none';
  }
  const elite = /** @type {any} */ (readJsonFile(file, { links: 'refuse' }));
  try {
    parseEliteDocument(elite, { file });
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e;
    throw new FileFormatError(changed(`is not an elite (${String(e).slice(file.length + 2)})`), { file });
  }
  if (recorded && eliteHash(elite) === recorded) return 'vouched';
  const sameRun = JSON.stringify(elite.drawnSkeleton ?? elite.skeleton) === JSON.stringify(doc.skeleton)
    && sameEngine(elite.engine, doc.engine) && runSettings(elite.config) === runSettings(doc.config);
  // before the hash: its genes (controller's and body's) those of one of the checkpoint's best
  /** @param {{ chromosome?: unknown, body?: { genes?: unknown } }} e */
  const genes = (e) => JSON.stringify([e.chromosome, e.body?.genes ?? null]);
  if (!doc.integrity && sameRun && own.some((o) => genes(o) === genes(elite))) return 'vouched';
  if (sameRun && Number.isInteger(elite.generation) && elite.generation >= doc.state.generation) return 'after';
  throw new FileFormatError(changed(recorded ? "does not match the checkpoint's hash of it, nor is it an elite its run found after the checkpoint"
    : "is neither one of the checkpoint's best individuals nor an elite its run found after the checkpoint"), { file });
}
