// What a closed-loop controller can sense, read from the world through the
// adapter contract once per step, before the controller acts. Only what the
// controller asked for is read: every reading is a call across the JS–WASM
// boundary.

/**
 * @typedef {object} SenseNeeds
 * @property {boolean} [torso]     the torso's tilt and angular speed
 * @property {boolean} [contacts]  every bone's ground contact
 * @property {boolean} [head]      the head's height and velocity
 * @property {boolean} [bodies]    every body's pose and velocity (bones in model order, then the head)
 * @property {boolean} [torques]   the torque each joint's motor applied over the last step
 */

/**
 * @typedef {object} Senses  the state after the last step (reused: read, do not keep)
 * @property {number} step        steps taken
 * @property {number} time        s
 * @property {Float64Array} angles  each joint's angle, rad (the simulation's own reading)
 * @property {Float64Array} speeds  each joint's speed, rad/s
 * @property {number} tilt        the torso's rotation from its starting angle, unwrapped, rad, counter-clockwise
 * @property {number} torsoSpeed  the torso's angular speed, rad/s
 * @property {Uint8Array} contacts  1 where bone b touches the ground
 * @property {number} headHeight  the head's height above its start, m
 * @property {number} headVx      m/s
 * @property {number} headVy      m/s
 * @property {Float64Array} poses       per body x, y, angle (with needs.bodies)
 * @property {Float64Array} velocities  per body vx, vy, ω (with needs.bodies)
 * @property {number} targetSpeed  m/s: the forward speed the fitness profile asks for, NaN where it asks for none
 *   (set by the simulation, not read from the world)
 * @property {Float64Array} torques  per joint, N·m on its child bone, counter-clockwise positive (with needs.torques)
 * @property {() => void} read    reads the state (called by the simulation before each step)
 */

/**
 * @param {import('../simulation/physics-adapter.js').World} world
 * @param {{ bodies: number[], head: number, joints?: number[] }} creature  bones in model order, then the head
 * @param {SenseNeeds} needs
 * @param {{ bones: number, timeStep: number, angles: Float64Array, speeds: Float64Array }} context
 * @returns {Senses}
 */
export function createSenses(world, creature, needs, { bones, timeStep, angles, speeds }) {
  const { bodies, head, joints = [] } = creature;
  const torso = bodies[0];
  const buf = new Float64Array(3);
  let lastAngle = NaN;
  let headY0 = NaN;
  /** @type {Senses} */
  const s = {
    step: -1, time: 0, angles, speeds, tilt: 0, torsoSpeed: 0, contacts: new Uint8Array(bones),
    headHeight: 0, headVx: 0, headVy: 0, targetSpeed: NaN,
    poses: new Float64Array(needs.bodies ? bodies.length * 3 : 0),
    velocities: new Float64Array(needs.bodies ? bodies.length * 3 : 0),
    torques: new Float64Array(needs.torques ? joints.length : 0),
    read() {
      s.step += 1;
      s.time = s.step * timeStep;
      if (needs.torso) {
        world.readPose(torso, buf, 0);
        const a = buf[2];
        if (Number.isNaN(lastAngle)) lastAngle = a;
        let d = (a - lastAngle) % (2 * Math.PI);
        if (d > Math.PI) d -= 2 * Math.PI; else if (d <= -Math.PI) d += 2 * Math.PI;
        s.tilt += d;
        lastAngle = a;
        world.readVelocity(torso, buf, 0);
        s.torsoSpeed = buf[2];
      }
      if (needs.contacts) for (let b = 0; b < bones; b++) s.contacts[b] = world.isTouchingGround(bodies[b]) ? 1 : 0;
      if (needs.head) {
        world.readPose(head, buf, 0);
        if (Number.isNaN(headY0)) headY0 = buf[1];
        s.headHeight = buf[1] - headY0;
        world.readVelocity(head, buf, 0);
        s.headVx = buf[0];
        s.headVy = buf[1];
      }
      if (needs.torques) for (let j = 0; j < joints.length; j++) s.torques[j] = world.getMotorTorque(joints[j]);
      if (needs.bodies) {
        for (let b = 0; b < bodies.length; b++) { world.readPose(bodies[b], s.poses, 3 * b); world.readVelocity(bodies[b], s.velocities, 3 * b); }
      }
    },
  };
  return s;
}
