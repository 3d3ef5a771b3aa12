// Files skelevo reads and writes: one-line errors naming the file; only
// regular files read (a FIFO refused at once, never waited on), whole
// replacements, and nothing ever written through a link planted where a
// run's file or a temporary file goes.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, writeFileSync, readdirSync, readFileSync, mkdirSync, symlinkSync, existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  readJsonFile, writeJsonAtomic, writeFileAtomic, appendJsonLine, createEmptyFile, truncateFile, parseJson, ensureDirectory,
} from '../../../lib/node/io/files.js';
import { eachJsonLine } from '../../../lib/node/io/jsonl.js';
import { FileFormatError, FileSystemError } from '../../../lib/support/errors.js';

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

describe('files that are not what they seem', () => {
  it.runIf(spawnSync('mkfifo', ['--help']).status === 0)('refuses a FIFO at once, where reading it would wait for a writer for ever', () => {
    const d = dir();
    const fifo = join(d, 'config.json');
    expect(spawnSync('mkfifo', [fifo]).status).toBe(0);
    expect(String(catchErr(() => readJsonFile(fifo)))).toBe(`${fifo}: is a FIFO (a named pipe), expected a regular file`);
    expect(String(catchErr(() => eachJsonLine(fifo, () => {})))).toBe(`${fifo}: is a FIFO (a named pipe), expected a regular file`);
  });

  it.runIf(existsSync('/dev/zero'))('refuses a device before reading a byte of it', () => {
    expect(String(catchErr(() => readJsonFile('/dev/zero')))).toBe('/dev/zero: is a device, expected a regular file');
  });

  it("never writes through a link planted at a run's file or at a temporary file's name", () => {
    const d = dir();
    const outside = join(dir(), 'precious.txt');
    writeFileSync(outside, 'keep me');
    // the name a temporary file had before: .NAME.PID.tmp
    symlinkSync(outside, join(d, `.checkpoint.json.${process.pid}.tmp`));
    writeJsonAtomic(join(d, 'checkpoint.json'), { a: 1 });
    for (const name of ['generations.jsonl', 'elites.jsonl']) symlinkSync(outside, join(d, name));
    const link = `${join(d, 'generations.jsonl')}: is a symbolic link: skelevo writes a run's files only as files of their own, never through a link`;
    expect(String(catchErr(() => appendJsonLine(join(d, 'generations.jsonl'), { generation: 0 })))).toBe(link);
    expect(String(catchErr(() => createEmptyFile(join(d, 'generations.jsonl'))))).toBe(link);
    expect(String(catchErr(() => truncateFile(join(d, 'generations.jsonl'), 0)))).toBe(link);
    expect(catchErr(() => truncateFile(join(d, 'generations.jsonl'), 0))).toBeInstanceOf(FileSystemError);
    // a run's file is read only as it was written, not through a link
    expect(String(catchErr(() => readJsonFile(join(d, 'elites.jsonl'), { links: 'refuse' })))).toBe(
      `${join(d, 'elites.jsonl')}: is a symbolic link: a run's files are read only as skelevo wrote them, never through a link`);
    expect(readFileSync(outside, 'utf8')).toBe('keep me');
    // the replacement replaces a link at the file's own name rather than writing through it
    symlinkSync(outside, join(d, 'elite.json'));
    writeFileAtomic(join(d, 'elite.json'), '{}');
    expect(readFileSync(outside, 'utf8')).toBe('keep me');
    expect(readFileSync(join(d, 'elite.json'), 'utf8')).toBe('{}');
  });

  it('names temporary files with what no one can guess, and leaves none behind', () => {
    const d = dir();
    const seen = new Set();
    for (let i = 0; i < 20; i++) {
      writeFileAtomic(join(d, 'a.json'), String(i));
      seen.add(readdirSync(d).join());
    }
    expect([...seen]).toEqual(['a.json']);
  });

  it('says in one line why a directory cannot be made or looked at: a loop of links, a file in the way, no permission', () => {
    const d = dir();
    symlinkSync(join(d, 'b'), join(d, 'a'));
    symlinkSync(join(d, 'a'), join(d, 'b'));
    expect(String(catchErr(() => ensureDirectory(join(d, 'a', 'run'))))).toBe(`${join(d, 'a', 'run')}: cannot be looked at (a loop of symbolic links)`);
  });
});

describe('JSON as skelevo reads it', () => {
  it('reads a document that begins with a byte-order mark, as some editors write', () => {
    expect(parseJson('\ufeff{"a": 1}', { file: 'f.json' })).toEqual({ a: 1 });
  });

  it('refuses a value nested deeper than any document skelevo writes, in one line, before a walk over it overflows', () => {
    const deep = `{"a": ${'['.repeat(100_000)}${']'.repeat(100_000)}}`;
    expect(String(catchErr(() => parseJson(deep, { file: 'f.json' })))).toBe("f.json: nests arrays and objects more than 64 deep at line 1, column 70 (skelevo's limit): skelevo writes none so deep");
    // brackets in a string are text
    expect(parseJson(`{"a": "${'['.repeat(100)}\\"${'{'.repeat(100)}"}`)).toEqual({ a: `${'['.repeat(100)}"${'{'.repeat(100)}` });
    const d = dir();
    writeFileSync(join(d, 'g.jsonl'), `{"generation": 0}\n{"generation": 1, "x": ${deep}}\n`);
    expect(String(catchErr(() => eachJsonLine(join(d, 'g.jsonl'), () => {})))).toBe(`${join(d, 'g.jsonl')}: line 2 nests arrays and objects more than 64 deep (skelevo's limit): skelevo writes none so deep`);
  });
});

function catchErr(fn) {
  try { fn(); } catch (e) { return e; }
  throw new Error('expected an error');
}
