// A value as a one-line message shows it: its JSON, cut short, so that a
// document holding a megabyte-long string or array gets a line, not a page.

/**
 * @param {unknown} value
 * @param {number} [max]  characters at most
 */
export function brief(value, max = 80) {
  let text;
  // JSON has no Infinity (it would show as null): a number past the largest, such as 1e999, parses as one
  if (typeof value === 'number' && !Number.isFinite(value)) text = String(value);
  else {
    try {
      text = value === undefined ? 'undefined' : JSON.stringify(value) ?? String(value);
    } catch {
      text = Array.isArray(value) ? '[…]' : '{…}'; // nested too deep to write out
    }
  }
  return text.length > max ? `${text.slice(0, max - 1)}…` : text;
}

/**
 * A field's name as a message shows it, cut short like a value (a document
 * may hold a key of any length).
 * @param {string} key
 */
export function briefKey(key, max = 60) {
  return key.length > max ? `${key.slice(0, max - 1)}…` : key;
}
