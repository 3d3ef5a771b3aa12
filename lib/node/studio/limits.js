// What a document posted to the studio may ask the server to simulate. The
// library accepts any size (a CLI user pays for their own CPU); the studio is
// a shared server whose replies wait on these simulations, so it bounds them
// well above anything the defaults or the presets come near.
import { SkeletonError, ConfigError } from '../../errors.js';
import { DEFAULT_CONFIG } from '../../config.js';
import { parseEliteDocument } from '../../elite.js';

export const STUDIO_LIMITS = Object.freeze({
  /** bones of a skeleton (the presets have 4 to 12; bodies are bones + the head) */
  bones: 64,
  /** steps of one simulation: 10× the default 1200 */
  maxSteps: 10 * DEFAULT_CONFIG.maxSteps,
  /** simulated seconds (maxSteps × timeStep): 10× the default 20 s; a GIF has a frame for each 1/20 s */
  seconds: 10 * DEFAULT_CONFIG.maxSteps * DEFAULT_CONFIG.timeStep,
  /** solver iterations per step (defaults 8 and 3): each multiplies the cost of every step */
  velocityIterations: 100,
  positionIterations: 100,
  /** individuals per generation of a run (default 20) */
  populationSize: 1000,
});

// Checked on documents as posted, before the library validates them: a huge
// skeleton is refused without the work of validating it, and a huge number
// is refused with the studio's limit even where the library's own range
// (up to 2^53 steps) would refuse it too. Values of the wrong type are left
// to the library, whose messages name them.

/**
 * @param {unknown} doc  a skeleton document
 * @param {{ file: string, path: string }} where  where `doc.bones` is, for the message
 */
export function checkSkeletonSize(doc, { file, path }) {
  const bones = /** @type {any} */ (doc)?.bones;
  if (Array.isArray(bones) && bones.length > STUDIO_LIMITS.bones) {
    throw new SkeletonError(`expected at most ${STUDIO_LIMITS.bones} bones (the studio's limit), found ${bones.length}`, { file, path });
  }
}

/**
 * @param {unknown} options  run config options (unset ones take the defaults)
 * @param {{ file?: string, prefix?: string, run?: boolean }} [where]  `run`: also a run's limits (the population)
 */
export function checkConfigLimits(options, { file, prefix = '', run = false } = {}) {
  const o = /** @type {any} */ (options) ?? {};
  const value = (k) => (typeof o[k] === 'number' ? o[k] : DEFAULT_CONFIG[k]);
  for (const k of ['maxSteps', 'velocityIterations', 'positionIterations', ...(run ? ['populationSize'] : [])]) {
    if (value(k) > STUDIO_LIMITS[k]) {
      throw new ConfigError(`expected at most ${STUDIO_LIMITS[k]} (the studio's limit), found ${value(k)}`, { file, path: prefix + k });
    }
  }
  const seconds = value('maxSteps') * value('timeStep');
  if (seconds > STUDIO_LIMITS.seconds * (1 + 1e-12)) {
    throw new ConfigError(`expected at most ${STUDIO_LIMITS.seconds} s of simulated time, maxSteps × timeStep (the studio's limit), `
      + `found ${value('maxSteps')} × ${value('timeStep')} s = ${+seconds.toFixed(3)} s`, { file, path: `${prefix}maxSteps` });
  }
}

/**
 * Parses an elite document as the library does, within the studio's limits.
 * @param {unknown} doc  as posted
 */
export function parseStudioElite(doc) {
  const d = /** @type {any} */ (doc);
  checkSkeletonSize(d?.skeleton, { file: 'elite', path: 'skeleton.bones' });
  checkConfigLimits(d?.config, { file: 'elite', prefix: 'config.' });
  return parseEliteDocument(doc, { file: 'elite' });
}
