// @ts-check
// The page's elements by id, typed. A missing element, or one of another
// kind than the code expects, is the page's own bug (index.html and a
// component disagree): it is said at once, naming the id, rather than as a
// null read three calls later.

/**
 * @param {string} id
 * @returns {HTMLElement}
 */
export function byId(id) {
  const e = document.getElementById(id);
  if (!e) throw new Error(`studio: the page has no element #${id}`);
  return e;
}

/**
 * @template {typeof HTMLElement} T
 * @param {string} id
 * @param {T} type the element's class (HTMLInputElement, HTMLCanvasElement…)
 * @returns {InstanceType<T>}
 */
export function byIdOf(id, type) {
  const e = byId(id);
  if (!(e instanceof type)) throw new Error(`studio: #${id} is a <${byId(id).tagName.toLowerCase()}>, expected a ${type.name}`);
  return /** @type {InstanceType<T>} */ (e);
}
