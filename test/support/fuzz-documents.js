// Generated documents of every kind skelevo reads, for `npm run fuzz`
// (scripts/fuzz.js) and a share of them in the tests (test/fuzz.test.js).
// Each starts from a real document (a preset, an elite, settings, a
// checkpoint of a real run, a studio run request, a run directory's
// elite.json) and is broken in one to four places: a value replaced by one of
// the numbers, strings and shapes that broke skelevo before (5e-324, 1e308,
// 2^53, "../", NUL, "__proto__", a megabyte of text, arrays and objects
// nested a hundred thousand deep), a field deleted, renamed or added, an array
// grown; and by the attacks that broke it: a ground of walls stacked at one
// x, or of segments crossing back over themselves, generated terrains of the
// extreme sizes, fitness profiles of huge weights and names, elites forged
// (a fitness of 99,999,999, the engine deleted) or another run's, and
// checkpoints edited and resealed as an attacker would. A share is then
// damaged as text (cut short, a byte changed). Each is answered by the code
// that reads it for real, and what it accepts is run on the engine for a few
// steps (an elite replayed in full, when it is short): an answer is a value,
// or one line of a SkelevoError; anything else is a crash, and a WebAssembly
// trap is counted apart.
import fc from 'fast-check';
import { mkdtempSync, cpSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { parseEliteDocument } from '../../lib/run/elite.js';
import { limitsFor, LIBRARY_LIMITS } from '../../lib/support/limits.js';
import { parseConfigDocument } from '../../lib/node/documents/config-file.js';
import { runEvolution, parseCheckpoint } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { parseJson, readJsonFile } from '../../lib/node/io/files.js';
import { loadPreset, listPresets } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { checkRunRequest } from '../../lib/run/run-request.js';
import { readCheckpoint, verifyRunFiles } from '../../lib/node/documents/checkpoint-file.js';
import { runFilesOf } from '../../lib/node/runs/run-files.js';
import { sealCheckpoint } from '../../lib/node/documents/checkpoint-integrity.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { replayElite, assertReplayMatches } from '../../lib/run/replay.js';
import { simulationOptions } from '../../lib/run/config.js';
import { randomGenes } from '../../lib/genome/chromosome.js';
import { chromosomeGenes } from '../../lib/run/genes.js';
import { createRandom } from '../../lib/support/random.js';
import { isEngineTrap } from '../../lib/run/evaluator.js';
import { SkelevoError, FileFormatError } from '../../lib/support/errors.js';

export const KINDS = Object.freeze(['skeleton', 'elite', 'config', 'checkpoint', 'run options', 'run files']);

/** The longest line an answer may be: one line a person reads, not a dump of the document. */
export const MAX_LINE = 2000;

const STUDIO = limitsFor('studio');

/** Steps of one accepted document's simulation: the first step is where a world's pairs are built. */
const STEPS = 2;
/** An accepted elite is replayed in full when its simulation is at most this long (a fuzz run is many). */
const REPLAY_STEPS = 20_000;

/** A few steps of a creature with random genes, on the engine: what an accepted document asks of the physics. */
function tryOnEngine(engine, model, config, k) {
  const sim = simulationOptions(config);
  const genes = randomGenes(chromosomeGenes(model, sim), createRandom(k));
  simulate(engine, model, genes, { ...sim, maxSteps: STEPS, perturbTrain: undefined });
}

/**
 * How each kind is read for real (the file name is what its messages must
 * start with), and then run: `context` holds the engine and, for run files,
 * the run directories a document is put into.
 */
export const ANSWERS = Object.freeze({
  skeleton: (doc, k, { engine }) => {
    const model = validateSkeleton(doc, { file: 'f.json', ...(k % 2 ? { limits: STUDIO } : {}) });
    simulate(engine, model, randomGenes(chromosomeGenes(model, {}), createRandom(k)), { maxSteps: STEPS });
    return model.name;
  },
  elite: (doc, k, { engine }) => {
    const e = parseEliteDocument(doc, { file: 'f.json', ...(k % 2 ? { limits: STUDIO } : {}) });
    const c = e.config;
    // replayed as `skelevo replay` replays it (a check on the engine it names, or on the default)
    if (c.maxSteps * Math.max(1, c.perturbTrain ?? 0) * (c.terrainSamples ?? 1) <= REPLAY_STEPS) assertReplayMatches(replayElite(e, engine));
    return e.model.name;
  },
  config: (doc) => parseConfigDocument(doc, { file: 'f.json' }),
  checkpoint: (doc) => parseCheckpoint(doc, { file: 'f.json' }).model.name,
  'run options': (doc, k, { engine }) => {
    const { model, config } = checkRunRequest(doc);
    tryOnEngine(engine, model, config, k);
    return model.name;
  },
  // an elite.json put into a copy of a real run's directory, checked as resume checks it
  'run files': (doc, k, { runDirs, checkpoints, base }) => {
    const dir = runDirs[base];
    writeFileSync(join(dir, 'elite.json'), JSON.stringify(doc));
    // the run's checkpoint is the same for each of its documents: read once
    checkpoints[base] ??= readCheckpoint(dir);
    return verifyRunFiles(checkpoints[base], runFilesOf(dir), dir).elite;
  },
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
  const runDirs = [];
  for (const [i, o] of runs.entries()) {
    const outDir = join(dir, `run-${i}`);
    const config = { seed: i + 1, generations: 2, populationSize: 4, maxSteps: 60, ...o };
    if (o.evaluations) delete config.generations;
    if (o.optimizer === 'cmaes') delete config.populationSize;
    await runEvolution({ run: await prepareRun({ model: loadPreset(i % 2 ? 'spider' : 'mudfish'), engine, outDir, config }), workers: 1, archiveMedia: false });
    elites.push(readJsonFile(join(outDir, 'elite.json')));
    runDirs.push(outDir);
    const checkpoint = /** @type {any} */ (readJsonFile(join(outDir, 'checkpoint.json')));
    // sealed, and as written before the hash (which lets a change reach the checks behind it)
    checkpoints.push(checkpoint, (({ integrity, ...rest }) => ({ ...rest, version: 2 }))(checkpoint));
    configs.push(readJsonFile(join(outDir, 'config.json')), config);
  }
  const requests = skeletons.map((skeleton, i) => ({ skeleton, options: [{}, { generations: 10, seed: 4 }, { terrain: 'stairs', terrainSeed: 7 }, { optimizer: 'cmaes' }, { controller: 'neural', task: 'climb', terrain: 'stairs' }][i % 5] }));
  requests.push({ skeleton: worm, options: { body: 'proportions', bodyRange: 0.2, optimizer: 'cmaes' } });
  return { skeleton: skeletons, elite: elites, config: configs, checkpoint: checkpoints, 'run options': requests, 'run files': elites, runDirs, engine };
}

/**
 * What answering a kind needs besides the document: the engine, and for run
 * files a copy of each base run's directory of this thread's own.
 * @param {Awaited<ReturnType<typeof baseDocuments>>} bases
 */
export function answerContext(bases) {
  const root = mkdtempSync(join(tmpdir(), 'skelevo-fuzz-runs-'));
  const runDirs = bases.runDirs.map((d, i) => {
    const to = join(root, `run-${i}`);
    cpSync(d, to, { recursive: true });
    return to;
  });
  return { engine: bases.engine, runDirs, checkpoints: [] };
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
  op: fc.constantFrom('set', 'set', 'set', 'delete', 'rename', 'add', 'grow', 'deep'),
  at: fc.nat(),
  value,
  key: fc.constantFrom(...KEYS),
  times: fc.constantFrom(2, 10, 100, 1100, 2500),
  depth: fc.constantFrom(65, 1000, 100_000),
});

/** Grounds that broke skelevo, or came near: walls stacked at one x, points crossing back, the extreme generated sizes. */
const terrainAttack = fc.oneof(
  fc.record({ kind: fc.constant('walls'), n: fc.constantFrom(3, 50, 51, 999, 1001, 5000, 19_999), x: fc.constantFrom(5, 0, -999, 999.999), h: fc.constantFrom(0.01, 1000) }),
  fc.record({ kind: fc.constant('comb'), n: fc.constantFrom(100, 5000, 20_000), dx: fc.constantFrom(0.005, 0.0051, 0.02, 1e-9), h: fc.constantFrom(0.001, 10, 1000) }),
  fc.record({ kind: fc.constant('back'), n: fc.constantFrom(3, 100, 5000) }),
  fc.record({
    kind: fc.constantFrom('hills', 'stairs', 'gaps', 'stumps', 'course'),
    size: fc.constantFrom(0.001, 0.0011, 0.01, 1, 100), other: fc.constantFrom(0.001, 100), start: fc.constantFrom(undefined, -1000, 1000, 0),
    seed: fc.constantFrom(undefined, 0, 4294967295), goal: fc.constantFrom(undefined, 1000, 0.01),
  }),
);

/** Fitness profiles of one's own that broke skelevo: weights that sum past the doubles, names of megabytes. */
const weightAttack = fc.record({
  weight: fc.constantFrom(1e12, 1e12 + 1, 1e308, 1.7976931348623157e308, -1, 5e-324),
  name: fc.constantFrom('mine', 'x'.repeat(201), 'x'.repeat(5_000_000), '__proto__', ''),
  where: fc.constantFrom('profile', 'weights'),
});

/** Elites that claim what they did not do, or are another run's. */
const eliteAttack = fc.record({
  forge: fc.constantFrom('fitness', 'steps', 'goal', 'generation', 'none'),
  engine: fc.constantFrom('delete', 'version', 'proto', 'keep'),
  foreign: fc.constantFrom('chromosome', 'skeleton', 'none', 'none'),
  other: fc.nat(),
});

/** A generated document: a base, how it is broken, and which attacks it carries. */
export const brokenDocument = (bases) => fc.record({
  base: fc.nat(bases.length - 1),
  mutations: fc.array(mutation, { minLength: 1, maxLength: 4 }),
  terrain: fc.oneof({ weight: 5, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: terrainAttack }),
  weights: fc.oneof({ weight: 8, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: weightAttack }),
  elite: fc.oneof({ weight: 2, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: eliteAttack }),
  // an edited checkpoint, resealed as anyone who can write a run directory can
  reseal: fc.oneof({ weight: 3, arbitrary: fc.constant(false) }, { weight: 1, arbitrary: fc.constant(true) }),
  text: fc.oneof({ weight: 9, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: fc.record({ cut: fc.double({ min: 0, max: 1, noNaN: true }), byte: fc.nat(255) }) }),
});

/** The points of a polyline attack. */
function attackPoints(t) {
  if (t.kind === 'walls') return Array.from({ length: t.n }, (_, i) => [t.x, i % 2 ? t.h : 0]);
  if (t.kind === 'comb') return Array.from({ length: t.n }, (_, i) => [-10 + i * t.dx, i % 2 ? -t.h : -0.5]);
  return Array.from({ length: t.n }, (_, i) => [i % 2 ? 3 : 4, -1 - i * 0.01]); // back and forth in x
}

/** The skeleton document inside a document of each kind, and its run settings. */
const skeletonOf = (doc) => (doc?.bones ? doc : doc?.skeleton);
const settingsOf = (doc) => (doc?.options ?? doc?.config ?? doc);

/** Lays the attacks `g` carries onto a document (in place). */
function attack(doc, g, bases) {
  const sk = skeletonOf(doc);
  if (g.terrain && sk && typeof sk === 'object') {
    const t = g.terrain;
    sk.world = { ...(sk.world ?? {}) };
    if (['walls', 'comb', 'back'].includes(t.kind)) sk.world.terrain = { kind: 'polyline', points: attackPoints(t) };
    else {
      const sizes = { hills: ['amplitude', 'wavelength'], stairs: ['stepHeight', 'stepDepth'], gaps: ['width', 'depth'], stumps: ['height', 'width'], course: ['difficulty'] }[t.kind];
      sk.world.terrain = { kind: t.kind, [sizes[0]]: t.size, ...(sizes[1] ? { [sizes[1]]: t.other } : {}), ...(t.start !== undefined ? { start: t.start } : {}), ...(t.seed !== undefined ? { seed: t.seed } : {}) };
      if (t.goal !== undefined && sk.goal) sk.goal = { ...sk.goal, distance: t.goal };
    }
  }
  const settings = settingsOf(doc);
  if (g.weights && settings && typeof settings === 'object' && !Array.isArray(settings)) {
    const w = g.weights;
    if (w.where === 'profile') settings.fitness = { name: w.name, terms: { progress: w.weight, goal: 1 } };
    else settings.fitnessWeights = { ...(settings.fitnessWeights ?? {}), goal: w.weight };
  }
  if (g.elite && doc && typeof doc === 'object' && 'chromosome' in doc) {
    const a = g.elite;
    if (a.forge === 'fitness' && doc.fitness) doc.fitness = { ...doc.fitness, total: 99_999_999 };
    if (a.forge === 'steps') doc.steps = (doc.steps ?? 0) + 1000;
    if (a.forge === 'goal') doc.goalReached = !doc.goalReached;
    if (a.forge === 'generation') doc.generation = 1005;
    if (a.engine === 'delete') delete doc.engine;
    if (a.engine === 'version' && doc.engine) doc.engine = { ...doc.engine, version: '0.0.1' };
    if (a.engine === 'proto' && doc.engine) doc.engine = { ...doc.engine, name: 'constructor' };
    const other = bases[a.other % bases.length];
    if (a.foreign === 'chromosome' && other?.chromosome) doc.chromosome = structuredClone(other.chromosome);
    if (a.foreign === 'skeleton' && other?.skeleton) doc.skeleton = structuredClone(other.skeleton);
  }
  if (g.reseal && doc?.kind === 'skelevo-checkpoint' && doc.integrity?.files) {
    const { integrity, ...rest } = doc;
    const f = integrity.files;
    const sealed = sealCheckpoint({ ...rest, version: 4 }, { generations: f['generations.jsonl'], elites: f['elites.jsonl'] ?? null, elite: f['elite.json'] ?? null });
    for (const k of Object.keys(doc)) delete doc[k];
    Object.assign(doc, sealed);
  }
}

/** A string that stands for a value nested `n` deep, written into the text after JSON.stringify (which could not write it). */
const DEEP = '\u0000skelevo-deep:';
const deepText = (text) => text.replace(/"\\u0000skelevo-deep:(\d+)"/g, (_, n) => `${'['.repeat(Number(n))}${']'.repeat(Number(n))}`);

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
  attack(doc, g, bases);
  for (const m of g.mutations) {
    const all = places(doc);
    if (!all.length) break;
    const [holder, key] = all[m.at % all.length];
    const v = structuredClone(m.value);
    if (m.op === 'set') put(holder, key, v);
    else if (m.op === 'delete') { if (Array.isArray(holder)) holder.splice(Number(key), 1); else delete holder[key]; }
    else if (m.op === 'rename' && !Array.isArray(holder)) { const old = holder[key]; delete holder[key]; put(holder, m.key, old); }
    else if (m.op === 'add' && !Array.isArray(holder[key]) && holder[key] && typeof holder[key] === 'object') put(holder[key], m.key, v);
    else if (m.op === 'deep') put(holder, key, `${DEEP}${m.depth}`);
    else if (m.op === 'grow' && Array.isArray(holder[key]) && holder[key].length) {
      const item = holder[key].at(-1);
      for (let i = 0; i < m.times; i++) holder[key].push(item && typeof item === 'object' && 'id' in item ? { ...item, id: `${item.id}-${i}` } : structuredClone(item));
    }
  }
  let text = deepText(JSON.stringify(doc));
  if (g.text) {
    const at = Math.floor(g.text.cut * text.length);
    text = g.text.byte % 2 ? text.slice(0, at) : text.slice(0, at) + String.fromCharCode(g.text.byte) + text.slice(at + 1);
  }
  return text;
}

