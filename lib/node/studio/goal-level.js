// The level the page's chart marks as the goal: what its fitness profile
// scores a creature that just reaches the goal line (the report profile's
// fitnessWeights.goal, the natural one's progress weight), so that a run of
// any profile, the studio's or the CLI's, is drawn against its own.
import { resolveProfile } from '../../fitness/index.js';

/** @param {import('../../config.js').RunConfig} config  resolved */
export const goalLevel = (config) => resolveProfile(config.fitness).goalLevel(config.fitnessWeights);
