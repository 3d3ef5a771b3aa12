// @ts-check
// What the page keeps across reloads. The drawing is the user's work, kept
// in localStorage (shared by this studio's tabs); the run a tab shows is the
// tab's own, in sessionStorage. Storage can be full or switched off: `saved`
// says whether the last write held, so that leaving can warn when it did not.
// What storage holds is read as any JSON from a user is (json-text.js): a
// value nested past the limit, which another page of this origin or an old
// version may have left, is as good as none, rather than a page that cannot start.
import { parseJsonText } from './json-text.js';
import { LIBRARY_LIMITS } from '../lib/support/limits.js';

const PREFIX = 'skelevo.studio.';

export const kept = { saved: true };

/** @param {'local' | 'session'} where */
const store = (where) => { try { return where === 'local' ? window.localStorage : window.sessionStorage; } catch { return null; } };

/**
 * @param {'local' | 'session'} where
 * @param {string} key
 * @returns {unknown}
 */
export function load(where, key) {
  try {
    const text = store(where)?.getItem(PREFIX + key);
    if (text == null) return undefined;
    const read = parseJsonText(text, LIBRARY_LIMITS);
    return 'problem' in read ? undefined : read.value;
  } catch {
    return undefined;
  }
}

/**
 * @param {'local' | 'session'} where
 * @param {string} key
 * @param {unknown} value  JSON
 */
export function save(where, key, value) {
  try {
    const s = store(where);
    if (!s) throw new Error('no storage');
    if (value === undefined) s.removeItem(PREFIX + key); else s.setItem(PREFIX + key, JSON.stringify(value));
    if (where === 'local') kept.saved = true;
  } catch {
    if (where === 'local') kept.saved = false;
  }
}
