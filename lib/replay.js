// Re-simulates an elite and compares it with what was recorded.
import { parseEliteDocument } from './elite.js';
import { simulate } from './simulate.js';
import { simulationOptions } from './config.js';

const TERMS = ['total', 'distance', 'backtrack', 'headContact', 'time'];

/**
 * @param {unknown} doc  an elite document
 * @param {import('./physics-adapter.js').Engine} engine
 * @param {{ file?: string, recordEvery?: number }} [options]
 * @returns {{ result: import('./simulate.js').SimulationResult, recorded: import('./fitness.js').FitnessTerms,
 *   matches: boolean, differences: { term: string, recorded: number, replayed: number }[], elite: ReturnType<typeof parseEliteDocument> }}
 */
export function replayElite(doc, engine, { file, recordEvery } = {}) {
  const elite = parseEliteDocument(doc, { file });
  const result = simulate(engine, elite.model, elite.chromosome, { ...simulationOptions(elite.config), recordEvery });
  // Exact comparison on purpose: the same engine build, chromosome and config
  // must give the same bits; any difference is a determinism bug to report.
  // (=== rather than Object.is: JSON cannot keep the sign of a zero.)
  const differences = TERMS.filter((t) => result.fitness[t] !== elite.fitness[t])
    .map((term) => ({ term, recorded: elite.fitness[term], replayed: result.fitness[term] }));
  return { result, recorded: elite.fitness, matches: differences.length === 0, differences, elite };
}
