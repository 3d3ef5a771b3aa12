// Each generation's champions, as a run's files keep them (champions.jsonl):
// its best few individuals, genes and score, and the spread of its scores,
// so that a timelapse can replay generation 1 stumbling and generation 60
// walking after a restart, from disk alone, and a chart can draw the
// generation's bands. Pure: the run loop makes the line, the run directory
// writes it.
import { percentiles } from './spread.js';

/** The bounds (docs/runs.md says them to users). */
export const CHAMPION_LINES = Object.freeze({
  /** individuals kept per generation, best first */
  top: 5,
  /**
   * generations written one by one; past that only every 2nd, then every
   * 4th from twice as far on, …: a run of G generations writes about
   * every·(1 + log2(G / every) / 2) lines, and the span stays even
   */
  every: 1000,
});

/** The percentiles of a generation's scores a line keeps (by nearest rank: scores some individual had). */
export const CHAMPION_PERCENTILES = Object.freeze([0, 10, 25, 50, 75, 90, 100]);

/**
 * Whether generation `g`'s line is written: every generation up to `every`,
 * then every 2^k-th generation while g < 2^k · every. A function of the
 * generation alone, so that a resumed run writes the lines the
 * uninterrupted one would have.
 * @param {number} g
 * @param {number} [every]
 */
export const keepsChampions = (g, every = CHAMPION_LINES.every) => g % championStride(g, every) === 0;

/**
 * The step between the lines kept around generation `g`: 1 up to `every`,
 * then 2 up to twice that, 4 up to four times, ….
 * @param {number} g
 * @param {number} [every]
 */
export function championStride(g, every = CHAMPION_LINES.every) {
  let stride = 1;
  while (g >= stride * every) stride *= 2;
  return stride;
}

/**
 * @typedef {object} ChampionsLine  one line of champions.jsonl
 * @property {number} generation
 * @property {{ index: number, fitness: number, chromosome: number[] }[]} champions  best first; index: its place in
 *   the generation as evaluated
 * @property {{ evaluated: number, failed: number, fitness: Record<string, number> }} spread
 *   fitness: the scores' percentiles ("p0" … "p100") over the individuals that did not fail
 */

/**
 * A generation's line, or null when every individual failed (it has no champion).
 * @param {number} generation
 * @param {number[][]} chromosomes
 * @param {{ fitness: { total: number }, failed?: string }[]} results  in the chromosomes' order
 * @param {{ top?: number }} [bounds]
 * @returns {ChampionsLine | null}
 */
export function championsLine(generation, chromosomes, results, { top = CHAMPION_LINES.top } = {}) {
  const ok = [];
  for (let i = 0; i < results.length; i++) if (!results[i].failed) ok.push(i);
  if (!ok.length) return null;
  // best first; a tie goes to the earlier individual, as the optimizers' own elites do
  const ranked = [...ok].sort((a, b) => results[b].fitness.total - results[a].fitness.total || a - b);
  const spread = /** @type {number[]} */ (percentiles(ok.map((i) => results[i].fitness.total), CHAMPION_PERCENTILES, 'nearest'));
  return {
    generation,
    champions: ranked.slice(0, top).map((i) => ({ index: i, fitness: results[i].fitness.total, chromosome: chromosomes[i] })),
    spread: {
      evaluated: results.length,
      failed: results.length - ok.length,
      fitness: Object.fromEntries(CHAMPION_PERCENTILES.map((p, k) => [`p${p}`, spread[k]])),
    },
  };
}

/**
 * Why a parsed line is not a champions line, or null.
 * @param {any} v
 */
export function championsLineProblem(v) {
  if (v === null || typeof v !== 'object' || Array.isArray(v)) return 'is not an object';
  if (!Number.isInteger(v.generation) || v.generation < 0) return 'has no generation (expected an integer ≥ 0)';
  if (!Array.isArray(v.champions) || !v.champions.length) return 'has no champions (expected a non-empty array)';
  for (const [k, c] of v.champions.entries()) {
    if (!Number.isInteger(c?.index) || typeof c.fitness !== 'number' || !Array.isArray(c.chromosome) || !c.chromosome.every(/** @param {unknown} x */ (x) => typeof x === 'number' && Number.isFinite(x))) {
      return `champions[${k}]: expected { index, fitness, chromosome: [numbers] }`;
    }
  }
  if (typeof v.spread?.fitness?.p50 !== 'number') return 'spread.fitness: expected the scores\' percentiles';
  return null;
}
