// One evaluation: build the creature in a fresh world, drive its joints with
// the controller step by step, measure the head, free the world. Engine
// access goes only through the adapter contract (physics-adapter.js).
import { createController } from './controller.js';
import { computeFitness, failedFitness, DEFAULT_FITNESS_WEIGHTS } from './fitness.js';
import { createRecorder } from './trajectory.js';
import { refuseUnknown } from './options.js';

/**
 * @typedef {object} SimulationOptions
 * @property {number} timeStep            s (1/60)
 * @property {number} velocityIterations  (8)
 * @property {number} positionIterations  (3)
 * @property {number} maxSteps            evaluation length limit (1200 = 20 s)
 * @property {number} motorStrength       motor torque scale, see motorTorques()
 * @property {import('./fitness.js').FitnessWeights} fitnessWeights
 * @property {number} [recordEvery]       record a pose every k steps (0/absent: no trajectory)
 */

export const SIMULATION_DEFAULTS = Object.freeze({
  timeStep: 1 / 60,
  velocityIterations: 8,
  positionIterations: 3,
  maxSteps: 1200,
  motorStrength: 10,
  fitnessWeights: DEFAULT_FITNESS_WEIGHTS,
});

const SIMULATION_OPTIONS = Object.freeze([...Object.keys(SIMULATION_DEFAULTS), 'recordEvery']);

// Physics guards. A solver that has blown up shows NaN or infinite
// coordinates, positions far beyond any walk, or a head moving faster than
// any creature does; the evaluation then ends as a 'physics-explosion' with
// the failed fitness instead of feeding nonsense to the GA.
const ABSURD_POSITION = 1e4;      // m from the origin
const ABSURD_HEAD_TRAVEL = 1;     // m in one step (60 m/s at 60 Hz)
const BODY_CHECK_EVERY = 30;      // steps between checks of every body

/** Standard gravity used to scale motor torque, m/s² (not the world's: a
 * zero-gravity world still needs motors that move). */
const TORQUE_GRAVITY = 10;

/**
 * Motor torque for each joint (N·m). The report fixed one torque for every
 * joint and found that big bones then could not move while small ones went
 * "haywire". Ours scales with what the joint has to move: the creature's
 * whole weight (a leg lifts the body) acting at the length of the driven bone,
 *   torque_j = motorStrength × totalMass × 10 m/s² × length(bone j),
 * so a long leg of a heavy creature and a short fin of a light one are both
 * strong enough to lift, and neither is strong enough to fling.
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {number} motorStrength
 */
export function motorTorques(model, motorStrength) {
  return model.joints.map((j) => motorStrength * model.mass * TORQUE_GRAVITY * 2 * model.bones[j.child].halfLength);
}

/**
 * Adds the creature to a world. Body ids: bones in model order, then the head.
 * @param {import('./physics-adapter.js').World} world
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {{ lower: ArrayLike<number>, upper: ArrayLike<number> }} limits  per joint
 * @param {number[]} torques  per joint
 * @returns {{ bodies: number[], head: number, joints: number[] }}
 */
export function buildCreature(world, model, limits, torques) {
  world.addGround({ friction: model.world.groundFriction });
  const bodies = model.bones.map((b) => world.addBox({
    x: b.x, y: b.y, angle: b.angle, halfLength: b.halfLength, halfWidth: b.halfWidth,
    density: b.density, friction: b.friction,
  }));
  const h = model.head;
  const head = world.addCircle({ x: h.x, y: h.y, radius: h.radius, density: h.density, friction: h.friction });
  const joints = model.joints.map((j, k) => world.addRevoluteJoint({
    bodyA: bodies[j.parent], bodyB: bodies[j.child], x: j.x, y: j.y,
    lowerAngle: limits.lower[k], upperAngle: limits.upper[k],
    enableMotor: true, maxMotorTorque: torques[k], motorSpeed: 0,
  }));
  // The head joint is locked (both limits 0) and has no motor: the report's
  // "constrained to not rotate".
  world.addRevoluteJoint({
    bodyA: bodies[0], bodyB: head, x: h.x, y: h.y,
    lowerAngle: 0, upperAngle: 0, enableMotor: false, maxMotorTorque: 0, motorSpeed: 0,
  });
  return { bodies: [...bodies, head], head, joints };
}

