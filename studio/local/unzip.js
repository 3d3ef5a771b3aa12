// @ts-check
// Reads a zip of text files: a run folder uploaded back into the page
// (zip.js writes them; any zip tool's stored or deflated entries read too).
// Bounded before anything is inflated or parsed: the entry count, each
// entry's size as declared and as inflated (a deflate bomb stops at its
// bound), so that a hostile file costs a line of text, never a hang.
import { boundedInflate } from '../bounded-inflate.js';

/**
 * @param {Blob} blob
 * @param {{ maxEntries: number, maxEntryBytes: (name: string) => number, maxZipBytes: number }} bounds
 * @param {(message: string) => Error} fail
 * @returns {Promise<{ name: string, text: string }[]>}
 */
export async function readZip(blob, { maxEntries, maxEntryBytes, maxZipBytes }, fail) {
  if (blob.size > maxZipBytes) throw fail(`is ${blob.size} bytes, more than a run folder may be (${maxZipBytes})`);
  const bytes = new Uint8Array(await blob.arrayBuffer());
  const view = new DataView(bytes.buffer);
  // the end of central directory record: within the last 64 KiB + 22 bytes (its comment's at most)
  let end = -1;
  for (let i = bytes.length - 22; i >= Math.max(0, bytes.length - 22 - 0xffff); i--) if (view.getUint32(i, true) === 0x06054b50) { end = i; break; }
  if (end < 0) throw fail('is not a zip file (no end of central directory)');
  const count = view.getUint16(end + 10, true);
  if (count > maxEntries) throw fail(`holds ${count} files, more than a run folder has (${maxEntries} at most)`);
  let at = view.getUint32(end + 16, true);
  const out = [];
  for (let k = 0; k < count; k++) {
    if (at + 46 > bytes.length || view.getUint32(at, true) !== 0x02014b50) throw fail('is damaged (its central directory is cut short)');
    const method = view.getUint16(at + 10, true);
    const compressed = view.getUint32(at + 20, true);
    const size = view.getUint32(at + 24, true);
    const nameLength = view.getUint16(at + 28, true);
    const skip = nameLength + view.getUint16(at + 30, true) + view.getUint16(at + 32, true);
    const local = view.getUint32(at + 42, true);
    const name = new TextDecoder().decode(bytes.subarray(at + 46, at + 46 + nameLength));
    at += 46 + skip;
    if (name.endsWith('/')) continue; // a folder
    const max = maxEntryBytes(name);
    if (size > max) throw fail(`${name}: is ${size} bytes, more than skelevo reads of such a run file (${max}, the studio's limit)`);
    if (local + 30 > bytes.length || view.getUint32(local, true) !== 0x04034b50) throw fail(`${name}: is damaged (no local header)`);
    const start = local + 30 + view.getUint16(local + 26, true) + view.getUint16(local + 28, true);
    const data = bytes.subarray(start, start + compressed);
    if (data.length !== compressed) throw fail(`${name}: is cut short`);
    let raw;
    if (method === 0) raw = data;
    else if (method === 8) raw = await boundedInflate(data, max, () => fail(`${name}: inflates to more than ${max} bytes (the studio's limit)`), () => fail(`${name}: is damaged (it does not inflate)`));
    else throw fail(`${name}: is compressed with method ${method}, which this page does not read (stored and deflate only)`);
    let text;
    try { text = new TextDecoder('utf-8', { fatal: true }).decode(raw); } catch { throw fail(`${name}: is not UTF-8 text`); }
    out.push({ name, text });
  }
  return out;
}
