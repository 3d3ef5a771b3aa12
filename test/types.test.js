// The JSDoc types are checked, not decoration: tsc --checkJs over lib/,
// adapters/ and bin/ (tsconfig.json) must find nothing. The declarations
// users get are built from the same comments (npm run build:types, run by
// npm pack); test/package.test.js compiles a --strict consumer against them.
import { describe, it, expect, afterAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { readRunnableBlocks } from './support/runnable-docs.js';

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
  it('type-checks the JavaScript with tsc --checkJs, with no errors', () => {
    const r = spawnSync(process.execPath, [join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', join(ROOT, 'tsconfig.json')], { cwd: ROOT, encoding: 'utf8' });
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
});
