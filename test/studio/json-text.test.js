// JSON a user hands the page (studio/json-text.js), in Node: a value nested
// past the limit is refused from its text, before the parse builds it and
// before the stringify or clone after it could overflow the stack; a file
// too large, before it is read; each in one line naming whose limit it is.
import { describe, it, expect } from 'vitest';
import { parseJsonText, readJsonFile, sizeProblem } from '../../studio/json-text.js';
import { LIBRARY_LIMITS, limitsFor } from '../../lib/support/limits.js';

const STUDIO = limitsFor('studio');
const nested = (levels) => `{"bones":${'['.repeat(levels - 1)}${']'.repeat(levels - 1)}}`;

describe('JSON from a user', () => {
  it('reads JSON within the limits as JSON.parse does, and says the parser\'s words for text that is not JSON', () => {
    const text = JSON.stringify({ version: 1, bones: [{ id: 'torso', from: [0, 1], to: [1, 1], width: 0.1 }] });
    expect(parseJsonText(text, LIBRARY_LIMITS)).toEqual({ value: JSON.parse(text) });
    // exactly at the limit is read
    expect(parseJsonText(nested(LIBRARY_LIMITS.jsonDepth), LIBRARY_LIMITS)).toHaveProperty('value');
    const bad = parseJsonText('{"version": 1,', LIBRARY_LIMITS);
    expect(bad).toMatchObject({ problem: expect.stringMatching(/^not valid JSON: /), syntax: expect.any(String) });
  });

  it('refuses a value nested one level past the limit, and a million levels deep, in one line', () => {
    const line = `nests arrays and objects more than ${LIBRARY_LIMITS.jsonDepth} deep (skelevo's limit): skelevo writes none so deep`;
    expect(parseJsonText(nested(LIBRARY_LIMITS.jsonDepth + 1), LIBRARY_LIMITS)).toEqual({ problem: line });
    const deep = parseJsonText(nested(1_000_000), LIBRARY_LIMITS);
    expect(deep).toEqual({ problem: line });
    // brackets inside strings are no nesting
    expect(parseJsonText(JSON.stringify({ name: '['.repeat(1000) }), LIBRARY_LIMITS)).toHaveProperty('value');
    expect(parseJsonText(nested(STUDIO.jsonDepth + 1), STUDIO)).toEqual({ problem: expect.stringContaining("(the studio's limit)") });
  });

  it('refuses a file larger than a document before reading it, and reads one as its text', async () => {
    const big = new Blob([new Uint8Array(STUDIO.documentBytes + 1)]);
    expect(sizeProblem(big, STUDIO)).toBe("is 2,097,153 bytes, more than a document may be (2 MiB, the studio's limit)");
    expect(await readJsonFile(big, STUDIO)).toEqual({ problem: sizeProblem(big, STUDIO) });
    expect(sizeProblem(new Blob([new Uint8Array(STUDIO.documentBytes)]), STUDIO)).toBeNull();
    expect(await readJsonFile(new Blob(['{"a": [1]}']), STUDIO)).toEqual({ value: { a: [1] } });
    expect(await readJsonFile(new Blob([nested(100)]), STUDIO)).toEqual({ problem: expect.stringMatching(/^nests arrays and objects more than 64 deep/) });
  });
});
