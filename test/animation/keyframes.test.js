// Bone keyframes (lib/animation/keyframes.js): applied back to the skeleton, the keys
// re-create the replay's poses, exactly for every-frame keys and within the
// tolerance for reduced ones; the Spine export is read by Spine's own
// runtime (spine-core's SkeletonJson), and its animation, applied by that
// runtime, puts every bone where the replay had it.
import { describe, it, expect, beforeAll } from 'vitest';
import { fileURLToPath } from 'node:url';
import * as spine from '@esotericsoftware/spine-core';
import { keyframeAnimation, spineAnimation, poseAt, reduceKeys } from '../../lib/animation/keyframes.js';
import { findGaitLoop, loopCentiseconds } from '../../lib/gait/loop.js';
import { readEliteFile } from '../../lib/node/documents/elite-file.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { replayElite } from '../../lib/run/replay.js';
import { ConfigError } from '../../lib/support/errors.js';
import { checkDocument } from '../../lib/support/documents.js';

const fixture = (name) => fileURLToPath(new URL(`../fixtures/elites/${name}.json`, import.meta.url));

/** Each body's centre and angle at recorded frame f, as the replay recorded them. */
const recorded = (t, f, b) => ({ x: t.poses[(f * t.bodies.length + b) * 3], y: t.poses[(f * t.bodies.length + b) * 3 + 1], a: t.poses[(f * t.bodies.length + b) * 3 + 2] });
const angleGap = (a, b) => { const d = a - b; return Math.abs(d - 2 * Math.PI * Math.round(d / (2 * Math.PI))); };

/** The body centre a bone's key puts it at: its origin (the joint) plus half its length along its axis. */
function centreOf(bone, pose) {
  const h = bone.kind === 'box' ? bone.length / 2 : 0;
  return { x: pose.x + Math.cos(pose.rotation) * h, y: pose.y + Math.sin(pose.rotation) * h };
}

