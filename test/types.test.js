// The JSDoc types are checked, not decoration: tsc --checkJs --strict over lib/,
// adapters/ and bin/ (tsconfig.json) must find nothing. The declarations
// users get are built from the same comments (npm run build:types, run by
// npm pack); test/package.test.js compiles a --strict consumer against them.
import { describe, it, expect, afterAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { copyFileSync, cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { createRequire } from 'node:module';
import { readRunnableBlocks, fencedBlocks } from './support/runnable-docs.js';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const TSC = join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc');
const tsc = (args, cwd = ROOT) => spawnSync(process.execPath, [TSC, ...args], { cwd, encoding: 'utf8' });

const dirs = [];
afterAll(() => { for (const d of dirs) rmSync(d, { recursive: true, force: true }); });

/**
 * A consumer's project where `skelevo` is this checkout as npm would install
 * it: its package.json (whose exports name the declarations) and freshly
 * built declarations, with the checkout's dependencies one folder up, where
 * Node and tsc look for them.
 */
let project;
function consumerProject() {
  if (project) return project;
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-types-'));
  dirs.push(dir);
  symlinkSync(join(ROOT, 'node_modules'), join(dir, 'node_modules'), 'dir');
  const pkg = join(dir, 'project', 'node_modules', 'skelevo');
  mkdirSync(pkg, { recursive: true });
  copyFileSync(join(ROOT, 'package.json'), join(pkg, 'package.json'));
  for (const d of ['lib', 'adapters']) symlinkSync(join(ROOT, d), join(pkg, d), 'dir');
  const built = tsc(['-p', join(ROOT, 'tsconfig.types.json'), '--outDir', join(pkg, 'types')]);
  expect(built.stdout + built.stderr).toBe('');
  writeFileSync(join(dir, 'project', 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  project = join(dir, 'project');
  return project;
}

// as a strict user compiles: test/package.test.js's options, on the installed tarball
const STRICT = ['--strict', '--noEmit', '--target', 'es2022', '--module', 'nodenext', '--moduleResolution', 'nodenext',
  '--types', 'node', '--typeRoots', join(ROOT, 'node_modules', '@types')];

describe('types', () => {
  it('type-checks the JavaScript with tsc --checkJs --strict, with no errors', () => {
    // strict is the project's setting, not a flag this test adds: `npm run typecheck` checks the same
    expect(JSON.parse(readFileSync(join(ROOT, 'tsconfig.json'), 'utf8')).compilerOptions.strict).toBe(true);
    const r = spawnSync(process.execPath, [join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', join(ROOT, 'tsconfig.json')], { cwd: ROOT, encoding: 'utf8' });
    expect(r.stdout + r.stderr).toBe('');
    expect(r.status).toBe(0);
  });

  // The page (studio/) is checked as lib/ is: every module, against the
  // DOM's types, under --strict (tsconfig.studio.json), so that a name used
  // but never imported fails here rather than in a browser.
  it("type-checks the studio's page under --strict, with no errors", () => {
    const settings = JSON.parse(readFileSync(join(ROOT, 'tsconfig.studio.json'), 'utf8')).compilerOptions;
    expect(settings).toMatchObject({ strict: true, checkJs: true });
    const r = tsc(['-p', join(ROOT, 'tsconfig.studio.json')]);
    expect(r.stdout + r.stderr).toBe('');
    expect(r.status).toBe(0);
  });

  it("compiles the README's library example under --strict: a typed onGeneration step, an elite without a non-null assertion", () => {
    const project = consumerProject();
    const example = readRunnableBlocks(new URL('../', import.meta.url), 'README.md').find((b) => b.lang === 'js' && /from 'skelevo'/.test(b.body.join('\n')));
    writeFileSync(join(project, 'example.ts'), `${example.body.join('\n')}\nexport {};\n`);
    const r = tsc([...STRICT, 'example.ts'], project);
    expect(r.stdout + r.stderr).toBe('');
    expect(r.status).toBe(0);
  });

  it('makes a strict consumer narrow the elite of a run that a signal could stop before its first generation', () => {
    const project = consumerProject();
    writeFileSync(join(project, 'signal.ts'), `
      import { loadPreset, evolve } from 'skelevo';
      const run = await evolve({ model: loadPreset('mudfish'), signal: new AbortController().signal, config: { generations: 2 } });
      console.log(run.elite.fitness.total);
      export {};
    `);
    const r = tsc([...STRICT, 'signal.ts'], project);
    expect(r.stdout).toMatch(/signal\.ts\(4,19\): error TS18047: 'run\.elite' is possibly 'null'/);
  });

  it("types runEvolution's elite as evolve's (null only when a signal can stop a new run first) and names its files", () => {
    const project = consumerProject();
    writeFileSync(join(project, 'on-disk.ts'), `
      import { loadPreset, runEvolution, prepareRun, type RunFiles } from 'skelevo';
      const model = loadPreset('mudfish');
      const run = await runEvolution({ run: await prepareRun({ model, outDir: 'a', config: { generations: 2 } }) });
      const total: number = run.elite.fitness.total;
      const files: RunFiles = run.files;
      const paths: string[] = [files.config, files.elite, files.elites, files.generations, files.checkpoint];
      const archive: string | undefined = files.archive;
      const stoppable = await runEvolution({ run: await prepareRun({ model, outDir: 'b' }), signal: new AbortController().signal });
      console.log(total, paths, archive, stoppable.elite?.generation);
      export {};
    `);
    const good = tsc([...STRICT, 'on-disk.ts'], project);
    expect(good.stdout + good.stderr).toBe('');
    writeFileSync(join(project, 'on-disk-bad.ts'), `
      import { loadPreset, runEvolution, prepareRun } from 'skelevo';
      const run = await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), outDir: 'b' }), signal: new AbortController().signal });
      console.log(run.elite.generation);
      console.log(run.files.elitse);
      await runEvolution({ model: loadPreset('mudfish'), outDir: 'c' });
      export {};
    `);
    const bad = tsc([...STRICT, 'on-disk-bad.ts'], project);
    // one door: a run's parts are prepareRun's, and runEvolution's type says so
    expect(bad.stdout).toMatch(/on-disk-bad\.ts\(6,28\): error TS2769: No overload matches this call/);
    expect(bad.stdout).toMatch(/on-disk-bad\.ts\(4,19\): error TS18047: 'run\.elite' is possibly 'null'/);
    expect(bad.stdout).toMatch(/on-disk-bad\.ts\(5,29\): error TS2551: Property 'elitse' does not exist on type 'RunFiles'\. Did you mean 'elite'\?/);
  });

  // A kind's settings sit under its own key of a config, and RunConfig's
  // keys for them are derived from the registries' types (lib/run/config.js).
  // This checks the derivation against the registries as they run: a kind
  // whose entry types its key as any string gets no key in RunConfig, and
  // fails here rather than being refused to TypeScript users; one typed as
  // any record would take a misspelt setting.
  it("types every settings key a registry names: a consumer gives each kind's defaults under its key; a misspelt key or setting is refused", async () => {
    const { OPTIMIZERS } = await import('../lib/optimizers/index.js');
    const { CONTROLLERS } = await import('../lib/controllers/index.js');
    const { PROFILES, LEGACY_PROFILES } = await import('../lib/fitness/index.js');
    const kinds = [
      ...Object.values(OPTIMIZERS).map((o) => [o.settingsKey, o.settings.defaults]),
      ...Object.values(CONTROLLERS).map((c) => [c.settingsKey, c.defaults]),
      ...[...Object.values(PROFILES), ...Object.values(LEGACY_PROFILES)].map((p) => [p.settings?.key, p.settings?.defaults]),
    ].filter(([key]) => key);
    expect(kinds.map(([key]) => key)).toEqual(expect.arrayContaining(['cmaes', 'mapElites', 'cpg', 'neural', 'simbicon', 'locomotion']));
    const project = consumerProject();
    writeFileSync(join(project, 'kind-keys.ts'), [
      "import type { RunConfig } from 'skelevo';",
      // any, unknown or a record of any keys would take a misspelt setting
      'type Loose<T> = 0 extends 1 & T ? true : unknown extends T ? true : string extends keyof T ? true : false;',
      ...kinds.map(([key, defaults], i) => `const given${i}: Partial<RunConfig> = { ${JSON.stringify(key)}: ${JSON.stringify(defaults)} };
`
        + `const loose${i}: Loose<NonNullable<RunConfig[${JSON.stringify(key)}]>> = false;`),
      `console.log(${kinds.map((_, i) => `given${i}, loose${i}`).join(', ')});`,
      'export {};',
    ].join('\n'));
    const good = tsc([...STRICT, 'kind-keys.ts'], project);
    expect(good.stdout + good.stderr).toBe('');
    writeFileSync(join(project, 'kind-keys-bad.ts'), `
      import type { RunConfig } from 'skelevo';
      const key: Partial<RunConfig> = { optimizer: 'cmaes', cmaez: { sigma0: 2 } };
      const setting: Partial<RunConfig> = { controller: 'simbicon', simbicon: { stifness: 2 } };
      console.log(key, setting);
      export {};
    `);
    const bad = tsc([...STRICT, 'kind-keys-bad.ts'], project);
    expect(bad.stdout).toMatch(/kind-keys-bad\.ts\(3,61\): error TS2561: Object literal may only specify known properties, but 'cmaez' does not exist in type 'Partial<RunConfig>'\. Did you mean to write 'cmaes'\?/);
    expect(bad.stdout).toMatch(/kind-keys-bad\.ts\(4,81\): error TS2561: .*'stifness' does not exist.*Did you mean to write 'stiffness'\?/);
  });

  // A kind key's description is its registry entry's, carried by a filter
  // over the registry's names (KeysOf, lib/run/config.js) into the published
  // declarations: a consumer's editor shows it as the key's tooltip. None
  // reaches a key renamed from its entry's name (map-elites' mapElites):
  // TypeScript links no declaration through a renaming mapped type.
  it("describes each kind key that is its entry's name, in a consumer's tooltip, and keeps the keys assignable", () => {
    const ts = createRequire(import.meta.url)('typescript');
    const project = consumerProject();
    const file = join(project, 'kind-docs.ts');
    const keys = ['cmaes', 'cpg', 'neural', 'simbicon', 'locomotion', 'mapElites'];
    const text = `import type { RunConfig } from 'skelevo';\nconst c: Partial<RunConfig> = { ${keys.map((k) => `${k}: {}`).join(', ')} };\n`
      + `c.cmaes = {};\nc.mapElites = {};\nexport { c };\n`;
    writeFileSync(file, text);
    const options = { strict: true, noEmit: true, target: ts.ScriptTarget.ES2022, module: ts.ModuleKind.NodeNext, moduleResolution: ts.ModuleResolutionKind.NodeNext, types: [] };
    const ls = ts.createLanguageService({
      getScriptFileNames: () => [file], getScriptVersion: () => '1', getCurrentDirectory: () => project, getCompilationSettings: () => options,
      getScriptSnapshot: (f) => (ts.sys.fileExists(f) ? ts.ScriptSnapshot.fromString(ts.sys.readFile(f)) : undefined),
      getDefaultLibFileName: ts.getDefaultLibFilePath, fileExists: ts.sys.fileExists, readFile: ts.sys.readFile, readDirectory: ts.sys.readDirectory,
      directoryExists: ts.sys.directoryExists, getDirectories: ts.sys.getDirectories, realpath: ts.sys.realpath,
    });
    expect(ls.getSemanticDiagnostics(file).map((d) => ts.flattenDiagnosticMessageText(d.messageText, ' '))).toEqual([]);
    const docs = Object.fromEntries(keys.map((k) => [k, ts.displayPartsToString(ls.getQuickInfoAtPosition(file, text.indexOf(`${k}:`))?.documentation ?? [])]));
    expect(docs).toEqual({
      ...Object.fromEntries(keys.slice(0, -1).map((k) => [k, expect.stringMatching(new RegExp(`\\(\\w+ ${k}[;)].*: in a run's config, its settings$`))])),
      mapElites: '',
    });
  });

  // The derivation itself: a copy of the package with one throwaway kind of
  // each registry, each its own file and a registry line, built as npm
  // packs it. Its keys appear in RunConfig typed from the entries, and
  // against the real package the same config is refused, so they came from
  // those lines. A kind that types its key as any string adds no key (it
  // would let every misspelt key through).
  const THROWAWAY = {
    'controllers/throwaway.js': `
      const THROWAWAY_DEFAULTS = Object.freeze({ gain: 2, mode: 'soft' });
      /** @type {import('./index.js').ControllerKind<'throwaway', typeof THROWAWAY_DEFAULTS>} */
      export const throwaway = {
        name: 'throwaway', label: 'a throwaway kind', description: 'types only', settingsKey: 'throwaway',
        defaults: THROWAWAY_DEFAULTS, rules: {}, genes: () => [], create: () => { throw new Error('types only'); },
      };
      /** @type {import('./index.js').ControllerKind} */
      export const loose = { ...throwaway, name: 'loose', settingsKey: 'loose' };
    `,
    'optimizers/throwaway.js': `
      /** @typedef {{ step: number, greedy: boolean }} ThrowawaySettings */
      /** @type {import('./index.js').OptimizerEntry<'throwawayOptimizer', ThrowawaySettings>} */
      export const throwawayOptimizer = {
        name: 'throwaway-optimizer', label: 'a throwaway optimizer', description: 'types only', settingsKey: 'throwawayOptimizer',
        settings: { defaults: {}, rules: {} }, resolveSettings: () => ({ step: 1, greedy: false }),
        population: 'none', populationKey: 'populationSize', stateTag: 'throwaway', archive: false, evaluationsOf: () => 0,
        largestPopulation: () => ({ size: 1, path: 'populationSize' }), stateSize: () => ({ numbers: 0, individuals: 0, why: '', path: '' }),
        create: () => { throw new Error('types only'); },
      };
    `,
    'fitness/throwaway.js': `
      const THROWAWAY_DEFAULTS = Object.freeze({ span: 3 });
      /** @type {import('./index.js').FitnessProfile<'throwawayProfile', typeof THROWAWAY_DEFAULTS>} */
      export const throwawayProfile = {
        name: 'throwaway-profile', terms: ['total'], weights: {}, needs: {},
        settings: { key: 'throwawayProfile', defaults: THROWAWAY_DEFAULTS, rules: {} },
        createScorer: () => { throw new Error('types only'); }, failed: () => ({ total: 0 }), goalLevel: () => 0,
      };
    `,
  };
  // each registry's line, and the import of its new entries
  const REGISTRY_LINES = [
    ['controllers/index.js', 'const REGISTERED = Object.freeze({', 'throwaway, loose, ', "import { throwaway, loose } from './throwaway.js';"],
    ['optimizers/index.js', 'const REGISTERED = Object.freeze({', 'throwawayOptimizer, ', "import { throwawayOptimizer } from './throwaway.js';"],
    ['fitness/index.js', 'export const PROFILES = Object.freeze({', 'throwawayProfile, ', "import { throwawayProfile } from './throwaway.js';"],
  ];

  it("derives RunConfig's kind keys from the registries: a throwaway kind's file and registry line add its key, typed from its entry", () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-kinds-'));
    dirs.push(dir);
    symlinkSync(join(ROOT, 'node_modules'), join(dir, 'node_modules'), 'dir');
    const pkg = join(dir, 'project', 'node_modules', 'skelevo');
    mkdirSync(pkg, { recursive: true });
    for (const f of ['package.json', 'tsconfig.json', 'tsconfig.types.json']) copyFileSync(join(ROOT, f), join(pkg, f));
    for (const d of ['lib', 'adapters']) cpSync(join(ROOT, d), join(pkg, d), { recursive: true });
    for (const [file, text] of Object.entries(THROWAWAY)) writeFileSync(join(pkg, 'lib', file), text);
    for (const [file, line, entries, imported] of REGISTRY_LINES) {
      const path = join(pkg, 'lib', file);
      const text = readFileSync(path, 'utf8');
      expect(text, `${file}'s registry line`).toContain(line);
      writeFileSync(path, `${imported}\n${text.replace(line, `${line} ${entries}`)}`);
    }
    const built = tsc(['-p', join(pkg, 'tsconfig.types.json'), '--outDir', join(pkg, 'types')]);
    expect(built.stdout + built.stderr).toBe('');
    const project = join(dir, 'project');
    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
    const given = `
      import type { RunConfig } from 'skelevo';
      const config: Partial<RunConfig> = { controller: 'throwaway', throwaway: { gain: 3, mode: 'hard' },
        throwawayOptimizer: { step: 2 }, throwawayProfile: { span: 4 }, cmaes: { sigma0: 2 }, locomotion: { froude: [0.2, 0.3] } };
      console.log(config);
      export {};
    `;
    writeFileSync(join(project, 'throwaway.ts'), given);
    const good = tsc([...STRICT, 'throwaway.ts'], project);
    expect(good.stdout + good.stderr).toBe('');
    writeFileSync(join(project, 'throwaway-bad.ts'), `
      import type { RunConfig } from 'skelevo';
      const setting: Partial<RunConfig> = { throwaway: { gian: 3 } };
      const value: Partial<RunConfig> = { throwawayOptimizer: { greedy: 'yes' } };
      const loose: Partial<RunConfig> = { loose: { gain: 1 } };
      const key: Partial<RunConfig> = { throwawayProfil: { span: 1 } };
      console.log(setting, value, loose, key);
      export {};
    `);
    const bad = tsc([...STRICT, 'throwaway-bad.ts'], project);
    expect(bad.stdout).toMatch(/throwaway-bad\.ts\(3,58\): error TS2353: .*'gian' does not exist in type 'GivenSettings<Readonly<\{ gain: 2; mode: "soft"; \}>>'/);
    expect(bad.stdout).toMatch(/throwaway-bad\.ts\(4,65\): error TS2322: Type 'string' is not assignable to type 'boolean \| undefined'/);
    expect(bad.stdout).toMatch(/throwaway-bad\.ts\(5,43\): error TS2353: .*'loose' does not exist in type 'Partial<RunConfig>'/);
    expect(bad.stdout).toMatch(/throwaway-bad\.ts\(6,41\): error TS2561: .*'throwawayProfil' does not exist.*Did you mean to write 'throwawayProfile'\?/);
    // the package as it is has none of them
    writeFileSync(join(consumerProject(), 'throwaway.ts'), given);
    const real = tsc([...STRICT, 'throwaway.ts'], consumerProject());
    expect(real.stdout).toMatch(/throwaway\.ts\(3,69\): error TS2353: .*'throwaway' does not exist in type 'Partial<RunConfig>'/);
  }, 300_000); // it builds the declarations twice (the copy's, and the real package's if no test before it did)

  it('resolves every entry under node10 resolution too (a tsconfig with "module": "commonjs" reads no exports)', () => {
    const dir = join(consumerProject(), 'node10');
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'node10', private: true, type: 'commonjs' }));
    const { exports } = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
    const entries = Object.keys(exports).filter((k) => exports[k].types).map((k) => `skelevo${k.slice(1)}`);
    expect(entries).toContain('skelevo/adapters/box2d-wasm');
    // every entry, so that one added to exports without typesVersions fails here
    writeFileSync(join(dir, 'entries.ts'), `${entries.map((e, i) => `import type * as M${i} from '${e}';`).join('\n')}\nexport type All = [${entries.map((_, i) => `typeof M${i}`).join(', ')}];\n`);
    const [dynamic] = fencedBlocks(new URL('../', import.meta.url), 'docs/library.md', 'ts');
    writeFileSync(join(dir, 'dynamic.ts'), dynamic);
    const r = tsc(['--strict', '--noEmit', '--module', 'commonjs', '--moduleResolution', 'node10', '--target', 'es2022',
      '--types', 'node', '--typeRoots', join(ROOT, 'node_modules', '@types'), 'entries.ts', 'dynamic.ts'], dir);
    expect(r.stdout + r.stderr).toBe('');
    expect(r.status).toBe(0);
  });

  // A consumer meets `any` only where it says why. Each export of the public
  // entries (skelevo and skelevo/core: skelevo/internals promises no types)
  // whose declared type still holds one is listed here with its reason; a
  // new one fails until it is typed or explained.
  const EXPLAINED = {
    startQueueWorker: "BullMQ's Worker<any, any>: job data is checked at run time (run-settings.js), not typed",
    startStudio: "the studio server's run registry (lib/node/studio/, typed separately): JSON over HTTP, checked per request",
    FitnessProfile: "a profile's settings and failed terms are its own, checked by its rules (lib/fitness/)",
    simulationOptions: 'the options an evaluation reads, as plain data that crosses to workers and Redis',
  };
  const publicAnys = () => {
    const ts = createRequire(import.meta.url)('typescript');
    const types = join(consumerProject(), 'node_modules', 'skelevo', 'types');
    const entries = ['lib/index.d.ts', 'lib/core.d.ts'].map((e) => join(types, e));
    const program = ts.createProgram(entries, { module: ts.ModuleKind.NodeNext, moduleResolution: ts.ModuleResolutionKind.NodeNext, target: ts.ScriptTarget.ES2022, types: ['node'], typeRoots: [join(ROOT, 'node_modules', '@types')] });
    const checker = program.getTypeChecker();
    const flags = ts.TypeFormatFlags.NoTruncation | ts.TypeFormatFlags.InTypeAlias;
    const found = new Set();
    for (const entry of entries) {
      for (const exported of checker.getExportsOfModule(checker.getSymbolAtLocation(program.getSourceFile(entry)))) {
        const s = exported.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(exported) : exported;
        const decl = s.declarations?.[0];
        if (!decl) continue;
        const type = s.flags & ts.SymbolFlags.TypeAlias ? checker.getDeclaredTypeOfSymbol(s) : checker.getTypeOfSymbolAtLocation(s, decl);
        const texts = [checker.typeToString(type, undefined, flags)];
        for (const sig of type.getCallSignatures()) {
          for (const p of sig.getParameters()) texts.push(checker.typeToString(checker.getTypeOfSymbolAtLocation(p, decl), undefined, flags));
          texts.push(checker.typeToString(sig.getReturnType(), undefined, flags));
        }
        if (texts.some((x) => /\bany\b/.test(x))) found.add(exported.name);
      }
    }
    return found;
  };

  it("has no any in the public entries' types without a reason", () => {
    const found = publicAnys();
    expect([...found].filter((name) => !(name in EXPLAINED))).toEqual([]);
    // and every reason still has its any: a typed export leaves the list
    expect(Object.keys(EXPLAINED).filter((name) => !found.has(name))).toEqual([]);
  });
});
