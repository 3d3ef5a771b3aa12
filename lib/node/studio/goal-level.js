// The level the page's chart marks as the goal: what its fitness profile
// scores a creature that just reaches the goal line (the report profile's
// fitnessWeights.goal, the natural one's progress weight), so that a run of
// any profile, the studio's or the CLI's, is drawn against its own (with
// its task's target added: lib/fitness/tasks.js).
import { resolveScoring } from '../../fitness/index.js';

/** @param {import('../../run/config.js').RunConfig} config  resolved */
export const goalLevel = (config) => resolveScoring(config.fitness, config.task).goalLevel(config.fitnessWeights);
