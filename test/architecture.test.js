// Structural rules of the code base, checked so that they stay true.
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const LIB = fileURLToPath(new URL('../lib/', import.meta.url));
const imports = (file) => [...readFileSync(file, 'utf8').matchAll(/(?:^|\n)\s*(?:import|export)[^'"]*?from\s+['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g)]
  .map((m) => m[1] ?? m[2]);
const walk = (dir) => readdirSync(dir, { withFileTypes: true })
  .flatMap((d) => (d.isDirectory() ? walk(join(dir, d.name)) : d.name.endsWith('.js') ? [join(dir, d.name)] : []));

describe('architecture', () => {
  it('nothing under lib/ imports a physics engine', () => {
    for (const f of walk(LIB)) {
      for (const spec of imports(f)) expect(spec, f).not.toMatch(/box2d|planck|adapters\//);
    }
  });

  it('the core (lib/ outside lib/node/) uses no Node built-ins, so it runs in a browser', () => {
    const core = walk(LIB).filter((f) => !f.includes(`${join(LIB, 'node')}`) && !f.endsWith('index.js'));
    expect(core.length).toBeGreaterThan(10);
    for (const f of core) {
      for (const spec of imports(f)) {
        expect(spec, f).not.toMatch(/^node:|^(fs|path|os|url|worker_threads|child_process)$/);
        expect(spec, f).not.toMatch(/\/node\//);
      }
    }
  });

  it('no Math.random in lib/: every random draw comes from an explicit source', () => {
    for (const f of walk(LIB)) expect(readFileSync(f, 'utf8'), f).not.toMatch(/Math\.random\s*\(/);
  });
});

describe('layout', () => {
  it('fixtures/ holds only the creatures users get: every file there is a valid preset skeleton', async () => {
    const { validateSkeleton } = await import('../lib/skeleton.js');
    const dir = fileURLToPath(new URL('../fixtures/', import.meta.url));
    const entries = readdirSync(dir, { withFileTypes: true });
    expect(entries.filter((e) => !e.isFile() || !e.name.endsWith('.json')).map((e) => e.name)).toEqual([]);
    for (const e of entries) validateSkeleton(JSON.parse(readFileSync(join(dir, e.name), 'utf8')), { file: e.name });
  });
});
