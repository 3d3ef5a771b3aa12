// Generated documents of every kind skelevo reads, for `npm run fuzz`
// (scripts/fuzz.js, 10^5 of each) and a share of them in the tests
// (test/fuzz.test.js). Each starts from a real document (a preset, an elite,
// settings, a checkpoint of a real run, a studio run request) and is broken
// in one to four places: a value replaced by one of the numbers, strings and
// shapes that broke skelevo before (5e-324, 1e308, 2^53, "../", NUL,
// "__proto__", a megabyte of text), a field deleted, renamed or added, an
// array grown; a share is then damaged as text (cut short, a byte changed).
// Each is answered by the code that reads it for real, and an answer is
// either a value or one line of a SkelevoError: anything else is a crash.
import fc from 'fast-check';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { parseEliteDocument } from '../../lib/run/elite.js';
import { limitsFor } from '../../lib/support/limits.js';
import { parseConfigDocument } from '../../lib/node/runs/config-file.js';
import { runEvolution, parseCheckpoint } from '../../lib/node/runs/run.js';
import { parseJson, readJsonFile } from '../../lib/node/io/files.js';
import { loadPreset, listPresets } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { checkRunRequest } from '../../lib/node/studio/run-request.js';
import { SkelevoError } from '../../lib/support/errors.js';

export const KINDS = Object.freeze(['skeleton', 'elite', 'config', 'checkpoint', 'run options']);

/** The longest line an answer may be: one line a person reads, not a dump of the document. */
export const MAX_LINE = 2000;

const STUDIO = limitsFor('studio');

/** How each kind is read for real (the file name is what its messages must start with). */
export const ANSWERS = Object.freeze({
  skeleton: (doc, k) => validateSkeleton(doc, { file: 'f.json', ...(k % 2 ? { limits: STUDIO } : {}) }).name,
  elite: (doc, k) => parseEliteDocument(doc, { file: 'f.json', ...(k % 2 ? { limits: STUDIO } : {}) }).model.name,
  config: (doc) => parseConfigDocument(doc, { file: 'f.json' }),
  checkpoint: (doc) => parseCheckpoint(doc, { file: 'f.json' }).model.name,
  'run options': (doc) => checkRunRequest(doc).model.name,
});

/**
 * Real documents of each kind, to break: built once (a few tiny runs).
 * @returns {Promise<Record<string, any[]>>}
 */
export async function baseDocuments() {
  const engine = await loadEngine('box2d-wasm');
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-fuzz-bases-'));
  const skeletons = listPresets().map((n) => loadPreset(n).document);
  const worm = skeletons.find((s) => s.name === 'mudfish');
  skeletons.push(
    { ...worm, world: { terrain: { kind: 'hills', seed: 3, amplitude: 0.2 } } },
    { ...worm, world: { gravity: [0, -9.8], terrain: { kind: 'polyline', points: [[-5, 0], [3, 0], [4, 0.2], [20, 0.2]] } } },
    { ...worm, world: { terrain: { kind: 'course', difficulty: 1.5 } } },
  );
  const runs = [
    { optimizer: 'ga' }, { optimizer: 'cmaes', evaluations: 30 }, { optimizer: 'map-elites', evaluations: 30 },
    { controller: 'cpg' }, { controller: 'neural', fitness: 'natural' }, { perturbTrain: 2, task: 'jump' },
    // an evolving body: its elite carries drawnSkeleton and body genes, its checkpoint and config the mode and range
    { body: 'proportions' }, { optimizer: 'cmaes', evaluations: 30, controller: 'cpg', body: 'symmetric-proportions', bodyRange: 0.3 },
  ];
  const elites = [];
  const checkpoints = [];
  const configs = [];
  for (const [i, o] of runs.entries()) {
    const outDir = join(dir, `run-${i}`);
    const config = { seed: i + 1, generations: 2, populationSize: 4, maxSteps: 60, ...o };
    if (o.evaluations) delete config.generations;
    if (o.optimizer === 'cmaes') delete config.populationSize;
    await runEvolution({ model: loadPreset(i % 2 ? 'spider' : 'mudfish'), engine, workers: 1, outDir, config, archiveMedia: false });
    elites.push(readJsonFile(join(outDir, 'elite.json')));
    const checkpoint = /** @type {any} */ (readJsonFile(join(outDir, 'checkpoint.json')));
    // sealed, and as written before the hash (which lets a change reach the checks behind it)
    checkpoints.push(checkpoint, (({ integrity, ...rest }) => ({ ...rest, version: 2 }))(checkpoint));
    configs.push(readJsonFile(join(outDir, 'config.json')), config);
  }
  const requests = skeletons.map((skeleton, i) => ({ skeleton, options: [{}, { generations: 10, seed: 4 }, { terrain: 'stairs', terrainSeed: 7 }, { optimizer: 'cmaes' }, { controller: 'neural', task: 'climb', terrain: 'stairs' }][i % 5] }));
  requests.push({ skeleton: worm, options: { body: 'proportions', bodyRange: 0.2, optimizer: 'cmaes' } });
  return { skeleton: skeletons, elite: elites, config: configs, checkpoint: checkpoints, 'run options': requests };
}

