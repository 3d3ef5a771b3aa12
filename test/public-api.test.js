// The public API is a decision written down: docs/library.md lists what
// `skelevo` and `skelevo/core` export, and the entries export exactly that, so
// that a name reaches users only when it is documented, and an internal move
// breaks no user. Everything else is in `skelevo/internals`, which also holds
// every public name, so that the CLI, the studio and the benchmarks may
// import from one entry.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import * as core from '../lib/core.js';
import * as index from '../lib/index.js';
import * as coreInternals from '../lib/core-internals.js';
import * as internals from '../lib/internals.js';
import * as nodeEvolve from '../lib/node/runs/evolve.js';

const LIBRARY = readFileSync(new URL('../docs/library.md', import.meta.url), 'utf8');
/** The names a `<!-- public: ENTRY … -->` list of docs/library.md shows in backticks. */
function listed(entry) {
  const at = LIBRARY.indexOf(`<!-- public: ${entry}`);
  expect(at, `docs/library.md has a public list for ${entry}`).toBeGreaterThan(-1);
  const list = LIBRARY.slice(at, LIBRARY.indexOf('<!-- /public -->', at));
  return [...new Set([...list.matchAll(/^- .*$/gm)].flatMap((line) => [...line[0].matchAll(/`(\w+)`/g)].map((m) => m[1])))].sort();
}

describe('the public API', () => {
  it('skelevo/core exports exactly the names docs/library.md lists for it', () => {
    expect(Object.keys(core).sort()).toEqual(listed('skelevo/core'));
  });

  it('skelevo exports all of skelevo/core and exactly the Node names docs/library.md lists', () => {
    const node = listed('skelevo (besides');
    expect(Object.keys(index).sort()).toEqual([...new Set([...listed('skelevo/core'), ...node])].sort());
    // Node's evolve, not the core's, under the same names
    expect(index.evolve).toBe(nodeEvolve.evolve);
    expect(index.evolveGenerations).toBe(nodeEvolve.evolveGenerations);
  });

  it('skelevo/internals holds every public name as skelevo exports it, and lib/core-internals.js every name of skelevo/core', () => {
    for (const [name, value] of Object.entries(index)) expect(internals[name], name).toBe(value);
    for (const [name, value] of Object.entries(core)) expect(coreInternals[name], name).toBe(value);
    expect(Object.keys(internals).length).toBeGreaterThan(Object.keys(index).length);
  });
});
