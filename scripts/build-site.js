#!/usr/bin/env node
// npm run build:site -- --out DIR (default site/): the studio's page as a
// folder of static files that any static host serves (a GitHub Pages folder,
// `python3 -m http.server`, a CDN), where it evolves in the browser (the page
// is built with home "browser": studio/home.js). The folder has the repo's
// own layout (index.html, studio/, lib/, adapters/, vendor/), and every
// module imports by relative path, so the page works from any sub-path.
// It ships what the studio server serves the page and nothing more: lib/
// less lib/node/, lib/index.js and lib/internals.js (the browser-safe core), the browser
// adapter, box2d-wasm's glue, WASM and version, Chart.js, ml-matrix (CMA-ES's
// eigensolver), gifenc (the page's GIFs) and the presets. Every import of
// every module shipped is checked to resolve inside the folder, so a page
// that would fail on a static host fails here instead.
import { parseArgs } from 'node:util';
import { readFileSync, writeFileSync, mkdirSync, readdirSync, existsSync, rmSync, statSync, copyFileSync } from 'node:fs';
import { join, dirname, relative, resolve, sep, posix } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { listPresets, loadPreset } from '../lib/node/runs/presets.js';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const require = createRequire(import.meta.url);
const MARKER = '.skelevo-site';
/** The folder's budget (the issue's): more would be slow to open on a poor connection. */
export const SITE_BUDGET_BYTES = 5 * 1024 * 1024;

const walk = (dir) => readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(join(dir, e.name)) : [join(dir, e.name)]));

/** Files of the site: its path in the folder → where it comes from. */
function sources() {
  const files = new Map();
  const lib = join(ROOT, 'lib');
  for (const f of walk(lib)) {
    if (!f.endsWith('.js') || f.startsWith(join(lib, 'node') + sep) || ['index.js', 'internals.js'].includes(relative(lib, f))) continue;
    files.set(posix.join('lib', relative(lib, f).split(sep).join('/')), f);
  }
  for (const f of walk(join(ROOT, 'studio'))) {
    if (f.endsWith('index.html')) continue; // the site's own index.html is written below
    files.set(posix.join('studio', relative(join(ROOT, 'studio'), f).split(sep).join('/')), f);
  }
  for (const f of ['box2d-wasm-browser.js', 'shared/box2d-engine.js', 'shared/checks.js']) files.set(`adapters/${f}`, join(ROOT, 'adapters', f));
  const box2d = dirname(require.resolve('box2d-wasm/package.json'));
  files.set('vendor/box2d-wasm/Box2D.js', join(box2d, 'dist', 'es', 'Box2D.js'));
  files.set('vendor/box2d-wasm/Box2D.wasm', join(box2d, 'dist', 'es', 'Box2D.wasm'));
  files.set('vendor/box2d-wasm/package.json', join(box2d, 'package.json'));
  files.set('vendor/chart.umd.js', join(dirname(require.resolve('chart.js')), 'chart.umd.js'));
  files.set('vendor/ml-matrix.umd.js', join(dirname(require.resolve('ml-matrix')), 'matrix.umd.js'));
  // the GIF worker's encoder: gifenc's ES build, 9 KB (studio/local/gif-worker.js)
  files.set('vendor/gifenc.esm.js', join(dirname(require.resolve('gifenc/package.json')), 'dist', 'gifenc.esm.js'));
  return files;
}

