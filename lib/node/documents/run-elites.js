// A run's improved elites read back, in the order the run found them: one
// line each in elites.jsonl over the run's skeleton, config and engine
// (elite.json's). What the evolution film replays (lib/node/render/film.js)
// and `skelevo validate` checks.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { runFile } from './run-file.js';
import { readEliteFile } from './elite-file.js';
import { parseEliteDocument } from '../../run/elite.js';
import { readJsonLines } from '../io/jsonl.js';

/**
 * Every improved elite of a run directory, in order, as parsed elites.
 * @param {string} dir
 * @returns {{ elites: import('../../run/elite.js').ParsedElite[], complete: boolean }}  complete: false for a run
 *   from before elites.jsonl, which has its last elite only
 */
export function readRunElites(dir) {
  const last = readEliteFile(runFile(dir, 'elite.json'));
  const file = join(dir, 'elites.jsonl');
  if (!existsSync(file)) return { elites: [last], complete: false };
  const base = /** @type {any} */ (last.document);
  const elites = readJsonLines(file).values.map((line, i) => {
    // The run's skeleton, config and engine (elite.json's), with this elite's own parts.
    const { gait: _gait, ...rest } = base;
    return parseEliteDocument({ ...rest, ...line }, { file: `${file}:${i + 1}` });
  });
  if (elites.length === 0) return { elites: [last], complete: false };
  return { elites, complete: true };
}
