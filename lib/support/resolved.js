// Which run configs are resolved: resolveConfig's results, checked once and
// frozen, which everything downstream takes as they are instead of checking
// them again (a run's options are resolved once, where it is prepared).
const RESOLVED = new WeakSet();

/** Whether `config` is a result of resolveConfig (and so frozen and whole). @param {unknown} config */
export const isResolvedConfig = (config) => typeof config === 'object' && config !== null && RESOLVED.has(config);

/**
 * Freezes a config that has just been resolved, deeply, and marks it.
 * @template T
 * @param {T} config
 * @returns {Readonly<T>}
 */
export function markResolved(config) {
  deepFreeze(config);
  RESOLVED.add(/** @type {object} */ (config));
  return config;
}

/** @param {unknown} o */
function deepFreeze(o) {
  if (typeof o !== 'object' || o === null || Object.isFrozen(o)) return;
  for (const v of Object.values(o)) deepFreeze(v);
  Object.freeze(o);
}
