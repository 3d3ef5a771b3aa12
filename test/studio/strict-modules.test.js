// The page's modules under tsc --strict (tsconfig.studio.json checks those
// whose first line is `// @ts-check`; test/types.test.js runs it). Every
// module is strict but the ones listed here, which tsconfig.studio-all.json
// still checks without --strict: the list only shrinks. A new module starts
// strict; a listed one made strict leaves the list.
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

const STUDIO = fileURLToPath(new URL('../../studio/', import.meta.url));

const NOT_YET_STRICT = [
  'fitness-chart.js', 'population-view.js', 'replay.js',
];

const modules = () => readdirSync(STUDIO, { recursive: true, encoding: 'utf8' })
  .filter((f) => f.endsWith('.js')).map((f) => f.split('\\').join('/')).sort();

describe("the studio's modules under --strict", () => {
  it('are every module but the listed ones, each strict one saying so on its first line', () => {
    const loose = modules().filter((f) => readFileSync(join(STUDIO, f), 'utf8').split('\n', 1)[0] !== '// @ts-check');
    expect(loose).toEqual([...NOT_YET_STRICT].sort());
  });

  it('opt out of no check: no @ts-nocheck or @ts-ignore anywhere in the page', () => {
    const hiding = modules().filter((f) => /@ts-(nocheck|ignore|expect-error)/.test(readFileSync(join(STUDIO, f), 'utf8')));
    expect(hiding).toEqual([]);
  });
});
