// @ts-check
// A run folder read back into the page (an uploaded zip: unzip.js), as the
// CLI reads one: config.json's settings, generations.jsonl's lines,
// elites.jsonl's elites made whole from elite.json's run-wide fields, each
// checked within the studio's limits (docs/limits.md) before any is kept, so
// that a hostile upload is refused in one line naming the file.
import { STUDIO_LIMITS, studioConfig, studioSkeleton, parseStudioElite, SkelevoError, recordedConfig } from '../../lib/core-internals.js';
import { textDepthBeyond } from '../../lib/support/json-depth.js';

/** What a run folder holds at most: its files, and what skelevo reads whole of one. */
export const FOLDER_BOUNDS = Object.freeze({
  maxEntries: 16,
  // the JSON-lines files as skelevo reads them whole, every other file as one document
  maxEntryBytes: (/** @type {string} */ name) => (name.endsWith('.jsonl') ? STUDIO_LIMITS.linesBytes : STUDIO_LIMITS.documentBytes),
  maxZipBytes: 2 * STUDIO_LIMITS.linesBytes + 16 * STUDIO_LIMITS.documentBytes,
});

/**
 * @param {(message: string) => Error} fail
 */
function parser(fail) {
  /**
   * One JSON document of `file`, bounded as a file is.
   * @param {string | undefined} text  undefined: the file is not in the folder
   * @param {string} file
   * @returns {any}  the document as read: each reader below checks its own
   */
  return (text, file, max = STUDIO_LIMITS.documentBytes) => {
    if (text === undefined) throw fail(`${file}: not in the folder`);
    if (text.length > max) throw fail(`${file}: more than ${max} bytes (the studio's limit)`);
    if (textDepthBeyond(text, STUDIO_LIMITS.jsonDepth) >= 0) throw fail(`${file}: nests arrays and objects more than ${STUDIO_LIMITS.jsonDepth} deep (the studio's limit)`);
    try { return JSON.parse(text.replace(/^\ufeff/, '')); } catch { throw fail(`${file}: not valid JSON`); }
  };
}

/**
 * @param {{ name: string, text: string }[]} files  the zip's, with or without one folder around them
 * @param {(message: string, details?: object) => Error} fail
 */
export function readRunFolder(files, fail) {
  const names = files.map((f) => f.name);
  const top = names.find((n) => n.endsWith('config.json'))?.slice(0, -'config.json'.length) ?? null;
  if (top === null || (top && !/^[^/]+\/$/.test(top))) throw fail('is not a run folder: no config.json at its top or in one folder', { status: 400 });
  const file = (/** @type {string} */ n) => files.find((f) => f.name === `${top}${n}`)?.text;
  const parse = parser((m) => fail(m, { status: 400 }));
  /** @type {<T>(f: () => T, where: string) => T} */
  const wrap = (f, where) => {
    try { return f(); } catch (e) { if (e instanceof SkelevoError) throw fail(`${where}: ${e.message}`, { status: 400, path: e.path }); throw e; }
  };
  const cfgDoc = parse(file('config.json'), 'config.json');
  if (cfgDoc === null || typeof cfgDoc !== 'object' || typeof cfgDoc.config !== 'object') throw fail('config.json: not a run\'s config.json (no "config")', { status: 400 });
  const config = wrap(() => studioConfig(recordedConfig(cfgDoc.config, 'config', cfgDoc.version)), 'config.json');
  const eliteText = file('elite.json');
  if (eliteText === undefined) throw fail('has no elite.json: nothing in it to open or replay', { status: 400 });
  const elite = parse(eliteText, 'elite.json');
  const parsed = wrap(() => parseStudioElite(elite), 'elite.json');
  const model = wrap(() => studioSkeleton(elite.drawnSkeleton ?? elite.skeleton), 'elite.json');
  const lines = (/** @type {string} */ name) => {
    const text = file(name) ?? '';
    if (text.length > STUDIO_LIMITS.linesBytes) throw fail(`${name}: more than ${STUDIO_LIMITS.linesBytes} bytes (the studio's limit)`, { status: 400 });
    const out = text.split('\n').filter((l) => l.trim()).map((l, i) => parse(l, `${name} line ${i + 1}`));
    if (out.length > config.generations) throw fail(`${name}: ${out.length} lines, more than the run's ${config.generations} generations`, { status: 400 });
    return out;
  };
  const reports = lines('generations.jsonl');
  reports.forEach((r, i) => {
    if (r === null || typeof r !== 'object' || r.generation !== i || typeof r.elite !== 'number') throw fail(`generations.jsonl line ${i + 1}: not generation ${i}'s report`, { status: 400 });
  });
  // an elite of elites.jsonl is elite.json's run-wide fields with its own (run.js's eliteLine)
  const elites = lines('elites.jsonl').map((line, i) => {
    const doc = { ...elite, ...line };
    wrap(() => parseStudioElite(doc), `elites.jsonl line ${i + 1}`);
    return doc;
  });
  if (!elites.length) elites.push(elite);
  void parsed;
  return { folder: top.replace(/\/$/, ''), model, config, reports, elites };
}