/** Source text without comments (strings kept whole), so that JSDoc's import('…') types are not read as imports. */
const withoutComments = (s) => s.replace(/(["'`])(?:\\[\s\S]|(?!\1)[^\\])*\1|\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (m, q) => (q ? m : ' '));

/** Every module specifier a module names, and every URL it makes from its own (new URL('…', import.meta.url)). */
export function specifiersOf(source) {
  const code = withoutComments(source);
  const out = [];
  // static imports and re-exports start a line in this code base; dynamic ones and module URLs may be anywhere
  for (const re of [/^\s*(?:import|export)\s[^;'"`]*?from\s*['"]([^'"]+)['"]/gm, /^\s*import\s*['"]([^'"]+)['"]/gm, /\bimport\s*\(\s*['"]([^'"]+)['"]\s*\)/g, /new URL\(\s*['"]([^'"]+)['"]\s*,\s*import\.meta\.url\s*\)/g]) {
    for (const m of code.matchAll(re)) out.push(m[1]);
  }
  return out;
}

/**
 * @param {Map<string, string>} files  site path → source file
 * @returns {string[]}  what would break on a static host
 */
export function brokenImports(files, read = (f) => readFileSync(f, 'utf8')) {
  const problems = [];
  for (const [path, src] of files) {
    if (!path.endsWith('.js') || path.startsWith('vendor/')) continue;
    for (const spec of specifiersOf(read(src))) {
      if (!spec.startsWith('./') && !spec.startsWith('../')) {
        problems.push(`${path}: imports "${spec}", which a static host cannot serve from a sub-path (a relative path is needed)`);
        continue;
      }
      const target = posix.normalize(posix.join(posix.dirname(path), spec.split('?')[0]));
      const folder = spec.endsWith('/') && [...files.keys()].some((p) => p.startsWith(target.endsWith('/') ? target : `${target}/`));
      if (!files.has(target) && !folder && target !== 'presets.json') problems.push(`${path}: "${spec}" is not in the site (${target})`);
    }
  }
  return problems;
}

/** The page's HTML with its home set: the static page runs everything itself and says so. */
function siteHtml() {
  const html = readFileSync(join(ROOT, 'studio', 'index.html'), 'utf8');
  const flag = '<meta name="skelevo-home" content="browser">';
  if (!html.includes('<meta charset="utf-8">')) throw new Error('studio/index.html: no <meta charset="utf-8"> to put the home flag after');
  return html.replace('<meta charset="utf-8">', `<meta charset="utf-8">\n${flag}`);
}

/**
 * @param {{ out?: string }} [options]
 * @returns {{ out: string, files: number, bytes: number }}
 */
export function buildSite({ out = join(ROOT, 'site') } = {}) {
  const dir = resolve(out);
  if (existsSync(dir) && readdirSync(dir).length && !existsSync(join(dir, MARKER))) {
    throw new Error(`--out ${out}: a folder that holds files and is not a site this script built (no ${MARKER}): choose an empty or new folder`);
  }
  const files = sources();
  const problems = brokenImports(files);
  if (problems.length) throw new Error(`the page would not load from a static host:\n  ${problems.join('\n  ')}`);
  rmSync(dir, { recursive: true, force: true });
  let bytes = 0;
  const write = (path, text) => {
    mkdirSync(dirname(join(dir, path)), { recursive: true });
    writeFileSync(join(dir, path), text);
    bytes += Buffer.byteLength(text);
  };
  for (const [path, src] of files) {
    mkdirSync(dirname(join(dir, path)), { recursive: true });
    copyFileSync(src, join(dir, path));
    bytes += statSync(src).size;
  }
  write('index.html', siteHtml());
  write('presets.json', JSON.stringify(listPresets().map((name) => ({ name, skeleton: loadPreset(name).document }))));
  // GitHub Pages runs Jekyll on a folder unless told not to
  write('.nojekyll', '');
  write(MARKER, `${JSON.stringify({ kind: 'skelevo-site', built: 'npm run build:site' })}\n`);
  if (bytes > SITE_BUDGET_BYTES) throw new Error(`the site is ${(bytes / 1024 / 1024).toFixed(2)} MiB, over its ${SITE_BUDGET_BYTES / 1024 / 1024} MiB budget`);
  return { out: dir, files: files.size + 4, bytes };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  try {
    const { values } = parseArgs({ options: { out: { type: 'string' } }, strict: true });
    const r = buildSite({ out: values.out });
    process.stdout.write(`wrote ${r.files} files (${(r.bytes / 1024 / 1024).toFixed(2)} MiB) to ${r.out}\nserve it with: python3 -m http.server -d ${relative(process.cwd(), r.out) || '.'} 8000\n`);
  } catch (e) {
    process.stderr.write(`build:site: ${e.message}\n`);
    process.exitCode = 1;
  }
}
