import { describe, it, expect } from 'vitest';
import { mkdtempSync, writeFileSync, readdirSync, readFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readJsonFile, writeJsonAtomic } from '../../../lib/node/io/files.js';
import { FileFormatError } from '../../../lib/support/errors.js';

const dir = () => mkdtempSync(join(tmpdir(), 'skelevo-files-'));

describe('files', () => {
  it('names a missing file, a directory, and where JSON broke', () => {
    const d = dir();
    expect(() => readJsonFile(join(d, 'nope.json'))).toThrow(FileFormatError);
    expect(String(catchErr(() => readJsonFile(join(d, 'nope.json'))))).toBe(`${join(d, 'nope.json')}: no such file`);
    mkdirSync(join(d, 'sub'));
    expect(String(catchErr(() => readJsonFile(join(d, 'sub'))))).toMatch(/sub: is a directory/);
    writeFileSync(join(d, 'bad.json'), '{\n  "a": 1,\n  "b": oops\n}');
    expect(String(catchErr(() => readJsonFile(join(d, 'bad.json'))))).toBe(`${join(d, 'bad.json')}: not valid JSON at line 3, column 8 (near ": 1,\\n  \\"b\\": oops\\n}")`);
  });

  it('writes atomically, leaving no temporary file behind, and replaces the old content whole', () => {
    const d = dir();
    const f = join(d, 'elite.json');
    writeJsonAtomic(f, { a: 1 });
    writeJsonAtomic(f, { a: 2 });
    expect(JSON.parse(readFileSync(f, 'utf8'))).toEqual({ a: 2 });
    expect(readdirSync(d)).toEqual(['elite.json']);
  });

  it('keeps the old file when the new content cannot be written', () => {
    const d = dir();
    const f = join(d, 'elite.json');
    writeJsonAtomic(f, { a: 1 });
    const cyclic = {}; cyclic.self = cyclic;
    expect(() => writeJsonAtomic(f, cyclic)).toThrow();
    expect(JSON.parse(readFileSync(f, 'utf8'))).toEqual({ a: 1 });
    expect(readdirSync(d)).toEqual(['elite.json']);
  });
});

function catchErr(fn) {
  try { fn(); } catch (e) { return e; }
  throw new Error('expected an error');
}
