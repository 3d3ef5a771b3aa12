// What a document posted to the studio may ask the server to simulate: the
// studio's column of the limits table (lib/support/limits.js). The library's are
// generous (a CLI user pays for their own CPU); the studio is a shared
// server whose replies wait on its simulations, so it holds tighter ones,
// well above anything the defaults or the presets come near.
import { limitsFor } from '../support/limits.js';
import { checkRunLimits } from './run-limits.js';
import { validateSkeleton } from '../creature/skeleton.js';
import { resolveConfig } from './config.js';
import { parseEliteDocument } from './elite.js';

export const STUDIO_LIMITS = limitsFor('studio');

/**
 * A posted skeleton, validated by the library within the studio's limits.
 * @param {unknown} doc
 */
export function studioSkeleton(doc) {
  return validateSkeleton(doc, { file: 'skeleton', limits: STUDIO_LIMITS });
}

/**
 * A run's settings as posted, resolved within the studio's limits.
 * @param {object} options
 * @param {import('../creature/skeleton.js').SkeletonModel} [model]  the creature, for a recipe that picks from it
 */
export function studioConfig(options, model) {
  return resolveConfig(options, { limits: STUDIO_LIMITS, model });
}

/**
 * What a run of this skeleton with this config would ask for in all: the
 * products of the studio's limits (steps × population × trials, ...).
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('./config.js').RunConfig} config
 */
export function checkStudioRun(model, config) {
  checkRunLimits(model, config, { limits: STUDIO_LIMITS });
}

/**
 * Parses an elite document as the library does, within the studio's limits.
 * @param {unknown} doc  as posted
 */
export function parseStudioElite(doc) {
  return parseEliteDocument(doc, { file: 'elite', limits: STUDIO_LIMITS });
}
