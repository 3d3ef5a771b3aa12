// The corpus of hand-written malformed files in test/fixtures/invalid/: each must
// produce exactly its one-line error (test/fixtures/invalid/expected-errors.json).
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';
import { validateFile } from '../../../lib/node/documents/validate.js';
import { SkelevoError } from '../../../lib/support/errors.js';

const DIR = fileURLToPath(new URL('../../fixtures/invalid/', import.meta.url));
const EXPECTED = JSON.parse(readFileSync(join(DIR, 'expected-errors.json'), 'utf8'));
const FILES = readdirSync(DIR).filter((f) => f !== 'expected-errors.json').sort();

describe('malformed files', () => {
  it('has an expected error for every file in the corpus, and a file for every expected error', () => {
    expect(Object.keys(EXPECTED).sort()).toEqual(FILES);
  });

  it.each(FILES)('%s is rejected with its exact error', (name) => {
    let error;
    try { validateFile(join(DIR, name)); } catch (e) { error = e; }
    expect(error).toBeInstanceOf(SkelevoError);
    expect(String(error)).toBe(`${join(DIR, name)}: ${EXPECTED[name]}`);
  });

  it('skelevo validate prints that line and exits 2', () => {
    const r = spawnSync(process.execPath, [fileURLToPath(new URL('../../../bin/skelevo.js', import.meta.url)), 'validate', 'test/fixtures/invalid/misspelled-field.json'],
      { cwd: fileURLToPath(new URL('../../..', import.meta.url)), encoding: 'utf8' });
    expect(r.status).toBe(2);
    expect(r.stderr).toBe(`skelevo: test/fixtures/invalid/misspelled-field.json: ${EXPECTED['misspelled-field.json']}\n`);
  });
});
