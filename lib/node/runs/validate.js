// `skelevo validate FILE`: works out what kind of file it is and checks it
// with the same code that reads it for real.
import { readJsonFile } from '../io/files.js';
import { parseEliteDocument } from '../../run/elite.js';
import { validateSkeleton } from '../../creature/skeleton.js';
import { checkDocument } from '../../support/documents.js';
import { resolveConfig } from '../../run/config.js';

/** "1 joint", "3 joints". */
const count = (n, noun) => `${n} ${noun}${n === 1 ? '' : 's'}`;

/**
 * @param {string} file
 * @returns {{ kind: 'skeleton' | 'elite' | 'checkpoint' | 'config', summary: string }}
 * @throws {import('../../support/errors.js').SkelevoError} naming the file, field and problem
 */
export function validateFile(file) {
  const doc = /** @type {any} */ (readJsonFile(file));
  const has = (k) => doc !== null && typeof doc === 'object' && !Array.isArray(doc) && k in doc;
  if (has('kind') && doc.kind === 'skelevo-checkpoint') {
    checkDocument('checkpoint', doc, { file });
    const m = validateSkeleton(doc.skeleton, { file, path: 'skeleton' });
    resolveConfig(doc.config, { file });
    return { kind: 'checkpoint', summary: `valid checkpoint of "${m.name}" after ${doc.state.generation} generations` };
  }
  if (has('chromosome')) {
    const e = parseEliteDocument(doc, { file });
    return { kind: 'elite', summary: `valid elite of "${e.model.name}" (${count(e.model.joints.length, 'joint')}, fitness ${e.fitness.total})` };
  }
  if (has('config') && !has('bones')) {
    checkDocument('config', doc.config, { file });
    resolveConfig(doc.config, { file });
    return { kind: 'config', summary: 'valid run configuration' };
  }
  const m = validateSkeleton(doc, { file });
  return { kind: 'skeleton', summary: `valid skeleton "${m.name}" (${count(m.bones.length, 'bone')}, ${count(m.joints.length, 'joint')}, goal ${m.goal.distance} m)` };
}
