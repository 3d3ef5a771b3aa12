// @ts-check
// Raw deflate inflated at most `max` bytes at a time: what a page reads from
// a zip or a link is refused as soon as it passes its bound (a deflate bomb
// never grows past it), and data that does not inflate is said to be damaged.

/**
 * @param {Uint8Array} data  raw deflate
 * @param {number} max  bytes
 * @param {() => Error} tooBig  the error for data that inflates past `max`
 * @param {(cause: unknown) => Error} damaged  the error for data that does not inflate
 * @returns {Promise<Uint8Array>}
 */
export async function boundedInflate(data, max, tooBig, damaged) {
  const reader = new Blob([/** @type {Uint8Array<ArrayBuffer>} */ (data)]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const chunks = [];
  let size = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      size += value.length;
      if (size > max) break;
      chunks.push(value);
    }
  } catch (e) {
    throw damaged(e);
  }
  if (size > max) {
    reader.cancel().catch(() => {});
    throw tooBig();
  }
  const out = new Uint8Array(size);
  let at = 0;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}