/**
 * Answers one document's text as its kind is read: the JSON, then the
 * kind's checks, then the engine. Returns the answer's shape; throws only for
 * a crash (a trap among them: isEngineTrap tells it apart).
 * @returns {{ accepted: boolean, line?: string }}
 */
export function answer(kind, text, k, context) {
  try {
    // what a reader of the kind reads at most (files.js, the studio's body limit) before it parses
    const most = kind === 'run options' ? STUDIO.documentBytes : kind === 'checkpoint' ? LIBRARY_LIMITS.checkpointBytes : LIBRARY_LIMITS.documentBytes;
    if (Buffer.byteLength(text) > most) throw new FileFormatError(`is larger than ${most / 1024 / 1024} MiB (skelevo's limit for one file it reads)`, { file: 'f.json' });
    ANSWERS[kind](parseJson(text, { file: 'f.json' }), k, context);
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
  if (kind !== 'run options' && kind !== 'run files' && !line.startsWith('f.json')) return 'does not name the file';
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
export const emptyTally = (kind) => ({ kind, documents: 0, accepted: 0, refused: 0, crashes: [], traps: [], bad: [], maxMs: 0, slowest: null, ms: [] });

/**
 * Generates and answers documents `from` to `to` of a kind, calling `each`
 * with the index before each (for a watchdog) and returning the tally.
 * @param {{ kind: string, bases: any[], from?: number, to: number, seed: number, each?: (i: number) => void }} o
 */
export function fuzzKind({ kind, bases, context, from = 0, to, seed, each = () => {} }) {
  const tally = emptyTally(kind);
  for (const [i, g] of generated(bases, seed, from, to)) {
    each(i);
    const text = documentText(bases, g);
    const t0 = performance.now();
    let a;
    try {
      a = answer(kind, text, i, { ...context, base: g.base });
    } catch (e) {
      const what = { i, error: String(e?.stack ?? e).split('\n').slice(0, 3).join(' | '), text: text.slice(0, 300) };
      if (isEngineTrap(e)) {
        // the engine may be corrupt: this thread answers nothing more (scripts/fuzz.js starts another)
        tally.traps.push(what);
        tally.stoppedAt = i;
        return tally;
      }
      tally.crashes.push(what);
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
  total.traps.push(...t.traps);
  total.bad.push(...t.bad);
  for (const ms of t.ms) total.ms.push(ms);
  if (t.maxMs > total.maxMs) { total.maxMs = t.maxMs; total.slowest = t.slowest; }
  return total;
}

/** The document `i` of a kind's run, as fuzzKind generated it (to report a hang). */
export function regenerate(bases, seed, i) {
  return documentText(bases, generated(bases, seed, i, i + 1)[0][1]);
}
