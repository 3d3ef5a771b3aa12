// Recorded trajectories: the poses of every body at chosen steps, plus what a
// renderer needs to draw them (shapes, goal, head contact), and nothing that
// needs the physics engine to read back. On request, also where each bone
// touches the ground and the creature's legs (lib/creature/legs.js), so that
// its feet can be read from the trajectory alone (lib/gait/feet.js).
import { findLegs, alongBone, limbSides } from '../creature/legs.js';

/**
 * @typedef {object} Trajectory
 * @property {number} timeStep   s per physics step
 * @property {number} every      steps between recorded frames (the last frame may be closer)
 * @property {TrajectoryBody[]} bodies
 *   bones in skeleton order, then the head; `parent` is the index of the body
 *   it is jointed to (-1 for the torso), the joint sitting at a bone's `from` end; `side`: of a pair of
 *   mirrored limbs, the near or the far one (lib/creature/legs.js limbSides), which renderers shade apart
 * @property {number} goalX      world x of the goal line
 * @property {number} startX     world x of the head at the start
 * @property {number} frameCount
 * @property {Int32Array} steps        step number of each frame
 * @property {Float64Array} poses      frameCount × bodies × [x, y, angle]
 * @property {Uint8Array} headContact  1 where the head touched the ground
 * @property {{ kind: string, seed: number | null, ground: Float64Array, obstacles: Float64Array[], surface?: Float64Array } | null} terrain
 *   the ground the creature moved on (lib/terrain/), or null for the plane y = 0
 * @property {Float32Array} [contacts]  with contacts recorded: frameCount × bones × 2, where along each bone its
 *   contact points with the ground lie at that frame (the least and the greatest, in units of the bone's half
 *   length from its centre: −1 its `from` end, +1 its `to` end), NaN for a bone that touches nothing
 * @property {TrajectoryLeg[]} [legs]  with contacts recorded: the creature's legs
 */

/**
 * A body as a trajectory draws it: a bone's box (m, half sizes) or the head's circle, told apart by `kind`.
 * @typedef {{ id: string, parent: number, side?: 'near' | 'far' } & (
 *   { kind: 'box', halfLength: number, halfWidth: number, radius?: undefined }
 *   | { kind: 'circle', radius: number, halfLength?: undefined, halfWidth?: undefined })} TrajectoryBody
 */

/**
 * @typedef {object} TrajectoryLeg  a leg as the gait measures read it (lib/creature/legs.js has the rest)
 * @property {string} id
 * @property {number[]} bones   body indices from the hip down; the last is the foot
 * @property {number} girdle
 * @property {{ bone: number, from: number, to: number }[]} soles  the leg's foot: the parts of its bones that touch
 *   the ground standing as drawn, in the units of `contacts`
 * @property {number} footPoint  the middle of the foot bone's sole, in the units of `contacts`
 * @property {number} hipHeight  m
 */

/** A bone touches the ground at no more points than this in one frame (recorded). */
const MAX_POINTS = 8;

/**
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {number} bodyCount
 * @param {number} every
 * @param {number} timeStep
 * @param {import('../terrain/index.js').Terrain | null} [terrain]
 * @param {{ contacts?: boolean }} [options]  contacts: record where each bone touches the ground, and the legs
 */
export function createRecorder(model, bodyCount, every, timeStep, terrain = null, { contacts: withContacts = false } = {}) {
  const sides = limbSides(model);
  /** @type {import('./trajectory.js').Trajectory['bodies']} */
  const bodies = [
    ...model.bones.map((b, i) => ({
      kind: /** @type {const} */ ('box'), id: b.id, parent: b.parent, halfLength: b.halfLength, halfWidth: b.halfWidth,
      ...(sides[i] ? { side: /** @type {'near' | 'far'} */ (sides[i] === 2 ? 'far' : 'near') } : {}),
    })),
    { kind: 'circle', id: 'head', parent: 0, radius: model.head.radius },
  ];
  /** @type {number[]} */
  const poses = [];
  /** @type {number[]} */
  const steps = [];
  /** @type {number[]} */
  const contact = [];
  const buf = new Float64Array(bodyCount * 3);
  const nBones = model.bones.length;
  const points = new Float64Array(2 * MAX_POINTS);
  /** @type {number[]} */
  const along = [];
  return {
    /**
     * @param {import('./physics-adapter.js').World} world
     * @param {ArrayLike<number>} ids  the bodies' ids, in the trajectory's order
     * @param {number} step
     * @param {boolean} headContact
     */
    capture(world, ids, step, headContact) {
      for (let i = 0; i < ids.length; i++) world.readPose(ids[i], buf, i * 3);
      for (let i = 0; i < buf.length; i++) poses.push(buf[i]);
      steps.push(step);
      contact.push(headContact ? 1 : 0);
      if (withContacts) {
        for (let b = 0; b < nBones; b++) {
          const k = world.readGroundContacts(ids[b], points);
          let lo = NaN, hi = NaN;
          for (let i = 0; i < k; i++) {
            const u = alongBone(points[2 * i], points[2 * i + 1], buf[3 * b], buf[3 * b + 1], buf[3 * b + 2], model.bones[b].halfLength);
            if (!(u >= lo)) lo = u;
            if (!(u <= hi)) hi = u;
          }
          along.push(lo, hi);
        }
      }
    },
    /** @returns {Trajectory} */
    finish() {
      return {
        timeStep, every, bodies, goalX: model.head.x + model.goal.distance, startX: model.head.x,
        frameCount: steps.length,
        steps: Int32Array.from(steps), poses: Float64Array.from(poses), headContact: Uint8Array.from(contact),
        terrain: terrain && { kind: terrain.kind, seed: terrain.seed, ground: terrain.ground, obstacles: terrain.obstacles, surface: terrain.surface },
        ...(withContacts ? { contacts: Float32Array.from(along), legs: trajectoryLegs(model) } : {}),
      };
    },
  };
}

/**
 * The legs of a creature as a trajectory carries them.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @returns {TrajectoryLeg[]}
 */
export function trajectoryLegs(model) {
  return findLegs(model).legs.map((l) => ({ id: l.id, bones: [...l.bones], girdle: l.girdle, soles: l.soles.map((x) => ({ ...x })), footPoint: l.footPoint, hipHeight: l.hipHeight }));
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
 * `seconds` of a trajectory from `from` s on (its frames at steps in that
 * time), its steps counted from the clip's first frame, so that it plays as
 * a motion of its own.
 * @param {Trajectory} t
 * @param {number} seconds
 * @param {number} [from]  s into the motion where the clip starts (0: its start)
 * @returns {Trajectory}
 */
export function clipTrajectory(t, seconds, from = 0) {
  let a = 0;
  while (a < t.frameCount - 1 && t.steps[a] * t.timeStep < from - 1e-9) a += 1;
  const start = t.steps[a];
  let n = a;
  while (n < t.frameCount && (t.steps[n] - start) * t.timeStep <= seconds + 1e-9) n += 1;
  n = Math.max(a + 1, n);
  if (a === 0 && n === t.frameCount) return t;
  const per = t.bodies.length * 3;
  const bones = t.bodies.length - 1;
  return {
    ...t, frameCount: n - a, steps: t.steps.slice(a, n).map((s) => s - start), poses: t.poses.slice(a * per, n * per), headContact: t.headContact.slice(a, n),
    ...(t.contacts ? { contacts: t.contacts.slice(a * bones * 2, n * bones * 2) } : {}),
  };
}
