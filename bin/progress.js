// Progress output for `evolve`: a bar on a terminal, plain lines otherwise
// (CI logs and pipes get one readable line per generation). Generations are
// numbered from 0, as in every file a run writes, the summary and the plot;
// the count done is shown beside the number.
import { createRequire } from 'node:module';

// cli-progress ships no types: it is required (the same module object the
// default import gave) and typed as far as this file uses it.
/**
 * @typedef {object} SingleBar
 * @property {(total: number, start: number, payload: Record<string, string | number>) => void} start
 * @property {(value: number, payload: Record<string, string | number>) => void} update
 * @property {() => void} stop
 * @typedef {object} CliProgress
 * @property {new (options: object, preset: object) => SingleBar} SingleBar
 * @property {{ shades_classic: object }} Presets
 */
const cliProgress = /** @type {CliProgress} */ (createRequire(import.meta.url)('cli-progress'));

/**
 * @param {{ total: number, unit?: 'generations' | 'evaluations', quiet: boolean, stream: import('./program.js').Sink }} options
 *   `unit`: what `total` counts (a run with an evaluation budget counts evaluations)
 */
export function createProgress({ total, unit = 'generations', quiet, stream }) {
  if (quiet) return { update() {}, stop() {} };
  const byEvaluations = unit === 'evaluations';
  if (stream.isTTY) {
    const bar = new cliProgress.SingleBar({
      stream: /** @type {NodeJS.WriteStream} */ (stream),
      format: `${byEvaluations ? 'evals {value}/{total} gen {generation}' : 'gen {generation} ({value}/{total})'} [{bar}] elite {elite} mean {mean} {label} {goal} eta {eta_formatted}`,
      hideCursor: true,
      clearOnComplete: false,
    }, cliProgress.Presets.shades_classic);
    bar.start(total, 0, { generation: '-', elite: '-', mean: '-', label: 'goal', goal: 'no' });
    return {
      /** @param {import('../lib/run/evolve.js').GenerationReport} r @param {number} evaluations */
      update(r, evaluations) {
        bar.update(byEvaluations ? Math.min(total, evaluations) : r.generation + 1, { generation: r.generation, elite: r.elite.toFixed(0), mean: r.mean.toFixed(0), ...verdict(r) });
      },
      stop() { bar.stop(); },
    };
  }
  return {
    /** @param {import('../lib/run/evolve.js').GenerationReport} r @param {number} evaluations */
    update(r, evaluations) {
      stream.write(`${byEvaluations ? `evals ${evaluations}/${total} gen ${r.generation}` : `gen ${r.generation} (${r.generation + 1}/${total})`} elite ${r.elite.toFixed(1)} best ${r.best.toFixed(1)} `
        + `mean ${r.mean.toFixed(1)} worst ${r.worst.toFixed(1)} ${Object.values(verdict(r)).join(' ')} (${r.seconds.toFixed(2)} s)\n`);
    },
    stop() {},
  };
}

/**
 * What the elite has achieved: under a profile that judges walks, whether it
 * walks naturally (lib/gait/walk.js); otherwise whether it reached the goal.
 * @param {{ goalReached: boolean, walk?: { natural: boolean } }} r
 */
function verdict(r) {
  return r.walk ? { label: 'walk', goal: r.walk.natural ? 'natural' : 'no' } : { label: 'goal', goal: r.goalReached ? 'yes' : 'no' };
}
