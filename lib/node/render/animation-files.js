// Bone keyframes to files: skelevo's animation JSON and Spine's, side by side.
import { join } from 'node:path';
import { keyframeAnimation, spineAnimation } from '../../animation/keyframes.js';
import { writeJsonAtomic, ensureDirectory } from '../io/files.js';
import { refuseUnknown } from '../../support/options.js';

/**
 * Writes OUT/animation.json (skelevo's format: every frame, or keys within
 * the tolerance) and OUT/animation.spine.json (Spine's JSON).
 * @param {{ trajectory: import('../../simulation/trajectory.js').Trajectory, name: string, generation?: number }} replay
 * @param {string} outDir
 * @param {{ loop?: import('../../gait/loop.js').GaitLoop | null, position?: number, rotation?: number, scale?: number, animation?: string }} [options]
 *   position (m) and rotation (rad): the keyframe tolerance of both files (Spine's converted to its px and degrees);
 *   scale: Spine units per metre (100); animation: the Spine animation's name (the creature's, or "walk" for a loop)
 * @returns {{ files: string[], doc: import('../../animation/keyframes.js').AnimationDocument, keys: number, spineKeys: number }}
 */
export function writeAnimationFiles(replay, outDir, options = {}) {
  refuseUnknown(options, ['loop', 'position', 'rotation', 'scale', 'animation']);
  const { loop = null, position = 0, rotation = 0, scale = 100, animation = loop ? 'walk' : replay.name } = options;
  const doc = keyframeAnimation(replay, { loop, position, rotation });
  const every = position === 0 && rotation === 0 ? doc : keyframeAnimation(replay, { loop });
  const sp = spineAnimation(every, { scale, animation, tolerance: { position: position * scale, rotation: (rotation * 180) / Math.PI } });
  ensureDirectory(outDir);
  const files = [join(outDir, 'animation.json'), join(outDir, 'animation.spine.json')];
  writeJsonAtomic(files[0], doc);
  writeJsonAtomic(files[1], sp);
  const keys = doc.bones.reduce((n, b) => n + b.keys.time.length, 0);
  const spineKeys = Object.values(sp.animations[animation].bones).reduce((n, t) => n + t.rotate.length + t.translate.length, 0);
  return { files, doc, keys, spineKeys };
}
