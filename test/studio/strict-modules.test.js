// The page's modules are all under tsc --strict (tsconfig.studio.json, which
// test/types.test.js runs): each says so on its first line, so that a module
// copied elsewhere (the static site, a user's page) stays checked, and none
// opts out of a check.
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

const STUDIO = fileURLToPath(new URL('../../studio/', import.meta.url));

const modules = () => readdirSync(STUDIO, { recursive: true, encoding: 'utf8' })
  .filter((f) => f.endsWith('.js')).map((f) => f.split('\\').join('/')).sort();

describe("the studio's modules under --strict", () => {
  it('are every module, each saying so on its first line', () => {
    const loose = modules().filter((f) => readFileSync(join(STUDIO, f), 'utf8').split('\n', 1)[0] !== '// @ts-check');
    expect(loose).toEqual([]);
  });

  it('opt out of no check: no @ts-nocheck or @ts-ignore anywhere in the page', () => {
    const hiding = modules().filter((f) => /@ts-(nocheck|ignore|expect-error)/.test(readFileSync(join(STUDIO, f), 'utf8')));
    expect(hiding).toEqual([]);
  });
});

describe("the studio's components", () => {
  // Each component is created on a root and reaches its elements through
  // within(root) (studio/dom.js): only app.js, which finds the panels and
  // connects them, may look an element up in the whole page.
  it('reach no element by page-wide id, but in app.js', () => {
    const pageWide = /\bbyId(Of)?\(|document\.(getElementById|querySelector(All)?)\(/;
    const reaching = modules().filter((f) => f !== 'dom.js' && f !== 'app.js')
      .filter((f) => pageWide.test(readFileSync(join(STUDIO, f), 'utf8')));
    expect(reaching).toEqual([]);
  });
});
