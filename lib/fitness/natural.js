// The `natural` profile: a fitness that rewards walking, not tumbling.
// Progress counts only while the creature is upright (head at least 60% of
// its starting height, torso within 45° of its starting angle, with a linear
// margin beyond both), so a lunge or a cartwheel to the goal earns nothing
// past the moment it falls; the evaluation ends when the head touches the
// ground, at the goal line, or after half a second fully fallen. Survival
// pays for every moment before the first fall, so that a search whose
// creatures all fall still prefers the one that falls later (a fixed
// penalty for falling moves every score alike and selects nothing). Past
// the goal, the search still has something to improve: arriving sooner
// (finish), leaning less (tilt), and spending less motor work (energy).
// See docs/fitness.md for why each term and weight is what it is, and what
// was measured.
import { composeProfile } from './compose.js';

export const naturalProfile = composeProfile({
  name: 'natural',
  label: 'natural motion',
  description: 'progress while upright and for as long as it stays up, then sooner and cheaper',
  weights: {
    progress: 100000,
    survival: 30000,
    finish: 20000,
    tilt: 10000,
    energy: 1000,
  },
  endWhenFallen: true,
});
