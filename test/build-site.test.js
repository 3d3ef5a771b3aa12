// npm run build:site: the folder it writes, and what it refuses to write.
// The page's behaviour in that folder is test/studio/static-site.test.js's.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { buildSite, brokenImports, specifiersOf, SITE_BUDGET_BYTES } from '../scripts/build-site.js';

describe('build:site', () => {
  it('writes the page with its home flag, the browser-safe core, the engine files and the presets, within its budget', () => {
    const out = join(mkdtempSync(join(tmpdir(), 'skelevo-build-site-')), 'site');
    const r = buildSite({ out });
    expect(r.bytes).toBeLessThan(SITE_BUDGET_BYTES);
    expect(readFileSync(join(out, 'index.html'), 'utf8')).toMatch(/<meta name="skelevo-home" content="browser">/);
    for (const f of ['lib/core.js', 'studio/app.js', 'studio/local/evaluation-worker.js', 'adapters/box2d-wasm-browser.js', 'vendor/box2d-wasm/Box2D.wasm', 'vendor/chart.umd.js', '.nojekyll']) {
      expect(existsSync(join(out, f)), f).toBe(true);
    }
    // nothing of Node's side
    expect(existsSync(join(out, 'lib/node'))).toBe(false);
    expect(existsSync(join(out, 'lib/index.js'))).toBe(false);
    expect(existsSync(join(out, 'lib/internals.js'))).toBe(false);
    const presets = JSON.parse(readFileSync(join(out, 'presets.json'), 'utf8'));
    expect(presets.map((p) => p.name)).toContain('mudfish');
    // built again over itself: a site it built is replaced
    expect(() => buildSite({ out })).not.toThrow();
  });

  it('refuses a folder of the user\'s own', () => {
    const out = mkdtempSync(join(tmpdir(), 'skelevo-build-site-'));
    writeFileSync(join(out, 'notes.txt'), 'mine');
    expect(() => buildSite({ out })).toThrow(/is not a site this script built/);
    expect(readFileSync(join(out, 'notes.txt'), 'utf8')).toBe('mine');
  });

  it('names every import a static host could not serve: absolute, bare, or outside the folder', () => {
    const src = {
      'studio/a.js': "import { x } from '/studio/b.js';\nimport y from 'chart.js';\nexport { z } from '../lib/missing.js';\n// import { no } from '/in/a/comment.js';\nconst w = new Worker(new URL('./b.js', import.meta.url));\n",
      'studio/b.js': "import { x } from './a.js';\n",
    };
    const files = new Map(Object.keys(src).map((k) => [k, k]));
    const problems = brokenImports(files, (k) => src[k]);
    expect(problems).toEqual([
      'studio/a.js: imports "/studio/b.js", which a static host cannot serve from a sub-path (a relative path is needed)',
      'studio/a.js: imports "chart.js", which a static host cannot serve from a sub-path (a relative path is needed)',
      'studio/a.js: "../lib/missing.js" is not in the site (lib/missing.js)',
    ]);
    expect(specifiersOf(src['studio/a.js'])).toContain('./b.js');
  });
});
