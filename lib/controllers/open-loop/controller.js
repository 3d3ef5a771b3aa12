// The open-loop joint controller: one small state machine per joint, driven
// by that joint's seven genes. It reads the joint's angle and speed each step
// and returns the motor speed to command. No physics here: the simulation
// feeds it numbers, so it can be tested step by step.
import { GENE, GENES_PER_JOINT } from './genes.js';

/** Within this of a limit (rad) the joint counts as having reached it. */
export const LIMIT_TOLERANCE = 0.01;
/** Below this joint speed (rad/s) an active joint counts as motionless. */
export const MOTIONLESS_SPEED = 0.01;

const CYCLE = 0;
const ALWAYS_ACTIVE = 1;
const ALWAYS_RESTING = 2;

/**
 * Creates the controller for all joints of one chromosome.
 *
 * Per joint, every step:
 * - while active, the motor speed is direction × rotationSpeed; the direction
 *   (initially +1, towards maxRotation) flips when the joint reaches a limit
 *   while moving towards it, and when the joint has been active and
 *   motionless for more than stuckTime consecutive steps;
 * - after activeTime active steps it rests (motor speed 0, which holds the
 *   joint with the motor's torque) for restTime steps, then is active again;
 * - activeStart says which phase it starts in.
 * A phase of zero length is skipped: restTime 0 means always active,
 * activeTime 0 (with restTime > 0) always resting.
 *
 * @param {ArrayLike<number>} chromosome
 * @returns {{ jointCount: number, lower: Float64Array, upper: Float64Array,
 *   update: (joint: number, angle: number, speed: number) => number }}
 */
export function createController(chromosome) {
  const n = chromosome.length / GENES_PER_JOINT;
  const upper = new Float64Array(n);
  const lower = new Float64Array(n);
  const speed = new Float64Array(n);
  const activeTime = new Int32Array(n);
  const restTime = new Int32Array(n);
  const stuckTime = new Int32Array(n);
  const mode = new Uint8Array(n);
  const active = new Uint8Array(n);
  const direction = new Int8Array(n);
  const phase = new Int32Array(n);
  const stuck = new Int32Array(n);

  for (let j = 0; j < n; j++) {
    const g = j * GENES_PER_JOINT;
    upper[j] = chromosome[g + GENE.maxRotation];
    lower[j] = chromosome[g + GENE.minRotation];
    speed[j] = chromosome[g + GENE.rotationSpeed];
    activeTime[j] = chromosome[g + GENE.activeTime];
    restTime[j] = chromosome[g + GENE.restTime];
    stuckTime[j] = chromosome[g + GENE.stuckTime];
    active[j] = chromosome[g + GENE.activeStart] ? 1 : 0;
    mode[j] = restTime[j] === 0 ? ALWAYS_ACTIVE : activeTime[j] === 0 ? ALWAYS_RESTING : CYCLE;
    direction[j] = 1;
  }

  /** @param {number} j @param {number} angle @param {number} jointSpeed */
  function update(j, angle, jointSpeed) {
    if (mode[j] === CYCLE) {
      if (active[j] && phase[j] >= activeTime[j]) { active[j] = 0; phase[j] = 0; }
      else if (!active[j] && phase[j] >= restTime[j]) { active[j] = 1; phase[j] = 0; stuck[j] = 0; }
      phase[j] += 1;
    }
    const isActive = mode[j] === ALWAYS_ACTIVE || (mode[j] === CYCLE && active[j] === 1);
    if (!isActive) return 0;

    if (direction[j] > 0 && angle >= upper[j] - LIMIT_TOLERANCE) direction[j] = -1;
    else if (direction[j] < 0 && angle <= lower[j] + LIMIT_TOLERANCE) direction[j] = 1;
    else if (Math.abs(jointSpeed) < MOTIONLESS_SPEED) {
      stuck[j] += 1;
      if (stuck[j] > stuckTime[j]) { direction[j] = -direction[j]; stuck[j] = 0; }
    } else {
      stuck[j] = 0;
    }
    return direction[j] * speed[j];
  }

  return { jointCount: n, lower, upper, update };
}