/**
 * @typedef {object} SimulationResult
 * @property {import('./fitness.js').FitnessTerms} fitness
 * @property {number} steps
 * @property {boolean} goalReached
 * @property {boolean} headTouched
 * @property {number} maxDistance    m
 * @property {number} finalDistance  m
 * @property {string} [failed]       why the evaluation failed, if it did
 * @property {import('./trajectory.js').Trajectory} [trajectory]
 */

/**
 * Simulates one chromosome on one skeleton.
 * @param {import('./physics-adapter.js').Engine} engine
 * @param {import('./skeleton.js').SkeletonModel} model
 * @param {ArrayLike<number>} chromosome  already validated against the model
 * @param {Partial<SimulationOptions>} [options]
 * @returns {SimulationResult}
 */
export function simulate(engine, model, chromosome, options = {}) {
  refuseUnknown(options, SIMULATION_OPTIONS);
  const o = { ...SIMULATION_DEFAULTS, ...options };
  const controller = createController(chromosome);
  const world = engine.createWorld({
    gravity: model.world.gravity, timeStep: o.timeStep,
    velocityIterations: o.velocityIterations, positionIterations: o.positionIterations,
  });
  try {
    const creature = buildCreature(world, model, controller, motorTorques(model, o.motorStrength));
    const { head, joints } = creature;
    const recorder = o.recordEvery > 0 ? createRecorder(model, creature.bodies.length, o.recordEvery, o.timeStep) : null;
    const pose = new Float64Array(3);
    const all = new Float64Array(creature.bodies.length * 3);
    world.readPose(head, pose, 0);
    const x0 = pose[0];
    let lastX = pose[0];
    let lastY = pose[1];
    const exploded = () => {
      for (let b = 0; b < creature.bodies.length; b++) world.readPose(creature.bodies[b], all, b * 3);
      for (let i = 0; i < all.length; i++) if (!(Math.abs(all[i]) < ABSURD_POSITION)) return true;
      return false;
    };
    const goal = model.goal.distance;
    let maxDistance = 0;
    let distance = 0;
    let steps = 0;
    let headTouched = false;
    let goalReached = false;
    let failed;
    recorder?.capture(world, creature.bodies, 0, false);

    while (steps < o.maxSteps) {
      for (let j = 0; j < joints.length; j++) {
        const id = joints[j];
        world.setMotorSpeed(id, controller.update(j, world.getJointAngle(id), world.getJointSpeed(id)));
      }
      world.step();
      steps += 1;
      world.readPose(head, pose, 0);
      const travel = Math.hypot(pose[0] - lastX, pose[1] - lastY);
      lastX = pose[0];
      lastY = pose[1];
      if (!(Math.abs(pose[0]) < ABSURD_POSITION && Math.abs(pose[1]) < ABSURD_POSITION && travel < ABSURD_HEAD_TRAVEL)
        || (steps % BODY_CHECK_EVERY === 0 && exploded())) {
        failed = 'physics-explosion';
        break;
      }
      distance = pose[0] - x0;
      if (distance > maxDistance) maxDistance = distance;
      headTouched = world.isTouchingGround(head);
      goalReached = distance >= goal;
      const last = headTouched || goalReached || steps === o.maxSteps;
      if (recorder && (last || steps % o.recordEvery === 0)) recorder.capture(world, creature.bodies, steps, headTouched);
      if (headTouched || goalReached) break;
    }

    if (!failed && exploded()) failed = 'physics-explosion';
    const fitness = failed
      ? failedFitness(o.maxSteps, o.fitnessWeights)
      : computeFitness({ maxDistance, finalDistance: distance, headTouched, steps }, goal, o.fitnessWeights);
    /** @type {SimulationResult} */
    const result = { fitness, steps, goalReached, headTouched, maxDistance, finalDistance: distance };
    if (failed) result.failed = failed;
    if (recorder) result.trajectory = recorder.finish();
    return result;
  } finally {
    world.destroy();
  }
}
