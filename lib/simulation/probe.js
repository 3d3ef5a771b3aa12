// What a simulation measures after each step: the head's position and
// progress for every fitness profile, and only on request the torso's tilt,
// the motors' work, the tasks' readings (clearance, height climbed, contact
// with obstacles), and a full per-step record for the gait metrics. Each
// extra reading is a call across the JS–WASM boundary per step, so the
// report's profile, which needs none of them, pays for none.
//
// Over terrain, the head's height is measured above the ground under it,
// not above y = 0: uprightness asks whether the creature stands, and a
// creature on a hilltop stands no taller than in the valley. (On level
// ground the two are the same number.) The ground under the head rather
// than under the feet, because it costs one look-up and no engine reads;
// on stairs the head may be over a higher step than the feet, which lowers
// its height by at most a step (a tenth of the creature's size by default).
import { SkelevoError } from '../support/errors.js';
import { heightAt } from '../terrain/geometry.js';
import { cos, sin } from '../math/index.js';

/**
 * @typedef {object} ProbeNeeds
 * @property {boolean} [torso]  the torso's tilt from its starting angle, each step
 * @property {boolean} [work]   the motors' mechanical work, Σ|τ ω| dt
 * @property {boolean} [gait]   a full record for gaitMetrics() (implies torso and work)
 * @property {boolean} [clearance]  the lowest point's clearance above the ground (the jump task)
 * @property {boolean} [climb]  the highest the creature has stood (the climb task)
 * @property {boolean} [obstacles]  steps with a body touching an obstacle (the obstacles task)
 * @property {boolean} [effort]  the motors' squared torques, each over the creature's weight times its bone's length
 */

/**
 * @typedef {object} Measurements  the state after the last step (reused: read, do not keep)
 * @property {number} step         steps taken
 * @property {number} x0           the head's starting x, m
 * @property {number} headY0       the head's starting height above the ground under it, m
 * @property {number} headX        m
 * @property {number} headY        the head's height above the ground under it, m (on level ground, its y)
 * @property {number} dx           the head's x change over the last step, m
 * @property {number} distance     headX − x0, m
 * @property {number} maxDistance  the largest distance so far (>= 0), m
 * @property {number} travel       the head's movement over the last step, m
 * @property {boolean} headTouched
 * @property {boolean} goalReached distance >= the goal distance
 * @property {number} tilt         the torso's rotation from its start, unwrapped, rad (with needs.torso)
 * @property {number} torsoX       the torso centre's x, m (with needs.torso)
 * @property {number} torsoX0      its starting x, m (with needs.torso)
 * @property {number} torsoY0      its starting height above the ground under it, m (with needs.torso)
 * @property {number} work         J so far (with needs.work)
 * @property {number} clearance    m: the creature's lowest point above the ground under it (with needs.clearance)
 * @property {number} maxClearance m: the largest clearance since the creature first touched the ground
 * @property {number} climbed      m: the highest its lowest point has stood, touching the ground, above
 *   the ground under its head at the start (with needs.climb)
 * @property {number} obstacleSteps  steps after which some body touched an obstacle (with needs.obstacles)
 * @property {number} effort       Σ over steps of the mean over joints of (τ / (m g ℓ))², τ a joint's motor torque,
 *   m g the creature's weight, ℓ the length of the bone it drives, each step's capped at 1 (with needs.effort)
 */

/**
 * @param {import('./physics-adapter.js').World} world
 * @param {{ bodies: number[], head: number, joints: number[] }} creature
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ProbeNeeds} needs
 * @param {{ timeStep: number, maxSteps: number, jointSpeeds: Float64Array, jointAngles: Float64Array,
 *   terrain?: import('../terrain/index.js').Terrain | null }} context
 *   jointSpeeds/jointAngles: the simulation's own readings after each step, shared so that
 *   nothing is read from the engine twice; terrain: the ground heights are measured from (null: y = 0)
 */
