// @ts-check
// Share links: a run's creature and settings (and, if one is shown, an
// elite) in the page's URL, as deflated JSON in its hash (#share=1.…), so
// that the link opens the same run on any machine, and `skelevo evolve`
// with its settings gives the same elite. A link is read as a file is
// (docs/limits.md): its length, what it inflates to, how deep its JSON nests
// and every document in it are bounded by the studio's limits before any of
// it is used, so that a hostile link costs a line of text, never a hang.
import { STUDIO_LIMITS, checkRunRequest, parseStudioElite, SkelevoError } from '../lib/core-internals.js';
import { textDepthBeyond } from '../lib/support/json-depth.js';
import { boundedInflate } from './bounded-inflate.js';

export const SHARE_PREFIX = '#share=1.';
/** A link's longest hash: past 256 KiB browsers and chat programs cut URLs anyway. */
export const MAX_LINK_CHARS = 256 * 1024;
/** What a link may inflate to: a request body's bound, since a link is one. */
export const MAX_LINK_BYTES = STUDIO_LIMITS.documentBytes;

export class ShareLinkError extends SkelevoError {
  /** @param {string} message  @param {{ path?: string, cause?: unknown }} [o] */
  constructor(message, o = {}) { super(message, { file: 'share link', ...o }); }
}

const toBase64Url = (/** @type {Uint8Array} */ bytes) => {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};
/** @param {string} text */
function fromBase64Url(text) {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new ShareLinkError('is not a skelevo link: its data holds characters base64url has none of');
  // one character past a multiple of four is no whole byte: atob would throw a DOMException of its own words
  if (text.length % 4 === 1) throw new ShareLinkError('is damaged: its data was cut short (its length is one no base64url text has)');
  const bin = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4));
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

/**
 * The hash of a link to this creature and these settings (and elite).
 * @param {{ skeleton: unknown, options: object, elite?: unknown }} share
 */
export async function encodeShare({ skeleton, options, elite }) {
  const text = JSON.stringify({ kind: 'skelevo-share', version: 1, skeleton, options, ...(elite ? { elite } : {}) });
  const deflated = new Uint8Array(await new Response(new Blob([text]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer());
  const hash = SHARE_PREFIX + toBase64Url(deflated);
  if (hash.length > MAX_LINK_CHARS) throw new ShareLinkError(`would be ${hash.length} characters long, more than a link holds (${MAX_LINK_CHARS}): share the files instead`);
  return hash;
}

/**
 * A link's hash, read and checked: its skeleton, settings and elite, each as
 * the studio server would check them posted. Throws a ShareLinkError (one line).
 * @param {string} hash  location.hash
 * @returns {Promise<{ skeleton: any, options: any, model: any, config: any, elite: any | null }>}
 */
export async function decodeShare(hash) {
  if (!hash.startsWith(SHARE_PREFIX)) throw new ShareLinkError(`is not a skelevo link (its hash does not start with ${SHARE_PREFIX})`);
  if (hash.length > MAX_LINK_CHARS) throw new ShareLinkError(`is ${hash.length} characters long, more than a share link may be (${MAX_LINK_CHARS})`);
  const bytes = await boundedInflate(fromBase64Url(hash.slice(SHARE_PREFIX.length)), MAX_LINK_BYTES,
    () => new ShareLinkError(`inflates to more than ${MAX_LINK_BYTES / 1024 / 1024} MiB (the studio's limit on a document)`),
    (cause) => new ShareLinkError('is damaged: its data does not inflate (was it cut short?)', { cause }));
  let text;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new ShareLinkError('is damaged: it is not UTF-8 text');
  }
  if (textDepthBeyond(text, STUDIO_LIMITS.jsonDepth) >= 0) throw new ShareLinkError('nests arrays and objects deeper than skelevo writes any (its limit on JSON depth)');
  let doc;
  try {
    doc = JSON.parse(text);
  } catch {
    throw new ShareLinkError('is damaged: it is not JSON');
  }
  if (doc === null || typeof doc !== 'object' || doc.kind !== 'skelevo-share') throw new ShareLinkError('is not a skelevo share link (no "kind": "skelevo-share")');
  if (doc.version !== 1) throw new ShareLinkError(`is of version ${JSON.stringify(doc.version)?.slice(0, 20)}, which this page does not read (it reads 1)`);
  try {
    const { model, config } = checkRunRequest({ skeleton: doc.skeleton, options: doc.options ?? {} });
    if (doc.elite !== undefined) parseStudioElite(doc.elite);
    return { skeleton: doc.skeleton, options: doc.options ?? {}, model, config, elite: doc.elite ?? null };
  } catch (e) {
    if (e instanceof SkelevoError) throw new ShareLinkError(`holds a document the studio refuses: ${e.message}`, { path: e.path, cause: e });
    throw e;
  }
}
