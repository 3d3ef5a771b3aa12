// The `natural` profile: a fitness that rewards walking, not tumbling.
// Progress counts only while the creature is upright (head at least 60% of
// its starting height, torso within 45° of its starting angle, with a linear
// margin beyond both), so a lunge or a cartwheel to the goal earns nothing
// past the moment it falls; the evaluation ends when the head touches the
// ground, at the goal line, or after half a second fully fallen. Past the
// goal, the search still has something to improve: arriving sooner (finish),
// more upright (upright) and with less motor work (energy). See
// docs/fitness.md for why each term and weight is what it is.
import { composeProfile } from './compose.js';

export const naturalProfile = composeProfile({
  name: 'natural',
  description: 'progress while upright, then sooner, more upright and cheaper',
  weights: {
    progress: 100000,
    finish: 20000,
    upright: 10000,
    energy: 1000,
    headContact: 5000,
  },
  endWhenFallen: true,
});
