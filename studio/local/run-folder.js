// @ts-check
// A run kept in this browser as the run folder `skelevo evolve --out` writes
// (lib/node/runs/run.js): its marker, config.json, generations.jsonl,
// elites.jsonl, champions.jsonl, elite.json and a MAP-Elites run's
// archive.json, in the same formats to the byte, so that `skelevo replay`
// (and `replay --cell`), `render` and the studio's list read a downloaded run
// as one of their own, and, from its checkpoint.json (sealed as
// lib/node/documents/checkpoint-integrity.js seals one, with SubtleCrypto's
// SHA-256), `skelevo evolve --resume` continues it.
import { VERSION, engineIdentity, runtimeIdentity, eliteLine } from '../../lib/core-internals.js';

/** config.json's and checkpoint.json's versions, as lib/node/runs/run.js writes them (CONFIG_FILE_VERSION, CHECKPOINT_FORMAT_VERSION). */
export const CONFIG_FILE_VERSION = 3;
export const CHECKPOINT_FORMAT_VERSION = 4;

const sha256 = async (/** @type {string} */ text) => Array.from(new Uint8Array(await crypto.subtle.digest('SHA-256', new TextEncoder().encode(text))), (b) => b.toString(16).padStart(2, '0')).join('');

/** A JSON-lines file's hash chain over its lines (each with its newline), as checkpoint-integrity.js's extendChain makes it. */
/** @param {string[]} lines */
async function chainOf(lines) {
  let c = { lines: 0, bytes: 0, chain: await sha256('skelevo-lines') };
  for (const line of lines) c = { lines: c.lines + 1, bytes: c.bytes + new TextEncoder().encode(line).length, chain: await sha256(c.chain + line) };
  return c;
}

/**
 * checkpoint.json, sealed as sealCheckpoint seals it: the content hash covers the document and its list of files.
 * @param {object} doc  the checkpoint without its integrity block
 * @param {Record<string, unknown>} files
 */
async function sealed(doc, files) {
  const content = await sha256(JSON.stringify({ ...doc, integrity: { algorithm: 'sha256', files } }));
  return { ...doc, integrity: { algorithm: 'sha256', content, files } };
}

const pretty = (/** @type {unknown} */ v) => `${JSON.stringify(v, null, 2)}\n`;

/**
 * @param {{ record: any, model: any, config: any, reports: object[], elites: any[], champions?: object[], engine: any, checkpoint?: { generation: number, state: any } | null, archive?: object | null }} run
 *   checkpoint: the optimizer's state after the last generation, if the page has it; archive: a MAP-Elites run's archive.json document
 * @returns {Promise<{ name: string, text: string }[]>}
 */
export async function runFolderFiles({ record, model, config, reports, elites, champions = [], engine, checkpoint, archive }) {
  const generationLines = reports.map((v) => `${JSON.stringify(v)}\n`);
  const championLines = champions.map((v) => `${JSON.stringify(v)}\n`);
  const eliteLines = elites.map((d) => `${JSON.stringify(eliteLine(d))}\n`);
  const identity = engineIdentity(engine);
  const files = [
    { name: '.skelevo-run', text: pretty({ kind: 'skelevo-run', version: 1, skelevo: VERSION }) },
    { name: 'config.json', text: pretty({ version: CONFIG_FILE_VERSION, skelevo: VERSION, creature: model.name, config, engine: identity, runtime: runtimeIdentity() }) },
    { name: 'generations.jsonl', text: generationLines.join('') },
    { name: 'elites.jsonl', text: eliteLines.join('') },
    { name: 'champions.jsonl', text: championLines.join('') },
  ];
  const last = elites.at(-1);
  if (last) files.push({ name: 'elite.json', text: pretty(last) });
  if (archive) files.push({ name: 'archive.json', text: pretty(archive) });
  // only the state after the folder's last generation resumes to the uninterrupted run's result
  if (checkpoint?.state && checkpoint.generation === reports.length - 1) {
    const { config: _config, ...eliteRest } = last ?? {};
    const vouched = {
      'generations.jsonl': await chainOf(generationLines),
      'elites.jsonl': await chainOf(eliteLines),
      'champions.jsonl': await chainOf(championLines),
      ...(last ? { 'elite.json': await sha256(JSON.stringify(eliteRest)) } : {}),
    };
    const doc = {
      version: CHECKPOINT_FORMAT_VERSION, kind: 'skelevo-checkpoint', skelevo: VERSION, engine: identity, runtime: runtimeIdentity(),
      skeleton: model.document, config, generationsWritten: reports.length, firstGoalGeneration: record.firstGoalGeneration ?? null, state: checkpoint.state,
    };
    files.push({ name: 'checkpoint.json', text: `${JSON.stringify(await sealed(doc, vouched))}\n` });
  }
  return files;
}
