// Hand-made trajectories for rendering tests: known poses, no physics, so a
// picture's content is known exactly.

/** One recorded frame of the given bodies at the given poses. */
export function scene(bodies, poses, { headContact = 0, goalX = 3, startX = 0 } = {}) {
  return {
    timeStep: 1 / 60, every: 1, frameCount: 1, steps: Int32Array.from([0]),
    bodies, poses: Float64Array.from(poses.flat()), headContact: Uint8Array.from([headContact]), goalX, startX,
  };
}

const torso = { kind: 'box', id: 'torso', parent: -1, halfLength: 0.5, halfWidth: 0.1 };
const leg = { kind: 'box', id: 'leg', parent: 0, halfLength: 0.3, halfWidth: 0.06 };
const head = { kind: 'circle', id: 'head', parent: 0, radius: 0.15 };

/** Golden scenes: each exercises one drawing primitive. */
export const SCENES = {
  // one bone, tilted 30°: rotation direction and box size
  'tilted-bone': scene([torso], [[0, 0.8, Math.PI / 6]]),
  // a head clear of the ground, and one touching it (red)
  'head-free': scene([torso, head], [[0, 0.8, 0], [0.5, 0.8, 0]]),
  'head-contact': scene([torso, head], [[0, 0.3, 0], [0.5, 0.15, 0]], { headContact: 1 }),
  // a child bone hanging from the torso: the joint disc at its `from` end
  'joint': scene([torso, leg, head], [[0, 0.8, 0], [0.2, 0.5, -Math.PI / 2], [0.5, 0.8, 0]]),
  // ground, metre marks and the goal line in view
  'goal-line': scene([torso], [[0.6, 0.4, 0]], { goalX: 1.2 }),
};
