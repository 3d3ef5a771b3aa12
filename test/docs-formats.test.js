// Every file format the docs show as an example (a ```json block after
// `<!-- format: NAME -->`, docs/contributing.md) against the file skelevo
// writes: tiny real runs of each optimizer (and a walk with an evolving
// body) into a temporary directory, then
// export-animation and a sprite sheet from the CLI. A field the docs show and
// the file lacks, one the file has and the docs do not show, another type or
// another version fails the test, naming the page, its line and the field.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runEvolution, prepareRun, loadPreset, validateSkeleton, readConfigFile } from '../lib/index.js';
import { departures, formatExamples, readFormatExamples } from './support/documented-formats.js';
import { itWith } from './support/requirements.js';
import { runSkelevo } from './support/cli.js';

const ROOT_URL = new URL('../', import.meta.url);
const ROOT = fileURLToPath(ROOT_URL);
// the elite animation.md shows: its loop before the goal is the docs' 1.30 s stroke
const LOOPING_ELITE = join(ROOT, 'test', 'fixtures', 'elites', 'mudfish-natural.json');
const DOCS = ['README.md', ...readdirSync(join(ROOT, 'docs')).filter((f) => f.endsWith('.md')).sort().map((f) => `docs/${f}`)];
const EXAMPLES = DOCS.flatMap((file) => readFormatExamples(ROOT_URL, file));

const json = (file) => JSON.parse(readFileSync(file, 'utf8'));
const lines = (file) => readFileSync(file, 'utf8').trim().split('\n').map((l) => JSON.parse(l));

let dir;
/** @type {Record<string, string>} one run directory per kind of run */
const runs = {};
beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'skelevo-doc-formats-'));
  // each optimizer, and a walk with an evolving body: the fields only some runs write
  const settings = { ga: {}, cmaes: { optimizer: 'cmaes' }, 'map-elites': { optimizer: 'map-elites' },
    'walking-body': { fitness: 'locomotion', controller: 'cpg', body: 'proportions' } };
  for (const [name, config] of Object.entries(settings)) {
    runs[name] = join(dir, name);
    await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine: 'box2d-wasm', outDir: runs[name], config: { seed: 1, generations: 2, populationSize: 6, ...config } }), workers: 1 });
  }
}, 120_000);
afterAll(() => { if (dir) rmSync(dir, { recursive: true, force: true }); });

// in this process: what is checked is the files the command writes, not the process
const cli = async (...args) => {
  const r = await runSkelevo(args);
  if (r.status !== 0) throw new Error(`skelevo ${args.join(' ')} exited ${r.status}: ${r.stderr}`);
};

/**
 * What each documented format is checked against: every real document of that
 * kind the runs above wrote (a JSON-lines file gives one per line).
 * @type {Record<string, { canvas?: boolean, real: () => unknown[] | Promise<unknown[]> }>}
 */
const FORMATS = {
  'elite.json': { real: () => Object.values(runs).map((d) => json(join(d, 'elite.json'))) },
  'config.json': { real: () => Object.values(runs).map((d) => json(join(d, 'config.json'))) },
  'checkpoint.json': { real: () => Object.values(runs).map((d) => json(join(d, 'checkpoint.json'))) },
  'generations.jsonl': { real: () => Object.values(runs).flatMap((d) => lines(join(d, 'generations.jsonl'))) },
  'elites.jsonl': { real: () => Object.values(runs).flatMap((d) => lines(join(d, 'elites.jsonl'))) },
  'champions.jsonl': { real: () => Object.values(runs).flatMap((d) => lines(join(d, 'champions.jsonl'))) },
  '.skelevo-run': { real: () => Object.values(runs).map((d) => json(join(d, '.skelevo-run'))) },
  'archive.json': { real: () => [json(join(runs['map-elites'], 'archive.json'))] },
  'animation.json': { real: async () => [json(join(await exported(), 'animation.json'))] },
  'animation.spine.json': { real: async () => [json(join(await exported(), 'animation.spine.json'))] },
  'spritesheet.json': { canvas: true, real: async () => {
    const out = join(dir, 'sheet');
    await cli('render', LOOPING_ELITE, '--loop', '--loop-cut', 'before-goal', '--format', 'spritesheet', '--out', out);
    return [json(join(out, 'spritesheet.json'))];
  } },
};

/**
 * Documents a user writes, each checked by the reader skelevo uses for it.
 * @type {Record<string, (example: unknown, where: string) => void>}
 */
