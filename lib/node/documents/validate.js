// `skelevo validate FILE`: works out what kind of file it is from what it
// holds (never from its name alone, which a user may change), and checks it
// with the same code that reads it for real; of the files skelevo only
// writes (sprite atlases, Spine files), what a reader relies on. A file of
// no kind skelevo knows is refused as such, not checked as a skeleton.
import { existsSync, openSync, readSync, closeSync } from 'node:fs';
import { dirname, basename, join } from 'node:path';
import { readJsonFile } from '../io/files.js';
import { eachJsonLine } from '../io/jsonl.js';
import { parseConfigDocument } from './config-file.js';
import { readRunElites } from './run-elites.js';
import { readGenerations } from './generations-file.js';
import { FileFormatError, ConfigError } from '../../support/errors.js';
import { refuseUnknown } from '../../support/options.js';
import { brief } from '../../support/brief.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';
import { parseEliteDocument } from '../../run/elite.js';
import { validateSkeleton } from '../../creature/skeleton.js';
import { checkDocument } from '../../support/documents.js';
import { parseCheckpoint, verifyRunFiles } from './checkpoint-file.js';
import { RUN_MARKER, runFilesOf } from './run-layout.js';
import { DEFAULT_CONFIG } from '../../run/config.js';
import { SkelevoError } from '../../support/errors.js';
import { checkArchiveShape } from '../../run/archive-document.js';
import { championsLineProblem } from '../../run/champions.js';

/** "1 joint", "3 joints". */
/** @param {number} n @param {string} noun */
const count = (n, noun) => `${n} ${noun}${n === 1 ? '' : 's'}`;

/**
 * Every kind of file validate knows, as `--kind` names them: each file
 * skelevo reads, and each it writes.
 */
export const FILE_KINDS = Object.freeze([
  'skeleton', 'elite', 'settings', 'config', 'checkpoint', 'archive', 'animation', 'spritesheet', 'spine', 'generations', 'elites', 'champions', 'run-marker',
]);

const SKELETON_FIELDS = ['head', 'bones', 'goal', 'world'];
const SETTINGS_FIELDS = new Set(Object.keys(DEFAULT_CONFIG));

/**
 * @typedef {'skeleton' | 'elite' | 'settings' | 'config' | 'checkpoint' | 'archive' | 'animation' | 'spritesheet' | 'spine' | 'generations' | 'elites' | 'champions' | 'run-marker'} FileKind
 */

/**
 * @param {string} file
 * @param {{ kind?: FileKind }} [options]  kind: check the file as this kind, whatever it holds
 * @returns {{ kind: FileKind, summary: string }}
 * @throws {import('../../support/errors.js').SkelevoError} naming the file, field and problem; a file of no kind
 *   skelevo knows, saying so
 */