export function createProbe(world, creature, model, needs, { timeStep, maxSteps, jointSpeeds, jointAngles, terrain = null }) {
  const gait = Boolean(needs.gait);
  const torso = gait || Boolean(needs.torso);
  const work = gait || Boolean(needs.work);
  const clearance = Boolean(needs.clearance);
  const climb = Boolean(needs.climb);
  const obstacles = Boolean(needs.obstacles) && Boolean(terrain?.obstacles.length);
  const effort = Boolean(needs.effort);
  const gravity = Math.hypot(model.world.gravity[0], model.world.gravity[1]) || 10;
  const torqueScale = model.joints.map((j) => 1 / (model.mass * gravity * 2 * model.bones[j.child].halfLength));
  const surface = terrain?.surface ?? null;
  const pose = new Float64Array(3);
  const { head, joints, bodies } = creature;
  const bones = model.bones.length;
  const nJoints = joints.length;
  /** @type {Measurements} */
  const m = {
    step: 0, x0: 0, headY0: 0, headX: 0, headY: 0, dx: 0, distance: 0, maxDistance: 0, travel: 0,
    headTouched: false, goalReached: false, tilt: 0, torsoX: 0, torsoX0: 0, torsoY0: 0, work: 0,
    clearance: 0, maxClearance: 0, climbed: 0, obstacleSteps: 0, effort: 0,
  };
  // the head's y as the engine reports it, for its travel over a step
  let lastY = 0;
  let lastAngle = 0;
  // clearance counts from the creature's first contact with the ground: a
  // creature drawn in the air is not jumping
  let landed = false;
  let climbBase = 0;
  let climbBest = -Infinity;
  const shapes = [...model.bones.map((b) => ({ halfLength: b.halfLength, halfWidth: b.halfWidth, radius: 0 })),
    { halfLength: 0, halfWidth: 0, radius: model.head.radius }];
  const lowest = { x: 0, y: 0, clearance: 0 };
  /** The creature's lowest point (its x and y), and its least clearance over the ground. */
  function readLowest() {
    lowest.y = Infinity;
    lowest.clearance = Infinity;
    for (let b = 0; b < bodies.length; b++) {
      world.readPose(bodies[b], pose, 0);
      const s = shapes[b];
      let x = pose[0];
      let y = pose[1] - s.radius;
      if (s.radius === 0) {
        // the box's lowest corner
        const c = cos(pose[2]), sn = sin(pose[2]);
        const u = sn > 0 ? -1 : 1, v = c > 0 ? -1 : 1;
        x += u * s.halfLength * c - v * s.halfWidth * sn;
        y += u * s.halfLength * sn + v * s.halfWidth * c;
      }
      const ground = surface ? heightAt(surface, x) : 0;
      if (y - ground < lowest.clearance) lowest.clearance = y - ground;
      if (y < lowest.y) { lowest.y = y; lowest.x = x; }
    }
    return lowest;
  }
  const touchingAny = () => {
    for (let b = 0; b < bodies.length; b++) if (world.isTouchingGround(bodies[b])) return true;
    return false;
  };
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
      lastY = pose[1];
      m.headY0 = m.headY = surface ? pose[1] - heightAt(surface, pose[0]) : pose[1];
      if (climb) climbBase = surface ? heightAt(surface, pose[0]) : 0;
      if (torso) {
        lastAngle = readTorso();
        m.torsoX0 = m.torsoX = pose[0];
        m.torsoY0 = surface ? pose[1] - heightAt(surface, pose[0]) : pose[1];
      }
      if (record) { record.headX[0] = m.headX; record.headY[0] = m.headY; record.torsoAngle[0] = lastAngle; }
    },
    /** Reads the state after a step; `goal` is the goal distance. @param {number} goal m */
    afterStep(goal) {
      world.readPose(head, pose, 0);
      m.step += 1;
      // sqrt, not Math.hypot, which guards against an overflow no step comes
      // near and costs some 300 instructions more, every step. travel only
      // feeds the explosion guard, so its last bit does not matter.
      m.dx = pose[0] - m.headX;
      const dy = pose[1] - lastY;
      m.travel = Math.sqrt(m.dx * m.dx + dy * dy);
      m.headX = pose[0];
      lastY = pose[1];
      m.headY = surface ? pose[1] - heightAt(surface, pose[0]) : pose[1];
      // as the report's loop computed them, so its fitness stays bit-identical
      m.distance = pose[0] - m.x0;
      if (m.distance > m.maxDistance) m.maxDistance = m.distance;
      m.headTouched = world.isTouchingGround(head);
      m.goalReached = m.distance >= goal;
      if (torso) {
        const a = readTorso();
        m.torsoX = pose[0];
        let d = (a - lastAngle) % (2 * Math.PI);
        if (d > Math.PI) d -= 2 * Math.PI; else if (d <= -Math.PI) d += 2 * Math.PI;
        m.tilt += d;
        lastAngle = a;
      }
      if (clearance || climb) {
        const low = readLowest();
        if (clearance) {
          m.clearance = low.clearance;
          if (!landed) landed = touchingAny();
          else if (low.clearance > m.maxClearance) m.maxClearance = low.clearance;
        }
        // Only a new best needs the contact check that tells standing from
        // flying: the reads stay rare once the creature has found its level.
        if (climb && low.y > climbBest && touchingAny()) {
          climbBest = low.y;
          m.climbed = Math.max(0, low.y - climbBase);
        }
      }
      if (obstacles) {
        for (let b = 0; b < bodies.length; b++) {
          if (world.isTouchingObstacle(bodies[b])) { m.obstacleSteps += 1; break; }
        }
      }
      if (effort) {
        let e = 0;
        for (let j = 0; j < nJoints; j++) { const q = world.getMotorTorque(joints[j]) * torqueScale[j]; e += q * q; }
        // each step's mean capped at 1: a motor at the creature's weight times its bone's length
        if (nJoints > 0) m.effort += e > nJoints ? 1 : e / nJoints;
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
     * @returns {import('../gait/metrics.js').GaitRecord}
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
