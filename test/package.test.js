// The package as npm publishes it: `npm pack`, install the tarball into an
// empty project, and use it from there as a new user would (the CLI's
// evolve, replay, render and studio, and the library's documented example).
// A file missing from package.json's "files" fails here, not on a user's
// machine. It needs the npm registry (for skelevo's own dependencies) and,
// for the TypeScript consumers, tsc: without either it skips with one line.
// The README's TypeScript settings are compiled as written, in projects made
// by `npm init -y` (which writes "type": "commonjs") of both kinds.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, existsSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { request } from 'node:http';
import { unmet, describeWith, itWith } from './support/requirements.js';
import { readRunnableBlocks, scriptForTest, fencedBlocks } from './support/runnable-docs.js';

const ROOT_URL = new URL('../', import.meta.url);
const ROOT = fileURLToPath(ROOT_URL);
const TSC = join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc');
const NPM = process.platform === 'win32' ? 'npm.cmd' : 'npm';

/** The allowScripts the README's install step tells a user to add, as it writes it. */
function readmeAllowScripts() {
  const m = /`"allowScripts": (\{[^`]*\})`/.exec(readFileSync(join(ROOT, 'README.md'), 'utf8'));
  if (!m) throw new Error('README.md no longer shows an "allowScripts" to add');
  return JSON.parse(m[1]);
}

function get(url) {
  return new Promise((resolve, reject) => {
    request(url, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, type: res.headers['content-type'], body: Buffer.concat(chunks).toString('utf8') }));
    }).on('error', reject).end();
  });
}

describeWith(['registry'], 'the published package, installed into an empty project', () => {
  let dir;
  let project;
  let files;
  let installWarnings;
  const skelevo = (args, options = {}) => spawnSync(process.execPath, [join(project, 'node_modules', 'skelevo', 'bin', 'skelevo.js'), ...args],
    { cwd: project, encoding: 'utf8', ...options });

  beforeAll(() => {
    dir = mkdtempSync(join(tmpdir(), 'skelevo-package-'));
    const [packed] = JSON.parse(execFileSync(NPM, ['pack', '--json', '--pack-destination', dir], { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }));
    files = packed.files.map((f) => f.path);
    project = join(dir, 'project');
    execFileSync('mkdir', [project]);
    // As the README's install step says: node-canvas's install script
    // allowed (it builds in it), msgpackr-extract's declined; npm 11 warns
    // about every install script allowScripts does not name.
    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', version: '1.0.0', private: true, type: 'module', allowScripts: readmeAllowScripts() }));
    // and @types/node, as the README's TypeScript step installs it (the checkout's range: what is tested with Node 20)
    const typesNode = `@types/node@${JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).devDependencies['@types/node']}`;
    const install = spawnSync(NPM, ['install', join(dir, packed.filename), typesNode, '--no-audit', '--no-fund', '--loglevel=warn'], { cwd: project, encoding: 'utf8' });
    if (install.status !== 0) throw new Error(`npm install of the tarball failed:\n${install.stderr}`);
    installWarnings = install.stderr;
  }, 600_000);
  afterAll(() => { if (dir) rmSync(dir, { recursive: true, force: true }); });

  it("ships what a user runs and the README's images, and not the tests", () => {
    for (const f of ['bin/skelevo.js', 'lib/index.js', 'lib/core.js', 'lib/generated/validators.js', 'adapters/box2d-wasm.js',
      'studio/index.html', 'studio/app.js', 'fixtures/human.json', 'schemas/elite.schema.json', 'README.md', 'types/lib/index.d.ts']) {
      expect(files, f).toContain(f);
    }
    expect(files.filter((f) => /^(test|bench|scripts|docs\/media\/elites|\.ci)\//.test(f))).toEqual([]);
    // the README as node_modules/skelevo holds it shows its pictures (test/readme-links.test.js: and only those are shipped)
    const installed = join(project, 'node_modules', 'skelevo');
    const images = [...readFileSync(join(installed, 'README.md'), 'utf8').matchAll(/!\[[^\]]*\]\(([^)\s]+)\)/g)].map((m) => m[1]);
    expect(images.length).toBeGreaterThan(0);
    expect(images.filter((src) => !/^https?:/.test(src) && !existsSync(join(installed, src)))).toEqual([]);
    // the page's engine is the package's too: a user's page imports it by name, as the studio's does by path
    const inPage = spawnSync(process.execPath, ['--input-type=module', '-e',
      "const m = await import('skelevo/adapters/box2d-wasm-browser'); console.log(m.name, typeof m.createEngine)"], { cwd: project, encoding: 'utf8' });
    expect(inPage.stderr).toBe('');
    expect(inPage.stdout.trim()).toBe('box2d-wasm function');
  });

  it("installs without an install-script warning with the README's allowScripts, and doctor speaks to its user", () => {
    expect(installWarnings).not.toMatch(/install.scripts|allowScripts/i);
    const r = skelevo(['doctor']);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/^ok +physics +box2d-wasm \S+ loads/m);
    // nothing of skelevo's own test suite, its CI variables, or a warning the README's step answers
    expect(r.stdout).not.toMatch(/test:all|npm test\b|the tests|browser tests|CHROMIUM_PATH|SKELEVO_TEST|msgpackr/i);
    expect(r.stdout).toMatch(/^\S+ +browser +.*skelevo studio/m);
  });

  it('evolves, replays exactly and renders from the installed package', () => {
    const run = skelevo(['evolve', '--preset', 'mudfish', '--generations', '3', '--workers', '2', '--quiet']);
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    const replay = skelevo(['replay', 'runs/mudfish-seed1/elite.json']);
    expect(replay.status).toBe(0);
    expect(replay.stdout).toMatch(/fitness matches the recording exactly/);
    if (unmet(['canvas'])) return; // node-canvas did not build here either: rendering is covered where it did
    const render = skelevo(['render', 'runs/mudfish-seed1/elite.json', '--out', 'out', '--width', '160', '--height', '90', '--fps', '10']);
    expect(render.stderr).toBe('');
    expect(render.status).toBe(0);
    expect(readFileSync(join(project, 'out', 'replay.gif')).subarray(0, 6).toString('latin1')).toBe('GIF89a');
  });

  it("runs the README's library example from the installed package", () => {
    // the README's own block (test/docs.test.js runs it against the checkout), at the docs' budget
    const example = readRunnableBlocks(new URL('../', import.meta.url), 'README.md').find((b) => b.lang === 'js' && /from 'skelevo'/.test(b.body.join('\n')));
    writeFileSync(join(project, 'example.js'), scriptForTest(example.body.join('\n'), 3));
    const r = spawnSync(process.execPath, ['example.js'], { cwd: project, encoding: 'utf8' });
    expect(r.stderr).toBe('');
    const lines = r.stdout.trim().split('\n');
    expect(lines.slice(0, -1)).toEqual([0, 1, 2].map((g) => expect.stringMatching(new RegExp(`^generation ${g}: elite -?\\d+\\.\\d$`))));
    expect(lines.at(-1)).toBe('true'); // the replay of the elite scored what the run recorded
  });

  itWith(['typescript'], 'has TypeScript declarations: a --strict consumer compiles, and a wrong call is a type error', () => {
    const tsc = TSC;
    const options = ['--strict', '--noEmit', '--target', 'es2022', '--module', 'nodenext', '--moduleResolution', 'nodenext',
      '--types', 'node', '--typeRoots', join(ROOT, 'node_modules', '@types')];
    writeFileSync(join(project, 'good.ts'), `
      import { evolve, simulate, validateSkeleton, loadPreset, runEvolution, prepareRun, SkeletonError, type SkeletonModel } from 'skelevo';
      import { createEngine } from 'skelevo/adapters/box2d-wasm';
      import { createEngine as createBrowserEngine } from 'skelevo/adapters/box2d-wasm-browser';
      import { createGeneticAlgorithm, createRandom } from 'skelevo/core';
      const inPage: (options?: { base?: string | URL }) => Promise<unknown> = createBrowserEngine;
      const model: SkeletonModel = validateSkeleton(loadPreset('mudfish').document, { file: 'm.json' });
      const engine = await createEngine();
      const run = await evolve({ model, engine, config: { seed: 2, generations: 3 } });
      const completed: number = run.generations;
      const best: number | undefined = run.elite?.fitness.total;
      const result = simulate(engine, model, run.elite!.chromosome, { recordEvery: 2 });
      const steps: number = result.steps;
      const onDisk = await runEvolution({ run: await prepareRun({ model, engine: 'box2d-wasm', outDir: 'typed', config: { generations: 2 } }) });
      const file: string = onDisk.files.elite;
      const ga = createGeneticAlgorithm({ jointCount: model.joints.length, random: createRandom(3) });
      ga.tell(ga.ask().map(() => 0));
      try { validateSkeleton({}); } catch (e) { if (e instanceof SkeletonError) console.log(e.path, e.exitCode); }
      console.log(completed, best, steps, file, inPage);
    `);
    const good = spawnSync(process.execPath, [tsc, ...options, 'good.ts'], { cwd: project, encoding: 'utf8' });
    expect(good.stdout + good.stderr).toBe('');
    expect(good.status).toBe(0);
    writeFileSync(join(project, 'bad.ts'), `
      import { evolve, loadPreset } from 'skelevo';
      await evolve({ model: loadPreset('mudfish'), config: { generations: '3' } });
    `);
    // Optional dependencies may be missing (node-canvas without the cairo
    // headers): the declarations must not need their types.
    const declarations = spawnSync('grep', ['-rlE', 'from "(canvas|planck)"|import\\("(canvas|planck)"\\)', join(project, 'node_modules', 'skelevo', 'types')], { encoding: 'utf8' });
    expect(declarations.stdout).toBe('');
    const bad = spawnSync(process.execPath, [tsc, ...options, 'bad.ts'], { cwd: project, encoding: 'utf8' });
    expect(bad.status).not.toBe(0);
    // evolve() has two overloads (an elite or not: see RunSummary), so the error is that neither matches, and why
    expect(bad.stdout).toMatch(/^bad\.ts\(3,\d+\): error TS2769: No overload matches this call\./m);
    expect(bad.stdout).toMatch(/^ +Type 'string' is not assignable to type 'number'\.$/m);
  });

  itWith(['typescript'], "compiles the README's example with its tsconfig.json in projects made by npm init -y, CommonJS and ES module, and runs what tsc wrote", () => {
    const [tsconfig] = fencedBlocks(ROOT_URL, 'README.md', 'json').filter((b) => /"compilerOptions"/.test(b));
    expect(tsconfig).toBeTruthy();
    const example = readRunnableBlocks(ROOT_URL, 'README.md').find((b) => b.lang === 'js' && /from 'skelevo'/.test(b.body.join('\n')));
    const [dynamic] = fencedBlocks(ROOT_URL, 'docs/library.md', 'ts');
    /** A project as a user starts one, inside `project` so that Node and tsc find the installed skelevo one folder up. */
    const fresh = (type) => {
      const dir = join(project, `fresh-${type}`);
      mkdirSync(dir);
      execFileSync(NPM, ['init', '-y'], { cwd: dir, stdio: 'pipe' });
      if (type === 'module') execFileSync(NPM, ['pkg', 'set', 'type=module'], { cwd: dir, stdio: 'pipe' });
      // npm 11's npm init -y writes "type": "commonjs"; older ones write none, which means the same
      expect(JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8')).type ?? 'commonjs').toBe(type);
      writeFileSync(join(dir, 'tsconfig.json'), tsconfig);
      return dir;
    };
    const compile = (dir) => spawnSync(process.execPath, [TSC, '-p', '.'], { cwd: dir, encoding: 'utf8' });
    const run = (dir, file) => spawnSync(process.execPath, [file], { cwd: dir, encoding: 'utf8' });
    const kinds = {
      // where package.json says "module", the example as example.ts
      module: { 'example.ts': example.body.join('\n') },
      // where it says "commonjs": as example.mts, and docs/library.md's CommonJS .ts with import()
      commonjs: { 'example.mts': example.body.join('\n'), 'dynamic.ts': dynamic },
    };
    for (const [type, sources] of Object.entries(kinds)) {
      const dir = fresh(type);
      for (const [file, source] of Object.entries(sources)) writeFileSync(join(dir, file), `${scriptForTest(source, 3)}\n`);
      const built = compile(dir);
      expect([type, built.stdout + built.stderr]).toEqual([type, '']);
      expect(built.status).toBe(0);
      for (const file of Object.keys(sources)) {
        const out = file.replace(/\.mts$/, '.mjs').replace(/\.ts$/, '.js');
        const r = run(dir, out);
        expect([type, out, r.stderr]).toEqual([type, out, '']);
        expect(r.stdout.trim().split('\n').at(-1)).toBe('true'); // the replay scored what the run recorded
      }
    }
  });

  it('serves the studio page, its scripts and its API', async () => {
    const child = spawn(process.execPath, [join(project, 'node_modules', 'skelevo', 'bin', 'skelevo.js'), 'studio', '--port', '0'], { cwd: project, stdio: ['ignore', 'pipe', 'pipe'] });
    try {
      const url = await new Promise((resolve, reject) => {
        let out = '';
        child.stdout.on('data', (d) => { out += d; const m = /on (http:\/\/\S+)/.exec(out); if (m) resolve(m[1]); });
        child.on('exit', (code) => reject(new Error(`studio exited with ${code}`)));
      });
      const page = await get(url);
      expect(page.status).toBe(200);
      expect(page.body).toMatch(/<title>skelevo studio<\/title>/);
      for (const path of ['studio/app.js', 'studio/style.css', 'vendor/chart.umd.js', 'lib/core.js', 'lib/render/draw.js']) {
        const r = await get(new URL(path, url));
        expect([path, r.status]).toEqual([path, 200]);
      }
      const presets = JSON.parse((await get(new URL('api/presets', url))).body);
      expect(presets.map((p) => p.name)).toEqual(['chain', 'human', 'mudfish', 'snake', 'spider', 'strider']);
    } finally {
      child.kill('SIGTERM');
    }
  });
});
