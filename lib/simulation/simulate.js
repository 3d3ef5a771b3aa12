// One evaluation: build the creature in a fresh world, drive its joints with
// the controller step by step, measure what the fitness profile needs,
// score it, free the world. Engine access goes only through the adapter
// contract (physics-adapter.js); which terms are scored, and when an
// evaluation ends, is the profile's (lib/fitness/).
import { createControllerFor } from '../controllers/index.js';
import { createSenses } from '../controllers/senses.js';
import { drawPerturbations } from './perturbation.js';
import { DEFAULT_FITNESS_WEIGHTS, resolveScoring } from '../fitness/index.js';
import { resolveTask, DEFAULT_TASK } from '../fitness/tasks.js';
import { termContext } from '../fitness/terms.js';
import { terrainFor, sampleSeeds } from '../creature/ground.js';
import { createRecorder } from './trajectory.js';
import { createProbe } from './probe.js';
import { gaitMetrics } from '../gait/metrics.js';
import { gaitDescriptor } from '../gait/descriptors.js';
import { refuseUnknown } from '../support/options.js';
import { naturalTime } from '../creature/scale.js';
import { bodyFacts } from '../creature/body-facts.js';
import { bodyPlan, BODY_MEASURES } from '../creature/body.js';

/**
 * @typedef {object} SimulationOptions
 * @property {number} timeStep            s (1/60)
 * @property {number} velocityIterations  (8)
 * @property {number} positionIterations  (3)
 * @property {number} maxSteps            evaluation length limit (1200 = 20 s)
 * @property {number} motorStrength       motor torque scale, see motorTorques()
 * @property {number} [jointSpeed]        the motors' top speed in radians per natural time √(size/g)
 *   (lib/creature/scale.js), whatever the controller asks; absent: the controller's own limits only
 * @property {Parameters<typeof import('../fitness/index.js').resolveProfile>[0]} fitness  the fitness profile: a built-in name
 *   or a definition (see lib/fitness/)
 * @property {Record<string, number>} fitnessWeights  the profile's weights
 * @property {Record<string, unknown>} [fitnessSettings]  the profile's own settings, for a profile that has them
 * @property {string} task               what the creature is asked to do (lib/fitness/tasks.js): 'distance'
 * @property {number} terrainSamples     score over this many terrain seeds, the terrain's own and the
 *   ones after it (1): the fitness is the mean over them, the goal reached only if it is on every one
 * @property {number} [terrainSeed]       the first seed instead of the terrain's own (an unseen track)
 * @property {number} [recordEvery]       record a pose every k steps (0/absent: no trajectory)
 * @property {boolean} [contacts]         with recordEvery: also record where each bone touches the ground, and the
 *   legs (the trajectory's `contacts` and `legs`), for the feet (lib/gait/feet.js)
 * @property {boolean} [gait]             also measure the gait metrics (result.gait)
 * @property {string[]} [descriptor]     behaviour measures to compute from the gait (result.descriptor;
 *   lib/gait/descriptors.js), for MAP-Elites
 * @property {import('../controllers/index.js').ControllerSpec} [controller]  what drives the joints (absent: the report's open loop)
 * @property {import('./perturbation.js').Perturbation} [perturbation]  disturb this trial
 * @property {{ trials: number, seed: number }} [perturbTrain]  score the worst of this many disturbed trials
 * @property {import('../creature/body.js').BodySpec} [body]  an evolving body: the chromosome ends with its genes
 *   (lib/creature/body.js), and the creature simulated is the body they describe, built from the drawn one
 */

export const SIMULATION_DEFAULTS = Object.freeze({
  timeStep: 1 / 60,
  velocityIterations: 8,
  positionIterations: 3,
  maxSteps: 1200,
  motorStrength: 10,
  fitness: 'report',
  fitnessWeights: DEFAULT_FITNESS_WEIGHTS,
  task: DEFAULT_TASK,
  terrainSamples: 1,
});

const SIMULATION_OPTIONS = Object.freeze([...Object.keys(SIMULATION_DEFAULTS), 'fitnessSettings', 'jointSpeed', 'terrainSeed', 'recordEvery', 'contacts', 'gait', 'descriptor', 'controller', 'perturbation', 'perturbTrain', 'body']);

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
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {number} motorStrength
 */
export function motorTorques(model, motorStrength) {
  return model.joints.map((j) => motorStrength * model.mass * TORQUE_GRAVITY * 2 * model.bones[j.child].halfLength);
}

