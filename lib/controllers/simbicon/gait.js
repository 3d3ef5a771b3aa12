// What animals do at a speed, as the simbicon controller's stride starts
// from it: its genes scale the stride period and shift the duty factor from
// these, so that the same genes walk slowly and run fast as the speed asked
// for changes (the speed as a Froude number v²/(g h), h the leg length).

import { pow } from '../../math/index.js';

/** The Froude number the stride falls back on when no speed is asked for: a walk's. */
export const DEFAULT_FROUDE = 0.25;
/** The walk–run transition (Alexander 1989): below it a walk's duty factor, from it a run's. */
export const RUN_FROUDE = 0.5;

const clamp = /** @param {number} x @param {number} lo @param {number} hi */ (x, lo, hi) => (x < lo ? lo : x > hi ? hi : x);

/**
 * The stride period animals take at a Froude number, in leg times √(h/g):
 * Alexander's (1984) relative stride length λ/h = 2.3 Fr^0.3 over the speed
 * √(Fr g h), which is 2.3 Fr^−0.2.
 * @param {number} froude
 */
export const stridePeriod = (froude) => 2.3 * pow(clamp(froude, 0.02, 4), -0.2);

/**
 * The duty factor a biped takes at a Froude number: a walk's, from 0.62 at a
 * standstill down to 0.54 at the transition; a run's from 0.43 there down to
 * 0.3 (Alexander 1984's human walks and runs).
 * @param {number} froude
 */
export const dutyFactor = (froude) => (froude < RUN_FROUDE ? 0.62 - 0.16 * Math.max(0, froude) : clamp(0.45 - 0.05 * froude, 0.3, 0.45));
