// The servo every closed-loop controller drives its joints through: a joint
// angle target becomes a motor speed proportional to the angle error, capped
// by the joint's speed. The motor's torque limit (lib/simulation/simulate.js,
// motorTorques) then decides how fast the joint really turns.

/**
 * @param {number} target  rad
 * @param {number} angle   rad, the joint's angle now
 * @param {number} gain    1/s: motor speed per radian of error
 * @param {number} maxSpeed  rad/s
 * @returns {number} rad/s
 */
export function servoSpeed(target, angle, gain, maxSpeed) {
  const v = gain * (target - angle);
  return v > maxSpeed ? maxSpeed : v < -maxSpeed ? -maxSpeed : v;
}

/** The servo's settings and their rules, shared by the closed-loop kinds. */
export const SERVO_DEFAULTS = Object.freeze({
  /** 1/s: a 0.1 s time constant, a few steps at 60 Hz */
  servoGain: 10,
  /** rad/s: the top of the report's rotationSpeed range */
  maxSpeed: 6,
});
