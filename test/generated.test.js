// The generated modules of lib/generated/ (scripts/build-validators.js): they
// must be what the script makes from today's schemas and package.json, and
// the compiled validators must judge documents exactly as ajv compiling the
// schemas at run time does, error objects included, since the messages users
// read are built from those objects.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import Ajv from 'ajv';
import fc from 'fast-check';
import { generatedFiles, loadSchemas, GENERATED_DIR } from '../scripts/build-validators.js';
import * as generated from '../lib/generated/validators.js';
import { VERSION } from '../lib/support/version.js';
import { DEFAULT_CONFIG } from '../lib/run/config.js';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const read = (...p) => JSON.parse(readFileSync(join(ROOT, ...p), 'utf8'));

describe('lib/generated/', () => {
  it('is up to date with the registries, schemas/*.json and package.json (npm run build:validators regenerates it)', () => {
    const files = generatedFiles();
    expect(readdirSync(GENERATED_DIR).map((f) => join(GENERATED_DIR, f)).sort()).toEqual(Object.keys(files).filter((f) => f.startsWith(GENERATED_DIR)).sort());
    for (const [file, text] of Object.entries(files)) {
      expect(readFileSync(file, 'utf8') === text, `${file} is out of date: run npm run build:validators`).toBe(true);
    }
  });

  it('VERSION is package.json\'s version', () => {
    expect(VERSION).toBe(read('package.json').version);
  });
});

// Documents of every kind that pass their schema; the property below breaks them.
const skeleton = read('fixtures', 'human.json');
const config = JSON.parse(JSON.stringify(DEFAULT_CONFIG));
const engine = { name: 'box2d-wasm', version: '7.0.0' };
const individual = { chromosome: [0.5, 1, 2], fitness: 12.5, generation: 0, details: {} };
const VALID = {
  skeleton,
  config,
  engine,
  elite: { version: 1, skeleton, chromosome: [1, 2, 3], fitness: { total: 1, distance: 2, backtrack: 0, headContact: 0, time: -1 },
    goalReached: false, steps: 10, generation: 3, seed: 1, config, engine, skelevo: VERSION },
  checkpoint: { version: 1, kind: 'skelevo-checkpoint', skelevo: VERSION, engine, skeleton, config, generationsWritten: 2,
    state: { generation: 2, population: [individual], best: [individual], random: [1, 2, 3, 4] } },
};

/** Every path into a document, the root's children first. */
function paths(v, prefix = []) {
  if (v === null || typeof v !== 'object') return [];
  return Object.keys(v).flatMap((k) => [[...prefix, k], ...paths(v[k], [...prefix, k])]);
}

const junk = fc.oneof(fc.anything(), fc.constantFrom(null, '', 'x', 0, -1, 0.5, 1e308, true, [], {}, [1, 2], [1, 2, 3]));

/** A valid document with one field replaced, deleted, misspelt or joined by an unknown one, or a random value. */
const broken = (doc) => fc.oneof(
  fc.record({ at: fc.constantFrom(...paths(doc)), how: fc.constantFrom('delete', 'misspell', 'extra'), value: junk }),
  fc.record({ at: fc.constantFrom(...paths(doc)), how: fc.constant('set'), value: junk }),
  fc.record({ at: fc.constant([]), how: fc.constant('root'), value: junk }),
).map(({ at, how, value }) => {
  if (how === 'root') return value;
  const d = structuredClone(doc);
  const parent = at.slice(0, -1).reduce((o, k) => o[k], d);
  const key = at.at(-1);
  if (how === 'set') parent[key] = value;
  else if (how === 'delete') delete parent[key];
  else if (how === 'misspell') { parent[`${key.slice(1)}${key[0]}`] = parent[key]; delete parent[key]; }
  else parent[`${key}Extra`] = value;
  return d;
});

describe('the generated validators', () => {
  // the options lib/support/documents.js compiled with before the validators were generated
  const ajv = new Ajv({ allErrors: true, strict: true });
  const schemas = loadSchemas();
  for (const s of Object.values(schemas)) ajv.addSchema(s);

  it('export one validator per schema', () => {
    expect(Object.keys(generated).sort()).toEqual(Object.keys(schemas).sort());
  });

  it.each(Object.keys(VALID))('%s: the same verdict and the same errors as ajv at run time, on valid and broken documents', (kind) => {
    const runtime = ajv.getSchema(schemas[kind].$id);
    const compiled = generated[kind];
    expect(compiled(VALID[kind])).toBe(true);
    let rejected = 0;
    fc.assert(fc.property(broken(VALID[kind]), (doc) => {
      const verdict = compiled(doc);
      expect(verdict).toBe(runtime(doc));
      expect(compiled.errors).toEqual(runtime.errors);
      if (!verdict) rejected += 1;
    }), { numRuns: 400, seed: 5 });
    expect(rejected).toBeGreaterThan(200); // the breaks really break documents
  });
});