// What broke skelevo before, and its neighbours.
const NUMBERS = [0, -0, 1, -1, 2, 0.5, 1e-9, 5e-324, -5e-324, 1e-300, 1e308, -1e308, 1.7976931348623157e308, 2 ** 31, 2 ** 32, 2 ** 53 - 1, 2 ** 53, 1e9, 1e15, -1e7, 4294967295, 4294967296, 64, 65, 1000, 1001, 12000, 12001, 100000];
const STRINGS = ['', 'x', '../../escape', 'a\u0000b', '\u202eevil', '__proto__', 'constructor', 'toString', 'hasOwnProperty', 'hills', 'polyline', 'flat',
  'report', 'natural', 'ga', 'cmaes', 'map-elites', 'cpg', 'neural', 'open-loop', 'distance', 'jump', 'box2d-wasm', 'data:text/javascript,1', 'file:///etc/passwd', 'x'.repeat(5000)];
const KEYS = ['__proto__', 'constructor', 'prototype', 'toString', 'valueOf', 'widht', 'x'.repeat(3000), '', ' ', 'a\u0000b', 'integrity', 'version'];

const value = fc.oneof(
  { weight: 4, arbitrary: fc.constantFrom(...NUMBERS) },
  { weight: 2, arbitrary: fc.double({ noNaN: true, noDefaultInfinity: true }) },
  { weight: 2, arbitrary: fc.integer() },
  { weight: 3, arbitrary: fc.constantFrom(...STRINGS) },
  { weight: 1, arbitrary: fc.string({ maxLength: 20 }) },
  { weight: 1, arbitrary: fc.constantFrom(true, false, null) },
  { weight: 2, arbitrary: fc.constantFrom([], [1], [1, 2], [0, 1e308], [[1, 2], [3, 4]], [null, null], Array.from({ length: 3000 }, (_, i) => i * 0.01)) },
  { weight: 1, arbitrary: fc.constantFrom({}, { kind: 'hills' }, { kind: 'polyline', points: [[0, 0]] }, JSON.parse('{"__proto__": {"x": 1}}')) },
  { weight: 1, arbitrary: fc.jsonValue({ maxDepth: 3 }) },
);

const mutation = fc.record({
  op: fc.constantFrom('set', 'set', 'set', 'delete', 'rename', 'add', 'grow'),
  at: fc.nat(),
  value,
  key: fc.constantFrom(...KEYS),
  times: fc.constantFrom(2, 10, 100, 1100, 2500),
});

/** A generated document: a base, and how it is broken. */
export const brokenDocument = (bases) => fc.record({
  base: fc.nat(bases.length - 1),
  mutations: fc.array(mutation, { minLength: 1, maxLength: 4 }),
  text: fc.oneof({ weight: 9, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: fc.record({ cut: fc.double({ min: 0, max: 1, noNaN: true }), byte: fc.nat(255) }) }),
});

/** Every place in a JSON value: [holder, key] pairs. */
function places(doc) {
  const out = [];
  const walk = (v) => {
    if (v === null || typeof v !== 'object') return;
    for (const k of Object.keys(v)) {
      out.push([v, Array.isArray(v) ? Number(k) : k]);
      if (out.length < 5000) walk(v[k]);
    }
  };
  walk(doc);
  return out;
}

/** An own property, even "__proto__" (plain assignment would set the prototype). */
const put = (o, k, v) => Object.defineProperty(o, k, { value: v, enumerable: true, writable: true, configurable: true });

/**
 * The document's text: the base, broken as `g` says.
 * @param {any[]} bases
 * @param {{ base: number, mutations: any[], text: null | { cut: number, byte: number } }} g
 */