/** A motor speed within ±cap. @param {number} v @param {number} cap */
const clampSpeed = (v, cap) => (v > cap ? cap : v < -cap ? -cap : v);

/**
 * Adds the ground and the creature to a world. Body ids: bones in model
 * order, then the head.
 * @param {import('./physics-adapter.js').World} world
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {{ lower: ArrayLike<number>, upper: ArrayLike<number> }} limits  per joint
 * @param {number[]} torques  per joint
 * @param {number} [frictionScale]  factor on every contact's friction (a disturbance; see lib/simulation/perturbation.js)
 * @param {import('../terrain/index.js').Terrain | null} [terrain]  null: the plane y = 0
 * @returns {{ bodies: number[], head: number, joints: number[] }}
 */
export function buildCreature(world, model, limits, torques, frictionScale = 1, terrain = null) {
  const friction = frictionScale === 1 ? model.world.groundFriction : model.world.groundFriction * frictionScale * frictionScale;
  if (!terrain) world.addGround({ friction });
  else {
    world.addTerrain({ points: terrain.ground, friction });
    for (const o of terrain.obstacles) world.addTerrain({ points: o, friction, obstacle: true });
  }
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
 * @property {import('../fitness/index.js').FitnessTerms} fitness
 * @property {number} steps
 * @property {boolean} goalReached
 * @property {boolean} headTouched
 * @property {number} maxDistance    m
 * @property {number} finalDistance  m
 * @property {string} [failed]       why the evaluation failed, if it did
 * @property {import('./trajectory.js').Trajectory} [trajectory]
 * @property {import('../gait/metrics.js').GaitMetrics} [gait]  with options.gait
 * @property {number[]} [descriptor]  with options.descriptor: one number per name, NaN for a name that is not a gait measure
 * @property {{ seed: number | null, goalReached: boolean, total: number, maxDistance: number, steps: number }[]} [samples]
 *   with terrainSamples > 1: each terrain seed's own outcome
 */

/**
 * Simulates one chromosome on one skeleton: on its terrain, or over
 * `terrainSamples` seeds of it. With several, the fitness terms are the
 * means over the seeds, steps their sum, the goal reached only if it is on
 * every seed, the head touched if it is on any, and the trajectory, gait and
 * descriptor those of the first seed; an evaluation that fails on one seed fails.
 * @param {import('./physics-adapter.js').Engine} engine
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ArrayLike<number>} chromosome  already validated against the model
 * @param {Partial<SimulationOptions>} [options]
 * @returns {SimulationResult}
 */
export function simulate(engine, model, chromosome, options = {}) {
  refuseUnknown(options, SIMULATION_OPTIONS);
  if (options.body) return simulateEvolvedBody(engine, model, chromosome, options);
  if ((options.perturbTrain?.trials ?? 0) > 0) return worstTrial(engine, model, chromosome, options);
  const o = { ...SIMULATION_DEFAULTS, ...options };
  // Weights the caller left out (a task's terms, say) are the profile's own.
  const scoring = resolveScoring(o.fitness, o.task);
  if (scoring.terms.some((t) => t !== 'total' && !(t in o.fitnessWeights))) o.fitnessWeights = { ...scoring.weights, ...o.fitnessWeights };
  const seeds = sampleSeeds(model, o.terrainSamples, o.terrainSeed);
  if (seeds.length === 1) return simulateOn(engine, model, chromosome, o, seeds[0]);
  const runs = seeds.map((seed, k) => simulateOn(engine, model, chromosome, k === 0 ? o : { ...o, recordEvery: 0, contacts: false, gait: false, descriptor: undefined }, seed));
  const failed = runs.find((r) => r.failed);
  /** @param {(r: SimulationResult) => number} f */
  const mean = (f) => runs.reduce((a, r) => a + f(r), 0) / runs.length;
  const fitness = failed ? failed.fitness : /** @type {import('../fitness/index.js').FitnessTerms} */ (
    Object.fromEntries(Object.keys(runs[0].fitness).map((t) => [t, mean((r) => r.fitness[t])])));
  /** @type {SimulationResult} */
  const result = {
    fitness,
    steps: runs.reduce((a, r) => a + r.steps, 0),
    goalReached: runs.every((r) => r.goalReached),
    headTouched: runs.some((r) => r.headTouched),
    maxDistance: mean((r) => r.maxDistance),
    finalDistance: mean((r) => r.finalDistance),
    samples: runs.map((r, k) => ({ seed: seeds[k] ?? null, goalReached: r.goalReached, total: r.fitness.total, maxDistance: r.maxDistance, steps: r.steps })),
  };
  if (failed) result.failed = failed.failed;
  if (runs[0].trajectory) result.trajectory = runs[0].trajectory;
  if (runs[0].gait) result.gait = runs[0].gait;
  if (runs[0].descriptor) result.descriptor = runs[0].descriptor;
  return result;
}

/**
 * Simulates the body a chromosome's body genes describe, driven by its
 * controller genes, exactly as if that body had been drawn: what follows the
 * creature's size and mass (motor torques, speed caps, the natural time, the
 * profile's scales) follows the evolved body's. Its body measures, if the
 * descriptor names any, are filled in here, where both bodies are known.
 * @param {import('./physics-adapter.js').Engine} engine
 * @param {import('../creature/skeleton.js').SkeletonModel} drawn
 * @param {ArrayLike<number>} chromosome
 * @param {Partial<SimulationOptions>} options  with body
 * @returns {SimulationResult}
 */
function simulateEvolvedBody(engine, drawn, chromosome, { body, ...rest }) {
  const plan = bodyPlan(drawn, /** @type {import('../creature/body.js').BodySpec} */ (body)); // called only with one
  const n = chromosome.length - plan.genes.length;
  const evolved = plan.model(Array.prototype.slice.call(chromosome, n));
  const result = simulate(engine, evolved, Array.prototype.slice.call(chromosome, 0, n), rest);
  if (result.descriptor) {
    const names = /** @type {string[]} */ (rest.descriptor); // a result has a descriptor only when asked for one
    result.descriptor = result.descriptor.map((v, k) => (Object.hasOwn(BODY_MEASURES, names[k]) ? BODY_MEASURES[names[k]].measure(evolved, drawn) : v));
  }
  return result;
}

/**
 * One evaluation on the terrain with one seed.
 * @param {import('./physics-adapter.js').Engine} engine
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ArrayLike<number>} chromosome
 * @param {SimulationOptions} o
 * @param {number | undefined} seed
 * @returns {SimulationResult}
 */
function simulateOn(engine, model, chromosome, o, seed) {
  const profile = resolveScoring(o.fitness, o.task);
  const task = resolveTask(o.task);
  const terrain = terrainFor(model, seed);
  const controller = createControllerFor(model, o.controller, chromosome, bodyFacts(model));
  const world = engine.createWorld({
    gravity: model.world.gravity, timeStep: o.timeStep,
    velocityIterations: o.velocityIterations, positionIterations: o.positionIterations,
  });
  try {
    const torques = motorTorques(model, o.motorStrength);
    const creature = buildCreature(world, model, controller, torques, o.perturbation?.frictionScale, terrain);
    const { joints } = creature;
    const recorder = o.recordEvery && o.recordEvery > 0 ? createRecorder(model, creature.bodies.length, o.recordEvery, o.timeStep, terrain, { contacts: Boolean(o.contacts) }) : null;
    // Each joint's angle and speed after the last step: what the controller
    // reads next, and what the probe's work and the gait record use.
    const angles = new Float64Array(joints.length);
    const speeds = new Float64Array(joints.length);
    const readJoints = () => {
      for (let j = 0; j < joints.length; j++) { angles[j] = world.getJointAngle(joints[j]); speeds[j] = world.getJointSpeed(joints[j]); }
    };
    const measureGait = o.gait || Boolean(o.descriptor?.length);
    const probe = createProbe(world, creature, model, measureGait ? { ...profile.needs, gait: true } : profile.needs,
      { timeStep: o.timeStep, maxSteps: o.maxSteps, jointSpeeds: speeds, jointAngles: angles, terrain });
    const run = { maxSteps: o.maxSteps, timeStep: o.timeStep, jointAngles: angles, terrain, settings: o.fitnessSettings };
    const scorer = profile.createScorer(model, o.fitnessWeights, run);
    const { m } = probe;
    const all = new Float64Array(creature.bodies.length * 3);
    const exploded = () => {
      for (let b = 0; b < creature.bodies.length; b++) world.readPose(creature.bodies[b], all, b * 3);
      for (let i = 0; i < all.length; i++) if (!(Math.abs(all[i]) < ABSURD_POSITION)) return true;
      return false;
    };
    const goal = model.goal.distance;
    let failed;
    // The controller senses what it asked for before each step and writes every motor's speed.
    const senses = createSenses(world, creature, controller.needs, { bones: model.bones.length, timeStep: o.timeStep, angles, speeds });
    // the speed the profile asks for, if it asks for one: a controller may steer by it
    const asked = scorer.targetSpeed;
    const command = typeof asked === 'function' ? asked : null;
    senses.targetSpeed = command ? command(0) : typeof asked === 'number' ? asked : NaN;
    const motors = new Float64Array(joints.length);
    // A controller that also sets each motor's torque limit writes them (N·m,
    // each capped at the motor's most); the engine is told only of a change.
    const limits = controller.limitsTorque ? Float64Array.from(torques) : null;
    const lastLimits = limits ? Float64Array.from(torques) : null;
    const pushStep = o.perturbation ? o.perturbation.pushStep : -1;
    const cap = o.jointSpeed && o.jointSpeed > 0 ? o.jointSpeed / naturalTime(model) : 0;
    probe.start();
    readJoints();
    recorder?.capture(world, creature.bodies, 0, false);

    while (m.step < o.maxSteps) {
      senses.read();
      if (command) senses.targetSpeed = command(m.step);
      controller.drive(senses, motors, limits);
      if (limits && lastLimits) { // both or neither
        for (let j = 0; j < joints.length; j++) {
          const limit = limits[j] >= 0 && limits[j] < torques[j] ? limits[j] : limits[j] >= 0 ? torques[j] : 0;
          if (limit !== lastLimits[j]) { world.setMaxMotorTorque(joints[j], limit); lastLimits[j] = limit; }
        }
      }
      if (cap === 0) for (let j = 0; j < joints.length; j++) world.setMotorSpeed(joints[j], motors[j]);
      else for (let j = 0; j < joints.length; j++) world.setMotorSpeed(joints[j], clampSpeed(motors[j], cap));
      if (m.step === pushStep && o.perturbation) world.applyImpulse(creature.bodies[0], o.perturbation.pushImpulse[0], o.perturbation.pushImpulse[1]);
      world.step();
      readJoints();
      probe.afterStep(goal);
      if (!(Math.abs(m.headX) < ABSURD_POSITION && Math.abs(m.headY) < ABSURD_POSITION && m.travel < ABSURD_HEAD_TRAVEL)
        || (m.step % BODY_CHECK_EVERY === 0 && exploded())) {
        failed = 'physics-explosion';
        break;
      }
      const end = scorer.observe(m);
      const last = end || m.step === o.maxSteps;
      // a recorder is made only with recordEvery > 0
      if (recorder && (last || m.step % /** @type {number} */ (o.recordEvery) === 0)) recorder.capture(world, creature.bodies, m.step, m.headTouched);
      if (end) break;
    }

    if (!failed && exploded()) failed = 'physics-explosion';
    const fitness = failed ? profile.failed(o.fitnessWeights, { maxSteps: o.maxSteps }) : scorer.finish(m);
    // The task says what "done" is (the default task, the goal line).
    const goalReached = task.reached(m, termContext(model, run));
    /** @type {SimulationResult} */
    const result = { fitness, steps: m.step, goalReached, headTouched: m.headTouched, maxDistance: m.maxDistance, finalDistance: m.distance };
    if (failed) result.failed = failed;
    if (recorder) result.trajectory = recorder.finish();
    if (measureGait) {
      const gait = gaitMetrics(probe.gaitRecord());
      if (o.gait) result.gait = gait;
      if (o.descriptor?.length) result.descriptor = gaitDescriptor(o.descriptor, gait, model);
    }
    return result;
  } finally {
    world.destroy();
  }
}

/**
 * Scores a chromosome by the worst of several disturbed trials (the first of
 * equals): a gait bred on it has to survive every one of them.
 * @param {import('./physics-adapter.js').Engine} engine
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ArrayLike<number>} chromosome
 * @param {Partial<SimulationOptions>} options  with perturbTrain
 * @returns {SimulationResult}
 */
function worstTrial(engine, model, chromosome, options) {
  const { perturbTrain: given, ...rest } = options;
  const perturbTrain = /** @type {{ trials: number, seed: number }} */ (given); // called only with one
  const timeStep = options.timeStep ?? SIMULATION_DEFAULTS.timeStep;
  let worst = null;
  for (const perturbation of drawPerturbations(model, { trials: perturbTrain.trials, seed: perturbTrain.seed, timeStep, stream: 'train' })) {
    const r = simulate(engine, model, chromosome, { ...rest, perturbation });
    if (worst === null || r.fitness.total < worst.fitness.total) worst = r;
  }
  return /** @type {SimulationResult} */ (worst);
}