export function validateFile(file, options = {}) {
  refuseUnknown(options, ['kind']);
  const { kind } = options;
  if (kind !== undefined && !FILE_KINDS.includes(kind)) throw new ConfigError(`expected one of ${FILE_KINDS.join(', ')}, found ${brief(kind)}`, { path: 'kind' });
  const lines = kind === 'generations' || kind === 'elites' || kind === 'champions' || (kind === undefined && jsonLinesKind(file));
  if (lines) return checkJsonLines(file, kind ?? /** @type {FileKind} */ (lines));
  // not JSON at all (an image, a text): not a broken file of skelevo's, which would start as JSON does
  const start = kind === undefined ? firstBytes(file) : null;
  if (start !== null && start.trim() !== '' && !/^\s*[[{"\d\-tfn]/.test(start.replace(/^\uFEFF/, ''))) {
    // the leading printable characters only: an image's bytes would garble the line
    const printable = /^[\x20-\x7e]{0,12}/.exec(start)?.[0] ?? '';
    throw new FileFormatError(`this is not a file skelevo reads or writes: they are JSON or JSON lines, and this is not JSON${printable ? ` (it starts with "${printable}")` : ''}`, { file });
  }
  // the largest file skelevo writes whole is a checkpoint (the limits table's checkpointBytes)
  const doc = /** @type {any} */ (readJsonFile(file, { maxBytes: LIBRARY_LIMITS.checkpointBytes }));
  const found = kind ?? kindOf(doc);
  if (!found) {
    const fields = doc !== null && typeof doc === 'object' && !Array.isArray(doc) ? Object.keys(doc) : null;
    if (!fields) return skeleton(doc, file); // "expected object, found …", as ever
    throw new FileFormatError(`this is not a file skelevo reads or writes: none of its kinds has the fields ${brief(fields.join(', '))} `
      + `(give --kind ${FILE_KINDS.join('|')} to check it as one)`, { file });
  }
  // one line of a JSON-lines file, alone in a file of its own: checked as plot and render --film read such a line
  if (found === 'generations') {
    for (const k of ['generation', 'best', 'mean', 'worst', 'elite']) {
      if (typeof doc?.[k] !== 'number') throw new FileFormatError(`expected a number, found ${brief(doc?.[k])}`, { file, path: k });
    }
    return { kind: 'generations', summary: `valid generation log (1 generation, ${doc.generation} to ${doc.generation})` };
  }
  if (found === 'elites' || found === 'champions') return checkJsonLines(file, found);
  return CHECKS[found](doc, file);
}

/**
 * The kind of a parsed JSON document, from the fields that only that kind has, or null.
 * @param {any} doc
 * @returns {FileKind | null}
 */
export function kindOf(doc) {
  if (doc === null || typeof doc !== 'object' || Array.isArray(doc)) return null;
  /** @param {string} k */
  const has = (k) => k in doc;
  if (doc.kind === 'skelevo-checkpoint') return 'checkpoint';
  if (doc.kind === 'skelevo-archive') return 'archive';
  if (doc.kind === 'skelevo-run') return 'run-marker';
  // export-animation's keyframes (a misspelt format too: its `format` would be an unknown field of a skeleton)
  if (has('format') && !has('head')) return 'animation';
  if (has('chromosome')) return 'elite';
  // TexturePacker's JSON hash: frames by name, and meta naming the image
  if (has('frames') && has('meta')) return 'spritesheet';
  // Spine's JSON: its skeleton block names the Spine version
  if (has('skeleton') && has('bones') && (has('animations') || typeof doc.skeleton?.spine === 'string')) return 'spine';
  // a generation's line of generations.jsonl, alone in a file
  if (has('generation') && has('best') && has('mean')) return 'generations';
  // a generation's line of champions.jsonl
  if (has('generation') && has('champions') && has('spread')) return 'champions';
  if (has('config') && !has('bones')) return 'config';
  const keys = Object.keys(doc);
  if (keys.some((k) => SKELETON_FIELDS.includes(k))) return 'skeleton';
  // a settings file: nothing but settings' names (a misspelt one among them is the settings check's to name)
  if (keys.length > 0 && keys.some((k) => SETTINGS_FIELDS.has(k))) return 'settings';
  if (keys.length === 0) return 'settings'; // {}: every setting its default
  return null;
}

/**
 * Whether a file is JSON lines, and of which kind: its first line a whole
 * JSON object on its own (a JSON document's first line of many is not), and
 * more after it or a name ending .jsonl.
 * @param {string} file
 * @returns {'generations' | 'elites' | 'champions' | null}
 */
function jsonLinesKind(file) {
  const text = firstBytes(file);
  if (text === null) return null;
  const end = text.indexOf('\n');
  if (end < 0 && !file.endsWith('.jsonl')) return null;
  let first;
  try { first = JSON.parse(end < 0 ? text : text.slice(0, end)); } catch { return null; }
  if (first === null || typeof first !== 'object' || Array.isArray(first)) return null;
  if (end >= 0 && text.slice(end).trim() === '' && !file.endsWith('.jsonl')) return null;
  if ('champions' in first && 'spread' in first) return 'champions';
  if ('chromosome' in first) return 'elites';
  if ('generation' in first && 'best' in first) return 'generations';
  return null;
}

/**
 * The first 64 KiB of a file as text, or null when it cannot be read
 * (readJsonFile then says why, in its words).
 * @param {string} file
 */
function firstBytes(file) {
  try {
    const fd = openSync(file, 'r');
    try {
      const buf = Buffer.alloc(1 << 16);
      return buf.subarray(0, readSync(fd, buf, 0, buf.length, 0)).toString('utf8');
    } finally { closeSync(fd); }
  } catch { return null; }
}

/**
 * A JSON-lines file, as plot and render --film read it.
 * @param {string} file
 * @param {FileKind} kind  generations, champions or elites
 * @returns {{ kind: FileKind, summary: string }}
 */
function checkJsonLines(file, kind) {
  if (kind === 'generations') {
    const generations = readGenerations(file);
    let lines = 0;
    eachJsonLine(file, () => { lines += 1; });
    return { kind, summary: `valid generation log (${count(lines, 'generation')}, ${generations[0].generation} to ${/** @type {{ generation: number }} */ (generations.at(-1)).generation})` };
  }
  if (kind === 'champions') {
    let lines = 0;
    let last = -1;
    let top = 0;
    eachJsonLine(file, (v) => {
      if (v.generation <= last) throw new FileFormatError(`line ${lines + 1} is generation ${v.generation}, after generation ${last}: expected the generations in increasing order`, { file });
      last = v.generation;
      top = Math.max(top, v.champions.length);
      lines += 1;
    }, { check: championsLineProblem, links: 'refuse' });
    if (!lines) throw new FileFormatError('holds no generation\'s champions', { file });
    return { kind, summary: `valid champions log (${count(lines, 'generation')} to generation ${last}, up to ${top} champions each)` };
  }
  // each line is an improved elite's own parts, read with the run's elite.json (its skeleton, config and engine)
  const dir = dirname(file);
  if (basename(file) !== 'elites.jsonl' || !existsSync(join(dir, 'elite.json'))) {
    throw new FileFormatError(`an elites.jsonl is read with the run's elite.json beside it, and ${basename(file) !== 'elites.jsonl' ? 'this file is not named elites.jsonl' : `${dir} has none`}`, { file });
  }
  const { elites, complete } = readRunElites(dir);
  if (!complete) throw new FileFormatError('holds no elites', { file });
  return { kind: 'elites', summary: `valid improved elites of "${elites[0].model.name}" (${count(elites.length, 'elite')}, each checked as an elite file is)` };
}

/** @type {Record<Exclude<FileKind, 'generations' | 'elites' | 'champions'>, (doc: any, file: string) => { kind: FileKind, summary: string }>} */
const CHECKS = {
  checkpoint(doc, file) {
    // what resume checks: the document, its hash, its state; and, in a run's directory, the run's files against it
    const cp = parseCheckpoint(doc, { file });
    const dir = dirname(file);
    const beside = basename(file) === 'checkpoint.json' && existsSync(join(dir, 'generations.jsonl'));
    if (beside) verifyRunFiles(/** @type {typeof cp & { file: string }} */ (cp), runFilesOf(dir), dir); // (parseCheckpoint was given the file)
    return {
      kind: 'checkpoint',
      summary: `valid checkpoint of "${cp.model.name}" after ${doc.state.generation} generations${beside ? ', and the run files beside it agree with it' : ''}`,
    };
  },
  animation(doc, file) {
    checkDocument('animation', doc, { file });
    const loop = doc.loop ? `, a loop of ${count(doc.loop.cycles, 'cycle')}` : '';
    return { kind: 'animation', summary: `valid animation of "${doc.creature}" (${count(doc.bones.length, 'bone')}, ${count(doc.frames, 'frame')}, ${doc.duration.toFixed(2)} s${loop})` };
  },
  archive(doc, file) {
    // a MAP-Elites run's archive: every cell's elite is checked as an elite file is
    checkArchiveShape(doc, file);
    doc.cells.forEach(/** @param {{ elite: unknown }} cell @param {number} i */ (cell, i) => {
      try {
        parseEliteDocument(cell.elite, { file });
      } catch (e) {
        if (!(e instanceof SkelevoError)) throw e;
        const Class = /** @type {typeof SkelevoError} */ (e.constructor);
        throw new Class(e.message, { file, path: e.path ? `cells[${i}].elite.${e.path}` : `cells[${i}].elite` });
      }
    });
    const creature = doc.cells[0]?.elite?.skeleton?.name;
    return { kind: 'archive', summary: `valid archive${creature ? ` of "${creature}"` : ''} (${count(doc.cells.length, 'cell')} filled, coverage ${Math.round((doc.coverage ?? 0) * 100)}%)` };
  },
  elite(doc, file) {
    const e = parseEliteDocument(doc, { file });
    return { kind: 'elite', summary: `valid elite of "${e.model.name}" (${count(e.model.joints.length, 'joint')}, fitness ${e.fitness.total})` };
  },
  config(doc, file) {
    if (!(doc !== null && typeof doc === 'object' && typeof doc.config === 'object')) throw new FileFormatError('expected a run\'s config.json: { "config": { …settings } }', { file, path: 'config' });
    parseConfigDocument(doc, { file });
    return { kind: 'config', summary: 'valid run configuration' };
  },
  settings(doc, file) {
    // evolve --config reads a bare settings object or a run's config.json alike
    const settings = parseConfigDocument(doc, { file });
    const n = Object.keys(settings).length;
    return { kind: 'settings', summary: `valid settings file (${n === 0 ? 'every setting its default' : `${count(n, 'setting')}: ${Object.keys(settings).join(', ')}`})` };
  },
  skeleton: (doc, file) => skeleton(doc, file),
  spritesheet: checkSpriteAtlas,
  spine: checkSpine,
  'run-marker'(doc, file) {
    if (doc?.kind !== 'skelevo-run') throw new FileFormatError(`expected "skelevo-run", found ${brief(doc?.kind)}`, { file, path: 'kind' });
    if (doc.version !== 1) throw new FileFormatError(`expected version 1, found ${brief(doc.version)}`, { file, path: 'version' });
    return { kind: 'run-marker', summary: `valid run marker (${RUN_MARKER}: skelevo made this directory for a run)` };
  },
};

/** @param {unknown} doc @param {string} file */
function skeleton(doc, file) {
  const m = validateSkeleton(doc, { file });
  return { kind: /** @type {FileKind} */ ('skeleton'), summary: `valid skeleton "${m.name}" (${count(m.bones.length, 'bone')}, ${count(m.joints.length, 'joint')}, goal ${m.goal.distance} m)` };
}

/** @param {unknown} v */
const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
/** @param {unknown} v */
const isCount = (v) => Number.isInteger(v) && /** @type {number} */ (v) >= 0;

/**
 * A sprite sheet's atlas as Phaser and PixiJS read it (TexturePacker's JSON
 * hash, lib/node/render/spritesheet.js): every frame's rectangle inside the
 * image's size, its duration in ms, and the animations naming frames it has.
 * @param {any} doc  as read: anything, each part checked before it is used
 * @param {string} file
 * @returns {{ kind: FileKind, summary: string }}
 */
function checkSpriteAtlas(doc, file) {
  /** @param {string | undefined} path @param {string} message @returns {never} */
  const fail = (path, message) => { throw new FileFormatError(message, { file, path }); };
  if (!isObject(doc)) fail(undefined, `expected a sprite sheet's atlas object, found ${brief(doc)}`);
  if (!isObject(doc.meta)) fail('meta', `expected an object, found ${brief(doc.meta)}`);
  if (typeof doc.meta.image !== 'string' || doc.meta.image === '') fail('meta.image', `expected the atlas image's file name, found ${brief(doc.meta.image)}`);
  const size = doc.meta.size;
  if (!isObject(size) || !isCount(size.w) || !isCount(size.h)) fail('meta.size', `expected { "w", "h" } in px, found ${brief(size)}`);
  if (!isObject(doc.frames)) fail('frames', `expected frames by name, found ${brief(doc.frames)}`);
  const names = Object.keys(doc.frames);
  if (names.length === 0) fail('frames', 'expected at least one frame');
  let ms = 0;
  for (const name of names) {
    const f = doc.frames[name];
    const at = `frames.${name}`;
    if (!isObject(f) || !isObject(f.frame)) fail(`${at}.frame`, `expected { "x", "y", "w", "h" }, found ${brief(f?.frame)}`);
    const { x, y, w, h } = f.frame;
    if (![x, y, w, h].every(isCount) || w === 0 || h === 0) fail(`${at}.frame`, `expected whole px, w and h at least 1, found ${brief(f.frame)}`);
    if (x + w > size.w || y + h > size.h) fail(`${at}.frame`, `expected a rectangle inside the ${size.w}×${size.h} px image, found ${brief(f.frame)}`);
    if (f.duration !== undefined && !(typeof f.duration === 'number' && f.duration > 0)) fail(`${at}.duration`, `expected ms > 0, found ${brief(f.duration)}`);
    ms += f.duration ?? 0;
  }
  const animations = doc.animations ?? {};
  if (!isObject(animations)) fail('animations', `expected lists of frame names by animation, found ${brief(animations)}`);
  for (const [a, list] of Object.entries(animations)) {
    if (!Array.isArray(list)) fail(`animations.${a}`, `expected a list of frame names, found ${brief(list)}`);
    list.forEach(/** @param {any} n  as read @param {number} i */ (n, i) => { if (!(n in doc.frames)) fail(`animations.${a}[${i}]`, `expected a frame's name, found ${brief(n)}, which frames does not have`); });
  }
  const frame = doc.frames[names[0]].frame;
  return {
    kind: 'spritesheet',
    summary: `valid sprite sheet atlas (${count(names.length, 'frame')} of ${frame.w}×${frame.h} px in ${doc.meta.image}, ${size.w}×${size.h} px`
      + `${ms > 0 ? `, ${(ms / 1000).toFixed(2)} s` : ''}${doc.meta.loop ? ', a gait loop' : ''})`,
  };
}

/**
 * A Spine JSON file as spine-core's SkeletonJson reads it
 * (lib/animation/keyframes.js spineAnimation): bones named once each, each
 * after its parent; slots on bones it has; animations whose timelines name
 * bones it has, their keys in time order.
 * @param {any} doc  as read: anything, each part checked before it is used
 * @param {string} file
 * @returns {{ kind: FileKind, summary: string }}
 */
function checkSpine(doc, file) {
  /** @param {string} path @param {string} message @returns {never} */
  const fail = (path, message) => { throw new FileFormatError(message, { file, path }); };
  if (!isObject(doc) || !isObject(doc.skeleton)) fail('skeleton', `expected Spine's skeleton block, found ${brief(doc?.skeleton)}`);
  if (!Array.isArray(doc.bones) || doc.bones.length === 0) fail('bones', `expected a list of bones, found ${brief(doc.bones)}`);
  const seen = new Set();
  doc.bones.forEach(/** @param {any} b  as read @param {number} i */ (b, i) => {
    if (!isObject(b) || typeof b.name !== 'string') fail(`bones[${i}].name`, `expected a bone's name, found ${brief(b?.name)}`);
    if (seen.has(b.name)) fail(`bones[${i}].name`, `expected each bone once, found "${b.name}" again`);
    if (b.parent !== undefined && !seen.has(b.parent)) fail(`bones[${i}].parent`, `expected a bone listed before it, found ${brief(b.parent)}`);
    seen.add(b.name);
  });
  (doc.slots ?? []).forEach(/** @param {any} s  as read @param {number} i */ (s, i) => { if (!seen.has(s?.bone)) fail(`slots[${i}].bone`, `expected a bone's name, found ${brief(s?.bone)}`); });
  if (!isObject(doc.animations)) fail('animations', `expected animations by name, found ${brief(doc.animations)}`);
  const lengths = [];
  for (const [name, a] of Object.entries(doc.animations)) {
    let end = 0;
    for (const [bone, timelines] of Object.entries(a?.bones ?? {})) {
      if (!seen.has(bone)) fail(`animations.${name}.bones.${bone}`, 'expected a bone\'s name, found one the file has no bone of');
      for (const [t, keys] of Object.entries(timelines ?? {})) {
        if (!Array.isArray(keys)) fail(`animations.${name}.bones.${bone}.${t}`, `expected a list of keys, found ${brief(keys)}`);
        let last = -Infinity;
        keys.forEach(/** @param {any} k  as read @param {number} i */ (k, i) => {
          const time = k?.time ?? 0;
          if (!(typeof time === 'number' && time >= last)) fail(`animations.${name}.bones.${bone}.${t}[${i}].time`, `expected seconds, not before the key before, found ${brief(k?.time)}`);
          last = time;
        });
        end = Math.max(end, last);
      }
    }
    lengths.push(`"${name}" of ${end.toFixed(2)} s`);
  }
  return { kind: 'spine', summary: `valid Spine file (Spine ${doc.skeleton.spine ?? '?'}; ${count(doc.bones.length, 'bone')}; ${count(lengths.length, 'animation')}: ${lengths.join(', ')})` };
}