const INPUTS = {
  'skeleton': (example, where) => { validateSkeleton(example, { file: where }); },
  'settings': (example, where) => {
    const file = join(dir, `settings-${where.replace(/\W/g, '-')}.json`);
    writeFileSync(file, JSON.stringify(example));
    readConfigFile(file);
  },
};

let exporting;
/** export-animation of the looping elite, once: its directory */
function exported() {
  exporting ??= (async () => {
    const out = join(dir, 'animation');
    await cli('export-animation', LOOPING_ELITE, '--loop', '--loop-cut', 'before-goal', '--out', out);
    return out;
  })();
  return exporting;
}

describe('the format matcher (test/support/documented-formats.js)', () => {
  it('finds marked examples and refuses a marker without JSON after it', () => {
    const text = ['# t', '<!-- format: elite.json -->', '```json', '{ "version": 4 }', '```', '```json', '{ "unmarked": 1 }', '```',
      '````md', '<!-- format: shown.json -->', '```json', '{}', '```', '````'].join('\n');
    expect(formatExamples(text, 'x.md')).toEqual([{ name: 'elite.json', file: 'x.md', line: 3, example: { version: 4 } }]);
    expect(() => formatExamples('<!-- format: a.json -->\n```js\n1\n```', 'x.md')).toThrow('x.md:1:');
    expect(() => formatExamples('<!-- format: a.json -->\n```json\n{ "a": … }\n```', 'x.md')).toThrow('x.md:2: the a.json example is not JSON');
  });

  it('names a missing field, an undocumented one, another type and another version', () => {
    expect(departures({ version: 3, a: 1, b: { c: 's' } }, { version: 3, a: 2, b: { c: 't' } })).toEqual([]);
    expect(departures({ version: 2, a: 1 }, { version: 3, a: 1 })).toEqual(['version: the docs show 2, the file has 3']);
    expect(departures({ a: 1, controller: {} }, { a: 1 })).toEqual(['controller: the docs show it, the file has no such field']);
    expect(departures({ a: 1 }, { a: 1, gait: {} })).toEqual(['gait: the file has it, the docs do not show it']);
    expect(departures({ a: { b: 1 } }, { a: { b: 'x' } })).toEqual(['a.b: the docs show a number, the file has a string']);
    expect(departures({ a: 1, '…': '…' }, { a: 1, gait: {} })).toEqual([]);
    expect(departures({ 'failed?': [{ index: 0 }] }, {})).toEqual([]);
    expect(departures({ 'failed?': [{ index: 0 }] }, { failed: [{ index: 'x' }] })).toEqual(['failed[0].index: the docs show a number, the file has a string']);
    expect(departures({ bones: [{ kind: 'box' }, { kind: 'circle', r: 1 }] }, { bones: [{ kind: 'circle', r: 2 }, { kind: 'box' }] })).toEqual([]);
    expect(departures({ n: [0, '…'] }, { n: [1, 2, 'x'] })).toEqual(['n[2]: the docs show a number, the file has a string']);
    expect(departures({ stepsToGoal: null }, { stepsToGoal: 615 })).toEqual([]);
  });
});

describe('every documented format is what skelevo writes', () => {
  it('each marked example names a known format, and each format is documented', () => {
    expect(EXAMPLES.filter((e) => !(e.name in FORMATS) && !(e.name in INPUTS)).map((e) => `${e.file}:${e.line}: ${e.name}`)).toEqual([]);
    expect(Object.keys(FORMATS).filter((name) => !EXAMPLES.some((e) => e.name === name))).toEqual([]);
  });

  // what a user writes: the docs' example must be one skelevo accepts (its
  // readers refuse a field they do not know, so a stale field fails here too)
  for (const [name, accept] of Object.entries(INPUTS)) {
    it(`${name}: the examples are ones skelevo accepts`, () => {
      const examples = EXAMPLES.filter((e) => e.name === name);
      expect(examples.length).toBeGreaterThan(0);
      for (const { file, line, example } of examples) accept(example, `${file}:${line}`);
    });
  }

  for (const [name, { canvas, real }] of Object.entries(FORMATS)) {
    (canvas ? (title, body) => itWith(['canvas'], title, body) : it)(`${name}: the examples match the real files`, async () => {
      const examples = EXAMPLES.filter((e) => e.name === name);
      expect(examples.length, `a <!-- format: ${name} --> example in the docs`).toBeGreaterThan(0);
      const documents = await real();
      expect(documents.length).toBeGreaterThan(0);
      const stale = [];
      for (const { file, line, example } of examples) {
        for (const document of documents) {
          for (const d of departures(example, document)) stale.push(`${file}:${line}: ${name}: ${d}`);
        }
      }
      expect([...new Set(stale)]).toEqual([]);
    });
  }
});