export function documentText(bases, g) {
  const doc = structuredClone(bases[g.base]);
  for (const m of g.mutations) {
    const all = places(doc);
    if (!all.length) break;
    const [holder, key] = all[m.at % all.length];
    const v = structuredClone(m.value);
    if (m.op === 'set') put(holder, key, v);
    else if (m.op === 'delete') { if (Array.isArray(holder)) holder.splice(Number(key), 1); else delete holder[key]; }
    else if (m.op === 'rename' && !Array.isArray(holder)) { const old = holder[key]; delete holder[key]; put(holder, m.key, old); }
    else if (m.op === 'add' && !Array.isArray(holder[key]) && holder[key] && typeof holder[key] === 'object') put(holder[key], m.key, v);
    else if (m.op === 'grow' && Array.isArray(holder[key]) && holder[key].length) {
      const item = holder[key].at(-1);
      for (let i = 0; i < m.times; i++) holder[key].push(item && typeof item === 'object' && 'id' in item ? { ...item, id: `${item.id}-${i}` } : structuredClone(item));
    }
  }
  let text = JSON.stringify(doc);
  if (g.text) {
    const at = Math.floor(g.text.cut * text.length);
    text = g.text.byte % 2 ? text.slice(0, at) : text.slice(0, at) + String.fromCharCode(g.text.byte) + text.slice(at + 1);
  }
  return text;
}

/**
 * Answers one document's text as its kind is read: the JSON, then the
 * kind's checks. Returns the answer's shape; throws only for a crash.
 * @returns {{ accepted: boolean, line?: string }}
 */
export function answer(kind, text, k) {
  try {
    ANSWERS[kind](parseJson(text, { file: 'f.json' }), k);
    return { accepted: true };
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e;
    return { accepted: false, line: String(e) };
  }
}

/** Why an answer's line is not one a user can read, or null. */
export function lineProblem(kind, line) {
  if (line.includes('\n')) return 'more than one line';
  if (line.length > MAX_LINE) return `${line.length} characters`;
  if (/\n\s+at |Error:|TypeError|RangeError/.test(line)) return 'a stack trace or an internal error';
  if (kind !== 'run options' && !line.startsWith('f.json')) return 'does not name the file';
  return null;
}

const CHUNK = 500;
/** The generated documents `from` to `to` (excluded) of a seed: each chunk of CHUNK has a seed of its own, so that any one can be made again. */
function generated(bases, seed, from, to) {
  const out = [];
  for (let c = Math.floor(from / CHUNK); c * CHUNK < to; c++) {
    const gs = fc.sample(brokenDocument(bases), { seed: seed + c, numRuns: CHUNK });
    gs.forEach((g, j) => { const i = c * CHUNK + j; if (i >= from && i < to) out.push([i, g]); });
  }
  return out;
}

/** An empty tally of a kind's answers. */
export const emptyTally = (kind) => ({ kind, documents: 0, accepted: 0, refused: 0, crashes: [], bad: [], maxMs: 0, slowest: null, ms: [] });

/**
 * Generates and answers documents `from` to `to` of a kind, calling `each`
 * with the index before each (for a watchdog) and returning the tally.
 * @param {{ kind: string, bases: any[], from?: number, to: number, seed: number, each?: (i: number) => void }} o
 */
export function fuzzKind({ kind, bases, from = 0, to, seed, each = () => {} }) {
  const tally = emptyTally(kind);
  for (const [i, g] of generated(bases, seed, from, to)) {
    each(i);
    const text = documentText(bases, g);
    const t0 = performance.now();
    let a;
    try {
      a = answer(kind, text, i);
    } catch (e) {
      tally.crashes.push({ i, error: String(e?.stack ?? e).split('\n').slice(0, 3).join(' | '), text: text.slice(0, 300) });
      continue;
    } finally {
      const ms = performance.now() - t0;
      tally.ms.push(ms);
      if (ms > tally.maxMs) { tally.maxMs = ms; tally.slowest = { i, bytes: text.length }; }
    }
    tally.documents += 1;
    if (a.accepted) tally.accepted += 1;
    else {
      tally.refused += 1;
      const problem = lineProblem(kind, a.line);
      if (problem) tally.bad.push({ i, problem, line: a.line.slice(0, 300) });
    }
  }
  return tally;
}

/** Adds one tally into another. */
export function addTally(total, t) {
  for (const k of ['documents', 'accepted', 'refused']) total[k] += t[k];
  total.crashes.push(...t.crashes);
  total.bad.push(...t.bad);
  for (const ms of t.ms) total.ms.push(ms);
  if (t.maxMs > total.maxMs) { total.maxMs = t.maxMs; total.slowest = t.slowest; }
  return total;
}

/** The document `i` of a kind's run, as fuzzKind generated it (to report a hang). */
export function regenerate(bases, seed, i) {
  return documentText(bases, generated(bases, seed, i, i + 1)[0][1]);
}
