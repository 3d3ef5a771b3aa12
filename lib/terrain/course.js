// A seeded obstacle course that gets harder with distance, after
// BipedalWalkerHardcore (grass, then one obstacle: a stump, stairs or a
// pit) and Genetic Cars (a track whose k-th tile is tilted up to k/200 of
// the maximum). Between stretches of level ground, each feature is one of a
// hill, a short flight of stairs up and down, a pit or a stump, drawn at
// random; its size is the kind's default × `difficulty` × a ramp that
// grows linearly from 0.4 at the start to 1 at the goal line (and on past it).

import { DEFAULTS as HILLS } from './hills.js';
import { DEFAULTS as STAIRS } from './stairs.js';
import { DEFAULTS as GAPS } from './gaps.js';
import { DEFAULTS as STUMPS } from './stumps.js';
import { hump } from './hills.js';
import { flight } from './stairs.js';
import { pit } from './gaps.js';
import { stump } from './stumps.js';

export const name = 'course';

export const DEFAULTS = Object.freeze({ difficulty: 1 });

export const DESCRIPTION = 'a seeded mix of hills, stairs, pits and stumps that gets harder with distance';

/** What the skeleton schema says of it, and of its setting (a factor, not a size). */
export const SUMMARY = 'a seeded mix of hills, stairs, pits and stumps that gets harder with distance';
export const PARAMS = Object.freeze({ difficulty: 'scales every feature' });

/** The size ramp at the start of the course and at the goal line. */
export const RAMP = Object.freeze({ start: 0.4, goal: 1 });

/**
 * @param {{ difficulty: number }} params
 * @param {import('./index.js').Frame} frame
 * @param {import('../support/random.js').Random} random
 * @param {ReturnType<import('./path.js').createPath>} p
 */
export function generate({ difficulty }, frame, random, p) {
  const { L } = frame;
  const obstacles = [];
  const size = () => difficulty * (RAMP.start + (RAMP.goal - RAMP.start) * Math.max(0, (p.x - frame.start) / (frame.goalX - frame.start)));
  while (p.x < frame.end) {
    const s = size();
    switch (random.int(4)) {
      case 0: { // a hill or a hollow, one wavelength long
        const h = (random.next() < 0.5 ? 1 : -1) * HILLS.amplitude * L * s;
        hump(p, (HILLS.wavelength * L) / 2, h, L / 8);
        hump(p, (HILLS.wavelength * L) / 2, 0, L / 8);
        break;
      }
      case 1: { // 2–3 steps up, a landing, as many down
        const n = 2 + random.int(2);
        flight(p, n, STAIRS.stepHeight * L * s, STAIRS.stepDepth * L);
        p.flat(L * 0.5);
        flight(p, n, -STAIRS.stepHeight * L * s, STAIRS.stepDepth * L);
        break;
      }
      case 2:
        pit(p, GAPS.width * L * s, GAPS.depth * L * s);
        break;
      default:
        obstacles.push(stump(p, STUMPS.height * L * s, STUMPS.width * L));
    }
    p.flat(L * random.uniform(0.75, 1.5));
  }
  return { obstacles };
}
