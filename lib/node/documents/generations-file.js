// A run's generations.jsonl read back, for its plot (lib/node/render/plot.js)
// and `skelevo validate`: one report per finished generation.
import { existsSync } from 'node:fs';
import { eachJsonLine } from '../io/jsonl.js';
import { FileFormatError } from '../../support/errors.js';
import { brief } from '../../support/brief.js';

/** Reports a plot keeps at most: far more than a chart has pixels across, and a bounded memory for any run. */
export const PLOT_REPORTS = 50_000;

/**
 * Reads generations.jsonl, a line at a time: a run of 10^8 generations has
 * far more lines than memory or one string holds. Past PLOT_REPORTS the
 * reports kept thin out evenly (every second one, then every fourth, …), and
 * the last is always kept. A torn last line (a run killed mid-write) is
 * dropped; any other bad line is an error naming its line number.
 * @param {string} file
 * @returns {import('../../run/evolve.js').GenerationReport[]}
 */
export function readGenerations(file) {
  if (!existsSync(file)) throw new FileFormatError('no such file', { file });
  /** @type {import('../../run/evolve.js').GenerationReport[]} */
  let kept = [];
  let stride = 1;
  let last = null;
  eachJsonLine(file, (g, _line, i) => {
    for (const k of ['generation', 'best', 'mean', 'worst', 'elite']) {
      if (typeof g?.[k] !== 'number') throw new FileFormatError(`line ${i + 1}: expected a number, found ${brief(g?.[k])}`, { file, path: k });
    }
    last = g;
    if (i % stride !== 0) return;
    kept.push(g);
    if (kept.length > PLOT_REPORTS) {
      kept = kept.filter((_, k) => k % 2 === 0);
      stride *= 2;
    }
  });
  if (last === null) throw new FileFormatError('holds no generations', { file });
  if (kept.at(-1) !== last) kept.push(last);
  return kept;
}
