// A name of the user's (a skeleton's `name`, free text) made safe to be part
// of a path: letters, digits, `_` and `-` only, so that no `..`, slash, NUL
// or control character can reach outside the folder it names something in.

/**
 * @param {string} name
 * @param {string} [fallback]  when nothing of the name is left
 */
export function slug(name, fallback = 'creature') {
  return String(name).replace(/[^\w-]+/g, '-').replace(/-{2,}/g, '-').replace(/^-+|-+$/g, '').slice(0, 60).replace(/-+$/, '') || fallback;
}
