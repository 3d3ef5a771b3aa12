// `skelevo validate FILE`: works out what kind of file it is and checks it
// with the same code that reads it for real.
import { existsSync } from 'node:fs';
import { dirname, basename, join } from 'node:path';
import { readJsonFile } from '../io/files.js';
import { LIBRARY_LIMITS } from '../../support/limits.js';
import { parseEliteDocument } from '../../run/elite.js';
import { validateSkeleton } from '../../creature/skeleton.js';
import { checkDocument } from '../../support/documents.js';
import { parseCheckpoint, verifyRunFiles } from './checkpoint-file.js';
import { runFilesOf } from './run-files.js';
import { resolveConfig } from '../../run/config.js';
import { SkelevoError } from '../../support/errors.js';
import { checkArchiveShape } from './archive-files.js';

/** "1 joint", "3 joints". */
const count = (n, noun) => `${n} ${noun}${n === 1 ? '' : 's'}`;

/**
 * @param {string} file
 * @returns {{ kind: 'skeleton' | 'elite' | 'checkpoint' | 'config' | 'animation' | 'archive', summary: string }}
 * @throws {import('../../support/errors.js').SkelevoError} naming the file, field and problem
 */
export function validateFile(file) {
  // the largest file skelevo writes whole is a checkpoint (the limits table's checkpointBytes)
  const doc = /** @type {any} */ (readJsonFile(file, { maxBytes: LIBRARY_LIMITS.checkpointBytes }));
  const has = (k) => doc !== null && typeof doc === 'object' && !Array.isArray(doc) && k in doc;
  if (has('kind') && doc.kind === 'skelevo-checkpoint') {
    // what resume checks: the document, its hash, its state; and, in a run's directory, the run's files against it
    const cp = parseCheckpoint(doc, { file });
    const dir = dirname(file);
    const beside = basename(file) === 'checkpoint.json' && existsSync(join(dir, 'generations.jsonl'));
    if (beside) verifyRunFiles(cp, runFilesOf(dir), dir);
    return {
      kind: 'checkpoint',
      summary: `valid checkpoint of "${cp.model.name}" after ${doc.state.generation} generations${beside ? ', and the run files beside it agree with it' : ''}`,
    };
  }
  // export-animation's keyframes (its `format` would be an unknown field of a skeleton)
  if (has('format') && !has('head')) {
    checkDocument('animation', doc, { file });
    const loop = doc.loop ? `, a loop of ${count(doc.loop.cycles, 'cycle')}` : '';
    return { kind: 'animation', summary: `valid animation of "${doc.creature}" (${count(doc.bones.length, 'bone')}, ${count(doc.frames, 'frame')}, ${doc.duration.toFixed(2)} s${loop})` };
  }
  // a MAP-Elites run's archive: every cell's elite is checked as an elite file is
  if (has('kind') && doc.kind === 'skelevo-archive') {
    checkArchiveShape(doc, file);
    doc.cells.forEach((cell, i) => {
      try {
        parseEliteDocument(cell.elite, { file });
      } catch (e) {
        if (!(e instanceof SkelevoError)) throw e;
        const Class = /** @type {typeof SkelevoError} */ (e.constructor);
        throw new Class(e.message, { file, path: e.path ? `cells[${i}].elite.${e.path}` : `cells[${i}].elite` });
      }
    });
    const creature = doc.cells[0]?.elite?.skeleton?.name;
    return { kind: 'archive', summary: `valid archive${creature ? ` of "${creature}"` : ''} (${count(doc.cells.length, 'cell')} filled, coverage ${Math.round((doc.coverage ?? 0) * 100)}%)` };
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
