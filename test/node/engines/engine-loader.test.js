// Which engines loadEngine imports: built-in names, file paths and file: URLs
// only. Any other URL (data:, http:, node:, …) would run code that nobody
// installed, so it is refused with one line before anything is imported.
import { describe, it, expect } from 'vitest';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { relative } from 'node:path';
import { loadEngine, adapterSpecifier, BUILTIN_ADAPTERS } from '../../../lib/node/engines/engine-loader.js';

const FAULTY = fileURLToPath(new URL('../../fixtures/faulty-adapter.js', import.meta.url));

describe('engine loader', () => {
  it.each([
    ['data:text/javascript,globalThis.skelevoDataImported = true; export const name = "x"; export async function createEngine() {}', 'data'],
    ['DATA:text/javascript,globalThis.skelevoDataImported = true;', 'data'],
    ['http://127.0.0.1:1/adapter.js', 'http'],
    ['https://example.invalid/adapter.js', 'https'],
    ['node:fs', 'node'],
    ['blob:nodedata:1234', 'blob'],
  ])('refuses %s with a one-line ConfigError (bad input, exit 2), importing nothing', async (spec, scheme) => {
    const e = await loadEngine(spec).catch((x) => x);
    expect(e.name).toBe('ConfigError');
    expect(e.exitCode).toBe(2);
    expect(e.path).toBe('engine');
    expect(String(e)).toMatch(new RegExp(`^engine: refusing engine ".{1,60}": a ${scheme}: URL is not a local file \\(give a built-in name, a file path or a file: URL\\)$`));
    expect(String(e)).not.toContain('\n');
    expect(globalThis.skelevoDataImported).toBeUndefined();
    expect(() => adapterSpecifier(spec)).toThrow(/refusing engine/);
  });

  it('accepts built-in names, relative and absolute paths and file: URLs, and records the adapter name', async () => {
    expect(adapterSpecifier('box2d-wasm')).toBe(BUILTIN_ADAPTERS['box2d-wasm']);
    const url = pathToFileURL(FAULTY).href;
    for (const spec of [FAULTY, relative(process.cwd(), FAULTY), `./${relative(process.cwd(), FAULTY)}`, url]) expect(adapterSpecifier(spec)).toBe(url);
    const engine = await loadEngine(url);
    // the fixture wraps box2d-wasm: its engine keeps box2d-wasm's identity, its adapter has a name of its own
    expect([engine.adapter, engine.name, engine.specifier]).toEqual(['faulty', 'box2d-wasm', url]);
    expect((await loadEngine('box2d-wasm')).adapter).toBe('box2d-wasm');
  });

  it('names an unknown engine without echoing a long spec', () => {
    expect(() => adapterSpecifier('no-such-engine')).toThrow(/^unknown engine "no-such-engine" \(built in: box2d-wasm, planck;/);
    expect(() => adapterSpecifier('')).toThrow(/expected an engine name or a module path/);
  });
});
