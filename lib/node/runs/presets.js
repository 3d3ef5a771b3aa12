// The built-in creatures, shipped as skeleton files in fixtures/.
import { readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { readJsonFile } from '../io/files.js';
import { validateSkeleton } from '../../creature/skeleton.js';
import { SkelevoError } from '../../support/errors.js';
import { closestName } from '../../support/options.js';

const FIXTURES = fileURLToPath(new URL('../../../fixtures/', import.meta.url));

/** The creature a run evolves when none is named: the smallest, quickest to see move. */
export const DEFAULT_PRESET = 'mudfish';

/** Names of the built-in creatures, alphabetically. */
export function listPresets() {
  return readdirSync(FIXTURES).filter((f) => f.endsWith('.json')).map((f) => f.slice(0, -5)).sort();
}

/** Path of a preset's skeleton file. @param {string} name */
export function presetPath(name) {
  return join(FIXTURES, `${name}.json`);
}

/**
 * Loads and validates a built-in creature.
 * @param {string} name
 * @returns {import('../../creature/skeleton.js').SkeletonModel}
 */
export function loadPreset(name) {
  const names = listPresets();
  if (!names.includes(name)) {
    const near = closestName(name, names);
    throw new SkelevoError(`unknown preset "${name}" (${near ? `did you mean "${near}"? ` : ''}presets: ${names.join(', ')})`, { path: 'preset' });
  }
  const file = presetPath(name);
  return validateSkeleton(readJsonFile(file), { file });
}

/**
 * Loads and validates a skeleton file.
 * @param {string} file
 */
export function loadSkeletonFile(file) {
  return validateSkeleton(readJsonFile(file), { file });
}
