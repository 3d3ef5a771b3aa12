// Share links (studio/share-link.js) and the bounded inflate under them
// (studio/bounded-inflate.js), in Node, which has the page's streams: a
// link holds a creature, its settings and an elite, and reads back as the
// studio server would check them posted; whatever else a hash holds is
// refused in one line that says what is wrong with it, before it costs more
// than the studio's limit on a document.
import { describe, it, expect, beforeAll } from 'vitest';
import { deflateRawSync } from 'node:zlib';
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { SkelevoError } from '../../lib/core.js';
import { encodeShare, decodeShare, ShareLinkError, SHARE_PREFIX, MAX_LINK_CHARS, MAX_LINK_BYTES } from '../../studio/share-link.js';
import { boundedInflate } from '../../studio/bounded-inflate.js';

const b64url = (bytes) => Buffer.from(bytes).toString('base64url');
/** The hash of any text, deflated as a link's is. */
const hashOf = (text) => SHARE_PREFIX + b64url(deflateRawSync(Buffer.from(text)));
const share = (over = {}) => JSON.stringify({ kind: 'skelevo-share', version: 1, skeleton: loadPreset('mudfish').document, options: { generations: 3 }, ...over });
const refusal = async (hash) => {
  try { await decodeShare(hash); } catch (e) { return e; }
  throw new Error('not refused');
};

describe('a share link', () => {
  let elite;
  beforeAll(() => {
    elite = JSON.parse(readFileSync(new URL('../fixtures/elites/mudfish-natural.json', import.meta.url), 'utf8'));
  });

  it('reads back the creature, settings and elite it was made of, with the config the studio would run', async () => {
    const skeleton = loadPreset('mudfish').document;
    const hash = await encodeShare({ skeleton, options: { generations: 3, seed: 9 }, elite });
    expect(hash.startsWith(SHARE_PREFIX)).toBe(true);
    expect(hash.slice(SHARE_PREFIX.length)).toMatch(/^[A-Za-z0-9_-]+$/);
    const back = await decodeShare(hash);
    expect(back.skeleton).toEqual(skeleton);
    expect(back.options).toEqual({ generations: 3, seed: 9 });
    expect(back.config).toMatchObject({ generations: 3, seed: 9 });
    expect(back.model.name).toBe(skeleton.name);
    expect(back.elite).toEqual(elite);
  });

  it('without an elite reads back none', async () => {
    const back = await decodeShare(await encodeShare({ skeleton: loadPreset('mudfish').document, options: {} }));
    expect(back.elite).toBeNull();
  });

  it('is refused, in one line saying why, when it is not one of ours or is damaged', async () => {
    const cases = [
      ['#other=1.abc', /is not a skelevo link \(its hash does not start with #share=1\.\)/],
      [`${SHARE_PREFIX}a+b`, /base64url has none of/],
      // cut to a length no base64url text has: atob's own DOMException reached the page
      [`${SHARE_PREFIX}${b64url(deflateRawSync(Buffer.from(share()))).slice(0, 4 * 50 + 1)}`, /is damaged: its data was cut short/],
      [`${SHARE_PREFIX}${b64url(Buffer.from('not deflate at all'))}`, /is damaged: its data does not inflate/],
      [hashOf('\u00ff'.repeat(3)).replace(/.$/, ''), /is damaged/],
      [SHARE_PREFIX + b64url(deflateRawSync(Buffer.from([0xc3, 0x28]))), /is damaged: it is not UTF-8 text/],
      [hashOf('{"kind":'), /is damaged: it is not JSON/],
      [hashOf('[1, 2]'), /is not a skelevo share link \(no "kind": "skelevo-share"\)/],
      [hashOf(share({ version: 2 })), /is of version 2, which this page does not read \(it reads 1\)/],
      [hashOf(`${'['.repeat(200)}${']'.repeat(200)}`), /nests arrays and objects deeper than skelevo writes any/],
    ];
    for (const [hash, message] of cases) {
      const e = await refusal(hash);
      expect(e, hash.slice(0, 40)).toBeInstanceOf(ShareLinkError);
      expect(e).toBeInstanceOf(SkelevoError);
      expect(e.message).toMatch(message);
      expect(e.message).not.toMatch(/\n/);
    }
  });

  it("is refused with the studio's own message and path when what it holds is not a run the studio takes", async () => {
    const e = await refusal(hashOf(share({ options: { generations: -1 } })));
    expect(e).toBeInstanceOf(ShareLinkError);
    expect(e.message).toBe('holds a document the studio refuses: expected an integer in [1, 100000000], found -1');
    expect(e.path).toMatch(/generations/);
    const bones = await refusal(hashOf(share({ skeleton: { version: 1, bones: [] } })));
    expect(bones.message).toMatch(/holds a document the studio refuses/);
  });

  it('is refused before it is read when longer than a link may be, and refuses to be made that long', async () => {
    const e = await refusal(SHARE_PREFIX + 'A'.repeat(MAX_LINK_CHARS));
    expect(e.message).toMatch(new RegExp(`is ${MAX_LINK_CHARS + SHARE_PREFIX.length} characters long, more than a share link may be \\(${MAX_LINK_CHARS}\\)$`));
    // random text does not deflate: a skeleton holding enough of it makes a link too long to share
    const noise = Buffer.concat(Array.from({ length: MAX_LINK_CHARS / 32 }, (_, i) => createHash('sha256').update(String(i)).digest())).toString('base64');
    await expect(encodeShare({ skeleton: { ...loadPreset('mudfish').document, note: noise }, options: {} })).rejects.toThrow(/characters long, more than a link holds .*share the files instead/);
  });

  it("is refused as soon as it inflates past the studio's limit on a document (a deflate bomb)", async () => {
    const bomb = hashOf(' '.repeat(MAX_LINK_BYTES + 1));
    expect(bomb.length).toBeLessThan(MAX_LINK_CHARS);
    const e = await refusal(bomb);
    expect(e.message).toMatch(/inflates to more than \d+ MiB \(the studio's limit on a document\)/);
  });
});

describe('a bounded inflate', () => {
  const tooBig = () => new Error('too big');
  const damaged = (cause) => new Error('damaged', { cause });

  it('gives back exactly what was deflated, up to its bound included', async () => {
    const text = Buffer.from('x'.repeat(100_000) + 'end');
    const out = await boundedInflate(new Uint8Array(deflateRawSync(text)), text.length, tooBig, damaged);
    expect(Buffer.from(out).equals(text)).toBe(true);
  });

  it('stops at one byte past its bound, and says data that does not inflate is damaged', async () => {
    const data = new Uint8Array(deflateRawSync(Buffer.alloc(1001)));
    await expect(boundedInflate(data, 1000, tooBig, damaged)).rejects.toThrow('too big');
    await expect(boundedInflate(new Uint8Array([0xff, 0xff, 0xff]), 1000, tooBig, damaged)).rejects.toThrow('damaged');
  });
});
