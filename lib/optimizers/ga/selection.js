// Parent selection for the GA: small pure functions over an explicit random
// source, each picking `count` indices of a population (with replacement)
// from their scores. Roulette is the report's. Roulette sees score
// differences relative to the population's spread, so once most individuals
// reach the goal, and score within a few parts in 10^5 of each other while
// a fallen one sits 5,000 below, it picks nearly uniformly: the search
// stalls. Rank and tournament selection see only the order of the scores,
// so they keep the same pressure whatever the scale (DEAP's selTournament,
// Baker's linear ranking).
import { rouletteSelect, spin } from './roulette.js';

/** Linear ranking's selective pressure: the best gets this many times the average's expected offspring. */
export const RANK_PRESSURE = 1.8;
/** Individuals per tournament (DEAP's usual tournsize). */
export const TOURNAMENT_SIZE = 3;

/**
 * Linear-ranking weights: rank r (0 = worst, n − 1 = best) gets
 * (2 − s + 2 (s − 1) r / (n − 1)) / n, summing to 1. Ties share the order
 * in which they stand, which is stable, so results are deterministic.
 * @param {ArrayLike<number>} scores
 * @param {number} [pressure]  s in [1, 2]
 * @returns {number[]}
 */
export function rankWeights(scores, pressure = RANK_PRESSURE) {
  const n = scores.length;
  if (n === 0) throw new RangeError('selection needs at least one individual');
  if (n === 1) return [1];
  const order = Array.from({ length: n }, (_, i) => i).sort((a, b) => scores[a] - scores[b] || a - b);
  const w = new Array(n);
  order.forEach((index, rank) => { w[index] = (2 - pressure + (2 * (pressure - 1) * rank) / (n - 1)) / n; });
  return w;
}

/**
 * @param {ArrayLike<number>} scores
 * @param {number} count
 * @param {import('../../support/random.js').Random} random
 */
export function rankSelect(scores, count, random) {
  const w = rankWeights(scores);
  return Array.from({ length: count }, () => spin(w, random));
}

/**
 * Each pick is the best of `size` individuals drawn uniformly (with
 * replacement); among equal scores the first drawn wins.
 * @param {ArrayLike<number>} scores
 * @param {number} count
 * @param {import('../../support/random.js').Random} random
 * @param {number} [size]
 * @returns {number[]}  the picked indices
 */
export function tournamentSelect(scores, count, random, size = TOURNAMENT_SIZE) {
  const n = scores.length;
  if (n === 0) throw new RangeError('selection needs at least one individual');
  const picks = new Array(count);
  for (let p = 0; p < count; p++) {
    let best = random.int(n);
    for (let k = 1; k < size; k++) {
      const c = random.int(n);
      if (scores[c] > scores[best]) best = c;
    }
    picks[p] = best;
  }
  return picks;
}

/** The selection operators by name. */
export const SELECTIONS = Object.freeze({ roulette: rouletteSelect, rank: rankSelect, tournament: tournamentSelect });
