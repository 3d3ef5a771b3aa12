// Recorded trajectories: the poses of every body at chosen steps, plus what a
// renderer needs to draw them (shapes, goal, head contact), and nothing that
// needs the physics engine to read back.

/**
 * @typedef {object} Trajectory
 * @property {number} timeStep   s per physics step
 * @property {number} every      steps between recorded frames (the last frame may be closer)
 * @property {{ kind: 'box' | 'circle', id: string, parent: number, halfLength?: number, halfWidth?: number, radius?: number }[]} bodies
 *   bones in skeleton order, then the head; `parent` is the index of the body
 *   it is jointed to (-1 for the torso), the joint sitting at a bone's `from` end
 * @property {number} goalX      world x of the goal line
 * @property {number} startX     world x of the head at the start
 * @property {number} frameCount
 * @property {Int32Array} steps        step number of each frame
 * @property {Float64Array} poses      frameCount × bodies × [x, y, angle]
 * @property {Uint8Array} headContact  1 where the head touched the ground
 * @property {{ kind: string, seed: number | null, ground: Float64Array, obstacles: Float64Array[], surface?: Float64Array } | null} terrain
 *   the ground the creature moved on (lib/terrain/), or null for the plane y = 0
 */

/**
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {number} bodyCount
 * @param {number} every
 * @param {number} timeStep
 * @param {import('../terrain/index.js').Terrain | null} [terrain]
 */
export function createRecorder(model, bodyCount, every, timeStep, terrain = null) {
  /** @type {import('./trajectory.js').Trajectory['bodies']} */
  const bodies = [
    ...model.bones.map((b) => ({ kind: /** @type {const} */ ('box'), id: b.id, parent: b.parent, halfLength: b.halfLength, halfWidth: b.halfWidth })),
    { kind: 'circle', id: 'head', parent: 0, radius: model.head.radius },
  ];
  const poses = [];
  const steps = [];
  const contact = [];
  const buf = new Float64Array(bodyCount * 3);
  return {
    capture(world, ids, step, headContact) {
      for (let i = 0; i < ids.length; i++) world.readPose(ids[i], buf, i * 3);
      for (let i = 0; i < buf.length; i++) poses.push(buf[i]);
      steps.push(step);
      contact.push(headContact ? 1 : 0);
    },
    /** @returns {Trajectory} */
    finish() {
      return {
        timeStep, every, bodies, goalX: model.head.x + model.goal.distance, startX: model.head.x,
        frameCount: steps.length,
        steps: Int32Array.from(steps), poses: Float64Array.from(poses), headContact: Uint8Array.from(contact),
        terrain: terrain && { kind: terrain.kind, seed: terrain.seed, ground: terrain.ground, obstacles: terrain.obstacles, surface: terrain.surface },
      };
    },
  };
}

/**
 * A 64-bit FNV-1a hash (hex) of a trajectory's exact bits: two trajectories
 * hash alike only if every recorded coordinate is bit-identical.
 * @param {Trajectory} t
 */
export function trajectoryHash(t) {
  let h = 0xcbf29ce484222325n;
  const prime = 0x100000001b3n;
  const mask = 0xffffffffffffffffn;
  const bytes = new Uint8Array(t.poses.buffer, t.poses.byteOffset, t.poses.byteLength);
  // Hash 8 bytes at a time as one BigInt word: same bits, fewer BigInt ops.
  const words = new BigUint64Array(bytes.slice().buffer);
  for (const w of words) h = ((h ^ w) * prime) & mask;
  for (const s of t.steps) h = ((h ^ BigInt(s)) * prime) & mask;
  return h.toString(16).padStart(16, '0');
}

/**
 * The first `seconds` of a trajectory (its frames at steps up to that time).
 * @param {Trajectory} t
 * @param {number} seconds
 * @returns {Trajectory}
 */
export function clipTrajectory(t, seconds) {
  let n = 0;
  while (n < t.frameCount && t.steps[n] * t.timeStep <= seconds + 1e-9) n += 1;
  n = Math.max(1, n);
  if (n === t.frameCount) return t;
  const per = t.bodies.length * 3;
  return { ...t, frameCount: n, steps: t.steps.slice(0, n), poses: t.poses.slice(0, n * per), headContact: t.headContact.slice(0, n) };
}
