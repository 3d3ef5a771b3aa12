// What a simulation measures after each step: the head's position and
// progress for every fitness profile, and only on request the torso's tilt,
// the motors' work, and a full per-step record for the gait metrics. Each
// extra reading is a call across the JS–WASM boundary per step, so the
// report's profile, which needs none of them, pays for none.
import { SkelevoError } from './errors.js';

/**
 * @typedef {object} ProbeNeeds
 * @property {boolean} [torso]  the torso's tilt from its starting angle, each step
 * @property {boolean} [work]   the motors' mechanical work, Σ|τ ω| dt
 * @property {boolean} [gait]   a full record for gaitMetrics() (implies torso and work)
 */

/**
 * @typedef {object} Measurements  the state after the last step (reused: read, do not keep)
 * @property {number} step         steps taken
 * @property {number} x0           the head's starting x, m
 * @property {number} headY0       the head's starting height, m
 * @property {number} headX        m
 * @property {number} headY        m
 * @property {number} dx           the head's x change over the last step, m
 * @property {number} distance     headX − x0, m
 * @property {number} maxDistance  the largest distance so far (>= 0), m
 * @property {number} travel       the head's movement over the last step, m
 * @property {boolean} headTouched
 * @property {boolean} goalReached distance >= the goal distance
 * @property {number} tilt         the torso's rotation from its start, unwrapped, rad (with needs.torso)
 * @property {number} work         J so far (with needs.work)
 */

/**
 * @param {import('./physics-adapter.js').World} world
 * @param {{ bodies: number[], head: number, joints: number[] }} creature
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {ProbeNeeds} needs
 * @param {{ timeStep: number, maxSteps: number, jointSpeeds: Float64Array, jointAngles: Float64Array }} context
 *   jointSpeeds/jointAngles: the simulation's own readings after each step, shared so that
 *   nothing is read from the engine twice
 */
export function createProbe(world, creature, model, needs, { timeStep, maxSteps, jointSpeeds, jointAngles }) {
  const gait = Boolean(needs.gait);
  const torso = gait || Boolean(needs.torso);
  const work = gait || Boolean(needs.work);
  const pose = new Float64Array(3);
  const { head, joints, bodies } = creature;
  const bones = model.bones.length;
  const nJoints = joints.length;
  /** @type {Measurements} */
  const m = {
    step: 0, x0: 0, headY0: 0, headX: 0, headY: 0, dx: 0, distance: 0, maxDistance: 0, travel: 0,
    headTouched: false, goalReached: false, tilt: 0, work: 0,
  };
  let lastAngle = 0;
  const record = gait ? {
    headX: new Float64Array(maxSteps + 1), headY: new Float64Array(maxSteps + 1), torsoAngle: new Float64Array(maxSteps + 1),
    contacts: new Uint8Array(maxSteps * bones), jointAngles: new Float64Array(maxSteps * nJoints),
  } : null;

  function readTorso() {
    world.readPose(bodies[0], pose, 0);
    return pose[2];
  }

  return {
    m,
    /** Reads the starting state (before the first step). */
    start() {
      world.readPose(head, pose, 0);
      m.x0 = m.headX = pose[0];
      m.headY0 = m.headY = pose[1];
      if (torso) lastAngle = readTorso();
      if (record) { record.headX[0] = m.headX; record.headY[0] = m.headY; record.torsoAngle[0] = lastAngle; }
    },
    /** Reads the state after a step; `goal` is the goal distance. */
    afterStep(goal) {
      world.readPose(head, pose, 0);
      m.step += 1;
      m.travel = Math.hypot(pose[0] - m.headX, pose[1] - m.headY);
      m.dx = pose[0] - m.headX;
      m.headX = pose[0];
      m.headY = pose[1];
      // as the report's loop computed them, so its fitness stays bit-identical
      m.distance = pose[0] - m.x0;
      if (m.distance > m.maxDistance) m.maxDistance = m.distance;
      m.headTouched = world.isTouchingGround(head);
      m.goalReached = m.distance >= goal;
      if (torso) {
        const a = readTorso();
        let d = (a - lastAngle) % (2 * Math.PI);
        if (d > Math.PI) d -= 2 * Math.PI; else if (d <= -Math.PI) d += 2 * Math.PI;
        m.tilt += d;
        lastAngle = a;
      }
      if (work) {
        let w = 0;
        for (let j = 0; j < nJoints; j++) w += Math.abs(world.getMotorTorque(joints[j]) * jointSpeeds[j]);
        m.work += w * timeStep;
      }
      if (record) {
        const k = m.step;
        record.headX[k] = m.headX;
        record.headY[k] = m.headY;
        record.torsoAngle[k] = lastAngle;
        for (let b = 0; b < bones; b++) record.contacts[(k - 1) * bones + b] = world.isTouchingGround(bodies[b]) ? 1 : 0;
        record.jointAngles.set(jointAngles, (k - 1) * nJoints);
      }
    },
    /**
     * The gait record of the steps taken (needs.gait).
     * @returns {import('./gait.js').GaitRecord}
     */
    gaitRecord() {
      if (!record) throw new SkelevoError('the gait record was not asked for (needs.gait)');
      const n = m.step;
      const g = model.world.gravity;
      return {
        timeStep, steps: n, bones: model.bones.map((b) => b.id), joints: nJoints, goal: model.goal.distance,
        mass: model.mass, gravity: Math.hypot(g[0], g[1]),
        headX: record.headX.subarray(0, n + 1), headY: record.headY.subarray(0, n + 1), torsoAngle: record.torsoAngle.subarray(0, n + 1),
        contacts: record.contacts.subarray(0, n * bones), jointAngles: record.jointAngles.subarray(0, n * nJoints), work: m.work,
      };
    },
  };
}
