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

/**
 * A component's own elements: looked up inside its root, so two components
 * never reach each other's elements by a page-wide id, and one can be
 * mounted (or tested) on any root that carries its markup. Elements keep
 * their ids (the page's tests and labels use them); `part` looks one up
 * under the root only, and says which root lacks it.
 * @param {HTMLElement} root
 */
export function within(root) {
  const where = root.id ? `#${root.id}` : `<${root.tagName.toLowerCase()}>`;
  /** @param {string} id @returns {HTMLElement} */
  const part = (id) => {
    const e = root.querySelector(`#${CSS.escape(id)}`);
    if (!(e instanceof HTMLElement)) throw new Error(`studio: ${where} has no element #${id}`);
    return e;
  };
  /**
   * @template {typeof HTMLElement} T
   * @param {string} id
   * @param {T} type
   * @returns {InstanceType<T>}
   */
  const partOf = (id, type) => {
    const e = part(id);
    if (!(e instanceof type)) throw new Error(`studio: ${where} #${id} is a <${part(id).tagName.toLowerCase()}>, expected a ${type.name}`);
    return /** @type {InstanceType<T>} */ (e);
  };
  return { root, part, partOf };
}