describe('bone keyframes of a replay', () => {
  let replay;
  let loop;
  beforeAll(async () => {
    const engine = await loadEngine('box2d-wasm');
    const r = replayElite(readEliteFile(fixture('mudfish-natural')), engine, { recordEvery: 1 });
    replay = { trajectory: r.result.trajectory, name: r.elite.model.name, generation: r.elite.generation };
    loop = findGaitLoop(replay.trajectory);
  });

  /** Largest distance and angle between the replay's bodies and what the keys re-create, over every frame. */
  function worstError(doc, { first = 0, shift = () => 0, played = null } = {}) {
    const t = replay.trajectory;
    let distance = 0;
    let angle = 0;
    for (let i = 0; i < doc.frames; i++) {
      // a loop's frames are spaced evenly over its played length (whole centiseconds)
      const time = played ? (i * played) / (doc.frames - 1) : (t.steps[first + i] - t.steps[first]) * t.timeStep;
      doc.bones.forEach((bone) => {
        const b = t.bodies.findIndex((body) => body.id === bone.id);
        const pose = poseAt(bone, time);
        const c = centreOf(bone, pose);
        const r = recorded(t, first + i, b);
        distance = Math.max(distance, Math.hypot(c.x + shift(i) - r.x, c.y - r.y));
        angle = Math.max(angle, angleGap(pose.rotation, r.a));
      });
    }
    return { distance, angle };
  }

  it('keys every frame of the whole replay by default, and applied back they are the replay\'s poses to rounding', () => {
    const doc = keyframeAnimation(replay);
    expect(doc).toMatchObject({ format: 'skelevo-animation', version: 1, creature: 'mudfish', frames: replay.trajectory.frameCount, loop: null });
    expect(doc.bones.map((b) => b.id)).toEqual(replay.trajectory.bodies.map((b) => b.id));
    for (const b of doc.bones) expect(b.keys.time).toHaveLength(doc.frames);
    const e = worstError(doc);
    expect(e.distance).toBeLessThan(1e-12);
    expect(e.angle).toBeLessThan(1e-12);
  });

  it('keys one pass of a gait loop in place: the torso\'s mean progress taken out, the last key one whole pass after the first', () => {
    const doc = keyframeAnimation(replay, { loop });
    expect(doc.frames).toBe(loop.length + 1);
    // one pass lasts the loop's played length, as its GIF and sprite atlas play it
    expect(doc.duration).toBe(loopCentiseconds(loop) / 100);
    expect(Math.abs(doc.duration - loop.duration)).toBeLessThanOrEqual(0.005);
    expect(doc.loop).toMatchObject({ cycles: loop.cycles, seamError: loop.seamError });
    const e = worstError(doc, { first: loop.startFrame, shift: (i) => loop.cameraStart + (loop.progress * i) / loop.length, played: doc.duration });
    expect(e.distance).toBeLessThan(1e-12);
    // in place: the torso starts and ends within the seam error of where it began
    const torso = doc.bones[0].keys;
    expect(Math.abs(torso.x.at(-1) - torso.x[0])).toBeLessThan(3 * loop.seamError + 1e-9);
  });

  it('writes documents that match schemas/animation.schema.json, with and without a loop', () => {
    for (const doc of [keyframeAnimation(replay), keyframeAnimation(replay, { loop, position: 0.01, rotation: 0.01 })]) {
      expect(checkDocument('animation', JSON.parse(JSON.stringify(doc)))).toBeTruthy();
    }
    const broken = JSON.parse(JSON.stringify(keyframeAnimation(replay)));
    broken.bones[1].kind = 'triangle';
    expect(() => checkDocument('animation', broken)).toThrow(expect.objectContaining({ path: 'bones[1].kind' }));
  });

  it('keeps fewer keys within a tolerance, and every frame re-created from them is within it', () => {
    const position = 0.005;
    const rotation = 0.01;
    const doc = keyframeAnimation(replay, { position, rotation });
    const keys = doc.bones.reduce((n, b) => n + b.keys.time.length, 0);
    expect(keys).toBeLessThan(0.6 * doc.frames * doc.bones.length);
    // the origin within `position`, the angle within `rotation`; the centre, half a bone further, within both
    const e = worstError(doc);
    expect(e.angle).toBeLessThanOrEqual(rotation + 1e-12);
    const longest = Math.max(...doc.bones.map((b) => b.length ?? 0));
    expect(e.distance).toBeLessThanOrEqual(Math.SQRT2 * position + (longest / 2) * rotation + 1e-12);
  });

  it('reduces a straight line to its two ends and keeps every corner of a zigzag', () => {
    expect(reduceKeys([{ values: [0, 1, 2, 3, 4], tolerance: 0.1 }], 5)).toEqual([0, 4]);
    expect(reduceKeys([{ values: [0, 1, 0, 1, 0], tolerance: 0.1 }], 5)).toEqual([0, 1, 2, 3, 4]);
    expect(reduceKeys([{ values: [0, 1, 0], tolerance: 0 }], 3)).toEqual([0, 1, 2]);
  });

  it('rejects bad options with a ConfigError naming the field', () => {
    expect(() => keyframeAnimation(replay, { position: -1 })).toThrow(expect.objectContaining({ path: 'position' }));
    expect(() => keyframeAnimation(replay, /** @type {any} */ ({ fps: 3 }))).toThrow(ConfigError);
    expect(() => spineAnimation(keyframeAnimation(replay, { position: 0.01 }))).toThrow(expect.objectContaining({ path: 'tolerance' }));
  });

  describe('Spine JSON, read and played by Spine\'s runtime (spine-core)', () => {
    const SCALE = 100;
    function play(doc, spineDoc, name) {
      const reader = new spine.SkeletonJson(new spine.AtlasAttachmentLoader(new spine.TextureAtlas('')));
      const data = reader.readSkeletonData(JSON.parse(JSON.stringify(spineDoc)));
      const skeleton = new spine.Skeleton(data);
      const animation = data.findAnimation(name);
      let distance = 0;
      let angle = 0;
      for (let i = 0; i < doc.frames; i++) {
        const time = doc.bones[0].keys.time[i];
        skeleton.setupPose();
        // (skeleton, lastTime, time, loop, events, alpha, from setup, add, out, appliedPose)
        animation.apply(skeleton, time, time, false, [], 1, true, false, false, false);
        skeleton.updateWorldTransform(spine.Physics.none);
        for (const b of doc.bones) {
          const pose = skeleton.findBone(b.id).appliedPose;
          distance = Math.max(distance, Math.hypot(pose.worldX / SCALE - b.keys.x[i], pose.worldY / SCALE - b.keys.y[i]));
          angle = Math.max(angle, angleGap((pose.getWorldRotationX() * Math.PI) / 180, b.keys.rotation[i]));
        }
      }
      return { data, animation, distance, angle };
    }

    it('is read with its bones, slots and bounding boxes, and its animation lasts the loop', () => {
      const doc = keyframeAnimation(replay, { loop });
      const { data, animation } = play(doc, spineAnimation(doc, { animation: 'walk', scale: SCALE }), 'walk');
      expect(data.bones.map((b) => b.name)).toEqual(['root', ...doc.bones.map((b) => b.id)]);
      expect(data.bones.slice(1).map((b) => b.parent.name)).toEqual(doc.bones.map((b) => b.parent ?? 'root'));
      expect(data.slots).toHaveLength(doc.bones.length);
      expect(data.defaultSkin.getAttachment(0, doc.bones[0].id)).toBeInstanceOf(spine.BoundingBoxAttachment);
      expect(animation.duration).toBeCloseTo(loopCentiseconds(loop) / 100, 6);
    });

    it('draws the far limb of each mirrored pair first, behind the body, and tints it darker, as skelevo\'s frames do', async () => {
      const engine = await loadEngine('box2d-wasm');
      const r = replayElite(readEliteFile(fixture('human-natural')), engine, { recordEvery: 1 });
      const doc = keyframeAnimation({ trajectory: r.result.trajectory, name: 'human' });
      expect(doc.bones.filter((b) => b.side === 'far').map((b) => b.id).sort()).toEqual(['right-foot', 'right-forearm', 'right-shin', 'right-thigh', 'right-upper-arm']);
      expect(doc.bones.find((b) => b.id === 'left-thigh').side).toBe('near');
      expect(doc.bones.find((b) => b.id === 'chest').side).toBeUndefined();
      const { data } = play(doc, spineAnimation(doc, { animation: 'walk', scale: SCALE }), 'walk');
      const far = data.slots.slice(0, 5);
      expect(far.every((slot) => slot.name.startsWith('right-'))).toBe(true);
      // spine-core 4.3 keeps a slot's setup colour on its setup pose
      expect(far.every((slot) => slot.setupPose.color.r < 1)).toBe(true);
      expect(data.slots.slice(5).every((slot) => slot.setupPose.color.r === 1)).toBe(true);
    });

    it('puts every bone, at every frame, within 1 mm and 0.001 rad of the replay (its timelines hold 32-bit floats)', () => {
      const doc = keyframeAnimation(replay, { loop });
      const e = play(doc, spineAnimation(doc, { animation: 'walk', scale: SCALE }), 'walk');
      expect(e.distance).toBeLessThan(0.001);
      expect(e.angle).toBeLessThan(0.001);
    });

    it('with reduced keys (0.5 px, 0.5°) has fewer keys and stays within 2 cm and 0.05 rad along the longest chain', () => {
      const doc = keyframeAnimation(replay, { loop });
      const reduced = spineAnimation(doc, { animation: 'walk', scale: SCALE, tolerance: { position: 0.5, rotation: 0.5 } });
      const full = spineAnimation(doc, { animation: 'walk', scale: SCALE });
      const count = (s) => Object.values(s.animations.walk.bones).reduce((n, t) => n + t.rotate.length + t.translate.length, 0);
      expect(count(reduced)).toBeLessThan(0.7 * count(full));
      const e = play(doc, reduced, 'walk');
      expect(e.distance).toBeLessThan(0.02);
      expect(e.angle).toBeLessThan(0.05);
    });
  });
});
