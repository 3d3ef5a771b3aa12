// Structural rules of the code base, checked so that they stay true.
import { describe, it, expect, beforeAll } from 'vitest';
import { readdirSync, readFileSync, existsSync } from 'node:fs';
import { join, dirname, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { moduleGraph, withoutComments } from './support/module-graph.js';
import { OPTIMIZER_NAMES } from '../lib/optimizers/index.js';
import { CONTROLLER_NAMES } from '../lib/controllers/index.js';
import { PROFILES, LEGACY_PROFILES } from '../lib/fitness/index.js';
import { TASK_NAMES } from '../lib/fitness/tasks.js';
import { TERRAIN_KINDS } from '../lib/terrain/index.js';

const LIB = fileURLToPath(new URL('../lib/', import.meta.url));
/** lib/'s entries that import Node modules: skelevo and skelevo/internals. */
const NODE_ENTRIES = [join(LIB, 'index.js'), join(LIB, 'internals.js')];
const imports = (file) => [...readFileSync(file, 'utf8').matchAll(/(?:^|\n)\s*(?:import|export)[^'"]*?from\s+['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g)]
  .map((m) => m[1] ?? m[2]);
const walk = (dir) => readdirSync(dir, { withFileTypes: true })
  .flatMap((d) => (d.isDirectory() ? walk(join(dir, d.name)) : d.name.endsWith('.js') ? [join(dir, d.name)] : []));

// lib/x/… is folder x, lib/node/y/… folder node/y; the entries in lib/ itself may import anything
const folderOf = (f) => {
  const parts = f.slice(LIB.length).split(sep);
  return parts.length === 1 ? null : parts[0] === 'node' && parts.length > 2 ? `node/${parts[1]}` : parts[0];
};
/** Which folders of lib/ each folder imports. */
function folderEdges() {
  const edges = new Map();
  for (const f of walk(LIB)) {
    const from = folderOf(f);
    if (!from) continue;
    const code = withoutComments(readFileSync(f, 'utf8'));
    for (const [, a, b] of code.matchAll(/\b(?:import|export)\b[^;'"]*?\bfrom\s*['"](\.[^'"]+)['"]|\bimport\s*\(\s*['"](\.[^'"]+)['"]/g)) {
      const to = folderOf(resolve(dirname(f), a ?? b));
      if (to && to !== from) edges.set(from, new Set([...(edges.get(from) ?? []), to]));
    }
  }
  return edges;
}

// Which folder may import which. The genome (what a gene and a chromosome
// are) and the optimizers (searches over any gene table) sit low, beside
// support: controllers, bodies and the run use them, never the other way.
// The run composes the problem (creature, controller, fitness, descriptors)
// with an optimizer, a recipe's settings filled in first; lib/node/ runs it.
const FOLDER_IMPORTS = {
  animation: ['gait', 'math', 'support'],
  controllers: ['genome', 'math', 'support'],
  creature: ['math', 'support', 'terrain'],
  fitness: ['creature', 'gait', 'support', 'terrain'],
  gait: ['creature', 'math', 'support', 'terrain'],
  genome: ['support'],
  node: ['node/engines', 'node/queue', 'node/render'], // the doctor checks a --queue URL as the queue does (node/queue/url.js, no Redis client)
  // the documents a run writes, read back and checked (elites, checkpoints, configs, archives, run directories)
  'node/documents': ['controllers', 'creature', 'node/engines', 'node/io', 'optimizers', 'run', 'simulation', 'support'],
  'node/engines': ['simulation', 'support'],
  'node/evaluation': ['creature', 'fitness', 'run', 'simulation', 'support'],
  'node/io': ['support'],
  'node/queue': ['creature', 'fitness', 'gait', 'math', 'node/engines', 'node/evaluation', 'run', 'simulation', 'support'],
  'node/render': ['animation', 'fitness', 'gait', 'node/documents', 'node/io', 'render', 'run', 'simulation', 'support'],
  // a run's lifecycle: it composes the rooms below it and holds no reader or renderer of its own
  'node/runs': ['creature', 'node/documents', 'node/engines', 'node/evaluation', 'node/io', 'node/queue', 'node/render', 'run', 'simulation', 'support'],
  'node/testing': ['math'],
  // the studio's run list names each run's ground as lib/terrain/ reads it from a skeleton (groundOfDocument)
  'node/studio': ['fitness', 'node/documents', 'node/engines', 'node/evaluation', 'node/io', 'node/render', 'node/runs', 'render', 'run', 'support', 'terrain'],
  optimizers: ['genome', 'math', 'support'],
  recipes: ['creature', 'support'],
  render: ['gait', 'math', 'support', 'terrain'],
  run: ['controllers', 'creature', 'fitness', 'gait', 'genome', 'optimizers', 'recipes', 'render', 'simulation', 'support', 'terrain'],
  simulation: ['controllers', 'creature', 'fitness', 'gait', 'math', 'support', 'terrain'],
  support: ['generated'],
  terrain: ['math', 'support'],
};

describe('architecture', () => {
  it('nothing under lib/ imports a physics engine', () => {
    for (const f of walk(LIB)) {
      for (const spec of imports(f)) expect(spec, f).not.toMatch(/box2d|planck|adapters\//);
    }
  });

  it('no Math.random in lib/: every random draw comes from an explicit source', () => {
    for (const f of walk(LIB)) expect(readFileSync(f, 'utf8'), f).not.toMatch(/Math\.random\s*\(/);
  });

  it('lib/ computes transcendental functions with lib/math only: no Math.sin, Math.log, Math.pow… and no ** but x ** 2 outside lib/math/', () => {
    // Engines round Math's transcendental functions as their own libm does,
    // so a run that called them would evolve differently in a browser or on
    // another Node; ** is Math.pow. x ** 2 is x * x in every engine.
    const MATH = join(LIB, 'math') + sep;
    const files = walk(LIB).filter((f) => !f.startsWith(MATH));
    expect(files.length).toBeGreaterThan(100);
    for (const f of files) {
      const code = withoutComments(readFileSync(f, 'utf8')).replace(/(["'`])(?:\\[\s\S]|(?!\1)[^\\])*\1/g, '""');
      expect(code.match(/\bMath\s*\.\s*(?:a?sinh?|a?cosh?|a?tanh?|atan2|exp|expm1|log|log1p|log2|log10|pow|cbrt)\b/g), f).toBeNull();
      expect(code.match(/\*\*(?!\s*2(?![\d.eE_]))\s*\S{0,12}/g), f).toBeNull();
    }
  });

  it('the folders of lib/ depend on each other one way: no folder imports a folder that imports it, directly or not', () => {
    const edges = folderEdges();
    expect(edges.size).toBeGreaterThan(10);
    const cycle = (start) => {
      const stack = [[start, [start]]];
      const seen = new Set();
      while (stack.length) {
        const [at, path] = stack.pop();
        for (const next of edges.get(at) ?? []) {
          if (next === start) return [...path, next].join(' → ');
          if (!seen.has(next)) { seen.add(next); stack.push([next, [...path, next]]); }
        }
      }
      return null;
    };
    for (const folder of edges.keys()) expect(cycle(folder), folder).toBeNull();
  });

  it('each folder of lib/ imports exactly the folders its row of the table names: a new arrow is a decision, made here', () => {
    const edges = folderEdges();
    const found = Object.fromEntries([...edges].map(([from, to]) => [from, [...to].sort()]));
    expect(found).toEqual(FOLDER_IMPORTS);
  });

  it('the optimizers, the genome and the controllers are blind to the problem: they import no gait, creature, fitness or run code (nor each other\'s)', () => {
    const PROBLEM = ['gait', 'creature', 'controllers', 'fitness', 'run', 'simulation', 'terrain'];
    const edges = folderEdges();
    for (const folder of ['optimizers', 'genome', 'controllers']) {
      expect(edges.has(folder), folder).toBe(true);
      expect([...edges.get(folder)].filter((to) => PROBLEM.includes(to) && to !== folder), folder).toEqual([]);
    }
  });

  it.each(['optimizer', 'controller'])("nothing outside its own folder asks for a %s by name: what differs, its registry entry declares", (kind) => {
    const STUDIO = fileURLToPath(new URL('../studio/', import.meta.url));
    const BIN = fileURLToPath(new URL('../bin/', import.meta.url));
    const own = join(LIB, `${kind}s`) + sep;
    const generated = join(LIB, 'generated') + sep;
    const files = [...walk(LIB), ...walk(STUDIO), ...walk(BIN)].filter((f) => !f.startsWith(generated) && (!f.startsWith(own) || f === join(own, 'index.js')));
    expect(files.length).toBeGreaterThan(100);
    const byName = new RegExp(`\\b${kind}\\s*[!=]==?\\s*['"]|\\b${kind}\\s*\\?\\?\\s*['"][a-z]`);
    for (const f of files) expect(withoutComments(readFileSync(f, 'utf8')), f).not.toMatch(byName);
  });

  // Each kind's name as a literal compared (=== 'x', 'x' !==, case 'x':) anywhere but its own file or
  // folder: the comparisons the variable-named guard above cannot see (elite.config.fitness, c.task).
  const KINDS = {
    optimizer: { names: () => OPTIMIZER_NAMES, own: (n) => [join(LIB, 'optimizers', n) + sep] },
    controller: { names: () => CONTROLLER_NAMES, own: (n) => [join(LIB, 'controllers', n) + sep, join(LIB, 'controllers', `${n}.js`)] },
    'fitness profile': { names: () => [...Object.keys(PROFILES), ...Object.keys(LEGACY_PROFILES)], own: (n) => [join(LIB, 'fitness', `${n}.js`)] },
    task: { names: () => TASK_NAMES, own: () => [join(LIB, 'fitness', 'tasks.js')] },
    // flat ground has no file of its own: it is FLAT, and lib/terrain/kinds.js answers for it without its name compared
    'terrain kind': { names: () => TERRAIN_KINDS, own: (n) => [join(LIB, 'terrain', `${n}.js`)] },
  };
  // Where the same word is another thing's name, or a name is read on purpose: file → names, and why.
  const NOT_A_KIND = {
    // a gait measure called distance, the chart's metre axis: not the task
    [join('studio', 'fitness-chart.js')]: ['distance'],
    // files written before FEET_FORMAT called locomotion-v1 "locomotion": the migration reads the name
    [join('lib', 'run', 'versions.js')]: ['locomotion'],
  };

  it.each(Object.keys(KINDS))('no file but its own compares a %s\'s name: what differs, its registry entry declares', (kind) => {
    const ROOT = fileURLToPath(new URL('../', import.meta.url));
    const generated = join(LIB, 'generated') + sep;
    const files = [LIB, join(ROOT, 'studio'), join(ROOT, 'bin'), join(ROOT, 'adapters')].flatMap(walk).filter((f) => !f.startsWith(generated));
    const names = KINDS[kind].names();
    expect(names.length).toBeGreaterThan(1);
    const found = [];
    for (const name of names) {
      const q = `['"]${name.replace(/-/g, '\\-')}['"]`;
      const compared = new RegExp(`[!=]==?\\s*${q}|${q}\\s*[!=]==?|\\bcase\\s+${q}\\s*:`);
      const own = KINDS[kind].own(name);
      for (const f of files) {
        if (own.some((o) => (o.endsWith(sep) ? f.startsWith(o) : f === o))) continue;
        if (NOT_A_KIND[f.slice(ROOT.length)]?.includes(name)) continue;
        if (compared.test(withoutComments(readFileSync(f, 'utf8')))) found.push(`${f.slice(ROOT.length)}: ${name}`);
      }
    }
    expect(found).toEqual([]);
  });

  it('the library never prints: no console, no process.stdout or stderr under lib/ (the CLI prints what it reports)', () => {
    for (const f of walk(LIB)) {
      const code = withoutComments(readFileSync(f, 'utf8'));
      expect(code, f).not.toMatch(/\bconsole\s*\.|process\s*\.\s*(stdout|stderr)|\bprocess\s*\[/);
    }
  });

  it("the CLI uses the package's entries only: every import of bin/ is lib/index.js, lib/internals.js, a package or a node: built-in", () => {
    const BIN = fileURLToPath(new URL('../bin/', import.meta.url));
    const files = walk(BIN);
    expect(files.length).toBeGreaterThan(0);
    for (const f of files) {
      for (const spec of moduleGraph(f)[f] ?? []) {
        if (!spec.startsWith('.')) continue;
        const target = resolve(dirname(f), spec);
        expect(target.startsWith(BIN) || NODE_ENTRIES.includes(target), `${f} imports "${spec}"`).toBe(true);
      }
      // and no code loaded later from elsewhere in lib/
      expect(withoutComments(readFileSync(f, 'utf8')), f).not.toMatch(/import\(\s*['"]\.\.\/lib\/(?!(?:index|internals)\.js['"])/);
    }
  });
});

// What makes skelevo/core browser-safe: a browser resolves neither bare
// specifiers (ajv), nor node: built-ins, nor JSON without import attributes,
// and the page is never served lib/node/. lib/core-internals.js re-exports
// lib/core.js and the core's internals (the studio's page imports it), so
// its graph holds the core's.
describe('the core (skelevo/core, lib/core.js, and lib/core-internals.js) loads in a browser', () => {
  const NODE = join(LIB, 'node') + sep;
  const inCore = (f) => f.startsWith(LIB) && !f.startsWith(NODE) && !NODE_ENTRIES.includes(f);
  let graph;
  beforeAll(() => { graph = moduleGraph(join(LIB, 'core-internals.js')); });

  it('lib/core-internals.js holds all of lib/core.js', async () => {
    expect(graph[join(LIB, 'core-internals.js')]).toContain('./core.js');
    const core = await import('../lib/core.js');
    const internals = await import('../lib/core-internals.js');
    for (const [name, value] of Object.entries(core)) expect(internals[name], name).toBe(value);
  });

  it('every module reachable from lib/core-internals.js imports only core modules: relative .js paths inside lib/, outside lib/node/', () => {
    expect(Object.keys(graph).length).toBeGreaterThan(10);
    for (const [file, specs] of Object.entries(graph)) {
      for (const spec of specs) {
        const where = `${file} imports "${spec}"`;
        expect(spec, where).toMatch(/^\.\.?\/.*\.js$/);
        const target = resolve(dirname(file), spec);
        expect(inCore(target), where).toBe(true);
        expect(existsSync(target), where).toBe(true);
      }
    }
  });

  it('no module reachable from lib/core-internals.js loads code otherwise (import(), require())', () => {
    for (const f of Object.keys(graph)) expect(withoutComments(readFileSync(f, 'utf8')), f).not.toMatch(/\bimport\s*\(|\brequire\s*\(/);
  });

  it('lib/ outside lib/node/ is the core: every module there but the Node entries (lib/index.js, lib/internals.js) is reachable from lib/core-internals.js (the studio serves exactly these)', () => {
    const outside = walk(LIB).filter((f) => inCore(f));
    expect(outside.sort()).toEqual(Object.keys(graph).sort());
  });
});

describe('layout', () => {
  it('fixtures/ holds only the creatures users get: every file there is a valid preset skeleton', async () => {
    const { validateSkeleton } = await import('../lib/creature/skeleton.js');
    const dir = fileURLToPath(new URL('../fixtures/', import.meta.url));
    const entries = readdirSync(dir, { withFileTypes: true });
    expect(entries.filter((e) => !e.isFile() || !e.name.endsWith('.json')).map((e) => e.name)).toEqual([]);
    for (const e of entries) validateSkeleton(JSON.parse(readFileSync(join(dir, e.name), 'utf8')), { file: e.name });
  });
});
