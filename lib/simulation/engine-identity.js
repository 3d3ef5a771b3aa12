// Which engine build made a result. Replays are exact only on the very
// build that recorded them, so every place that records or compares an
// engine goes through these two functions.

/**
 * @typedef {{ name: string, version: string, build?: string }} EngineIdentity
 */

/**
 * The identity an engine records in elite.json, config.json and checkpoints.
 * @param {{ name: string, version: string, build?: string | null }} engine
 * @returns {EngineIdentity}
 */
export function engineIdentity(engine) {
  return { name: engine.name, version: engine.version, ...(engine.build ? { build: engine.build } : {}) };
}

/**
 * Whether two engines (or recorded identities) are the same build. A missing
 * build and an empty one are the same; anything else must match exactly.
 * @param {{ name: string, version: string, build?: string | null } | undefined} a
 * @param {{ name: string, version: string, build?: string | null } | undefined} b
 */
export function sameEngine(a, b) {
  if (!a || !b) return false;
  return a.name === b.name && a.version === b.version && (a.build || null) === (b.build || null);
}

/**
 * `box2d-wasm 7.0.0 (Box2D.wasm)`, for messages.
 * @param {{ name: string, version: string, build?: string }} e
 * @returns {string}
 */
export function describeEngine(e) {
  return `${e.name} ${e.version}${e.build ? ` (${e.build})` : ''}`;
}
