// The editor's document operations (studio/skeleton-doc.js), in Node: pure
// functions over the skeleton JSON the CLI reads. Each edit returns a new
// document (undo keeps the old one), what it makes is checked by the
// library's own validator, and the drawing helpers take any JSON value
// without throwing, since the editor holds text that is not a skeleton yet.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import {
  emptyDoc, isEditable, isDrawable, hasEnds, goalOf, boneLength, boneAt, addBone, deleteBone, moveEnd,
  groundPoints, moveGroundPoint, setWidth, setGoal, ends, poseOf, documentOf, boneOfPath,
} from '../../studio/skeleton-doc.js';

const human = () => JSON.parse(readFileSync(new URL('../../fixtures/human.json', import.meta.url), 'utf8'));
const ids = (doc) => doc.bones.map((b) => b.id);
/** A torso and one leg, drawn as a user draws them: the first bone, then a child of it. */
const drawn = () => {
  let doc = addBone(emptyDoc(), [0, 0.5], [0.6, 0.5], -1, 0.1);
  doc = addBone(doc, [0.3, 0.5], [0.3, 0.05], 0, 0.08);
  return doc;
};

describe('drawing bones', () => {
  it('makes the first bone the torso and each later one a child named for its place, rounded to the millimetre, valid', () => {
    const doc = addBone(drawn(), [0.30004, 0.5], [0.12345, 0.06789], 0, 0.08);
    expect(doc.bones).toEqual([
      { id: 'torso', from: [0, 0.5], to: [0.6, 0.5], width: 0.1 },
      { id: 'bone1', parent: 'torso', from: [0.3, 0.5], to: [0.3, 0.05], width: 0.08 },
      { id: 'bone2', parent: 'torso', from: [0.3, 0.5], to: [0.123, 0.068], width: 0.08 },
    ]);
    expect(validateSkeleton(doc, { file: 'drawn' }).bones).toHaveLength(3);
  });

  it('never reuses a name a renamed bone still holds', () => {
    const doc = drawn();
    doc.bones[1] = { ...doc.bones[1], id: 'bone2' };
    expect(ids(addBone(doc, [0.1, 0.5], [0.1, 0], 0, 0.05))).toEqual(['torso', 'bone2', 'bone3']);
  });

  it('leaves the document it was given as it was (undo holds it)', () => {
    const before = drawn();
    const copy = structuredClone(before);
    addBone(before, [0, 0.5], [0, 0], 0, 0.1);
    deleteBone(before, 1);
    moveEnd(before, 0, 'to', [1, 1]);
    setWidth(before, 0, 0.3);
    setGoal(before, 3);
    expect(before).toEqual(copy);
  });
});

describe('deleting and moving', () => {
  it('deletes a bone with every bone below it, and nothing else', () => {
    const doc = human();
    const thigh = doc.bones.findIndex((b) => b.id === 'left-thigh');
    const left = ids(deleteBone(doc, thigh));
    expect(left).not.toContain('left-thigh');
    expect(left).not.toContain('left-shin');
    expect(left).not.toContain('left-foot');
    expect(left).toContain('right-thigh');
    expect(left.length).toBe(doc.bones.length - 3);
  });

  it('moves an end and carries the bones jointed to it, keeping each joint at its place along the bone', () => {
    const doc = drawn();
    // the torso's far end lifted: the leg's joint sat halfway along it, and stays halfway
    const moved = moveEnd(doc, 0, 'to', [0.6, 1.1]);
    expect(moved.bones[0]).toEqual({ id: 'torso', from: [0, 0.5], to: [0.6, 1.1], width: 0.1 });
    expect(moved.bones[1].from).toEqual([0.3, 0.8]);
    // the leg keeps its shape: moved as a whole by the joint's move
    expect(moved.bones[1].to).toEqual([0.3, 0.35]);
    expect(boneLength(moved.bones[1])).toBeCloseTo(boneLength(doc.bones[1]), 9);
  });

  it('carries nothing from a bone of no length: it has no direction to carry its joints along', () => {
    const doc = drawn();
    doc.bones[0] = { ...doc.bones[0], to: [0, 0.5] };
    const moved = moveEnd(doc, 0, 'to', [0.4, 0.5]);
    expect(moved.bones[0].to).toEqual([0.4, 0.5]);
    expect(moved.bones[1]).toBe(doc.bones[1]);
  });
});

describe('the document\'s own ground', () => {
  const onGround = () => ({ ...drawn(), world: { terrain: { kind: 'polyline', points: [[-1, 0], [1, 0.2], [2, 0], 'x'] } } });

  it('gives its polyline points, leaving out what is not a point', () => {
    expect(groundPoints(onGround())).toEqual([[-1, 0], [1, 0.2], [2, 0]]);
    expect(groundPoints({ world: { terrain: { kind: 'hills' } } })).toEqual([]);
    expect(groundPoints(null)).toEqual([]);
  });

  it('moves a point, its x kept between its neighbours so the ground stays a height over x', () => {
    expect(moveGroundPoint(onGround(), 1, [5, 0.3]).world.terrain.points).toEqual([[-1, 0], [2, 0.3], [2, 0]]);
    expect(moveGroundPoint(onGround(), 0, [-9, 0.1]).world.terrain.points[0]).toEqual([-9, 0.1]);
  });
});

describe('widths and the goal', () => {
  it('sets one bone\'s width, and the goal distance rounded to the millimetre, keeping the goal\'s other fields', () => {
    expect(setWidth(drawn(), 1, 0.2).bones.map((b) => b.width)).toEqual([0.1, 0.2]);
    expect(setGoal({ ...drawn(), goal: { distance: 8, note: 'kept' } }, 3.14159).goal).toEqual({ distance: 3.142, note: 'kept' });
    expect(setGoal({ bones: [], goal: 'broken' }, 2).goal).toEqual({ distance: 2 });
  });

  it('reads the goal of any value, NaN where there is none above 0', () => {
    expect(goalOf(emptyDoc(5))).toBe(5);
    for (const v of [null, 7, { goal: null }, { goal: { distance: -1 } }, { goal: { distance: '8' } }, { goal: { distance: Infinity } }]) expect(goalOf(v)).toBeNaN();
  });
});

describe('what can be edited and drawn of any JSON value', () => {
  it('edits an object with a list of bone objects only', () => {
    expect([emptyDoc(), drawn(), human()].map(isEditable)).toEqual([true, true, true]);
    expect([null, [], { bones: {} }, { bones: [1] }, { bones: [null] }, 'text'].map(isEditable)).toEqual([false, false, false, false, false, false]);
  });

  it('draws a bone with two finite ends apart and a width above 0; shows the ends of one that has them', () => {
    const ok = { id: 'a', from: [0, 0], to: [1, 0], width: 0.1 };
    expect(isDrawable(ok)).toBe(true);
    for (const bad of [{ ...ok, width: 0 }, { ...ok, width: '0.1' }, { ...ok, to: [0, 0] }, { ...ok, to: [1, NaN] }, { ...ok, from: [0] }]) expect(isDrawable(bad)).toBe(false);
    expect(hasEnds({ ...ok, width: 0 })).toBe(true);
    expect(hasEnds({ ...ok, to: [1, NaN] })).toBe(false);
  });

  it('lists every draggable end, skipping ends that are not points', () => {
    const doc = drawn();
    doc.bones.push({ id: 'half', parent: 'torso', from: [0.1, 0.5], to: 'nowhere', width: 0.1 }, null);
    expect(ends(doc)).toEqual([[0, 'from', [0, 0.5]], [0, 'to', [0.6, 0.5]], [1, 'from', [0.3, 0.5]], [1, 'to', [0.3, 0.05]], [2, 'from', [0.1, 0.5]]]);
    expect(ends('not a skeleton')).toEqual([]);
  });

  it('finds the topmost drawable bone under a point, within its width', () => {
    const doc = drawn();
    expect(boneAt(doc, [0.3, 0.2])).toBe(1);
    expect(boneAt(doc, [0.1, 0.54])).toBe(0);
    expect(boneAt(doc, [0.1, 0.56])).toBe(-1);
    // where both lie, the leg (drawn after the torso) is on top
    expect(boneAt(doc, [0.3, 0.5])).toBe(1);
    expect(boneAt({ bones: 'none' }, [0, 0])).toBe(-1);
  });
});

describe('the drawn pose', () => {
  it('is a one-frame trajectory of the drawable bones and the head on the torso\'s end, the goal line beyond it', () => {
    const doc = { ...drawn(), head: { radius: 0.15 }, goal: { distance: 8 } };
    const t = poseOf(doc);
    expect(t.frameCount).toBe(1);
    expect(t.bodies).toEqual([
      { kind: 'box', id: 'torso', parent: -1, halfLength: 0.3, halfWidth: 0.05 },
      { kind: 'box', id: 'bone1', parent: 0, halfLength: 0.225, halfWidth: 0.04 },
      { kind: 'circle', id: 'head', parent: 0, radius: 0.15 },
    ]);
    expect(t.poses).toBeInstanceOf(Float64Array);
    expect([...t.poses]).toEqual([0.3, 0.5, 0, 0.3, 0.275, -Math.PI / 2, 0.6, 0.5, 0]);
    expect([t.startX, t.goalX]).toEqual([0.6, 8.6]);
  });

  it('leaves out what cannot be drawn and never throws, whatever the value', () => {
    const doc = drawn();
    doc.bones[1] = { ...doc.bones[1], width: -1 };
    expect(poseOf(doc).bodies.map((b) => b.id)).toEqual(['torso', 'head']);
    for (const v of [null, 3, 'x', [], { bones: [null, 4] }, { bones: [], head: { radius: 'big' } }]) {
      const t = poseOf(v);
      expect(t.bodies).toEqual([]);
      expect(t.goalX).toBeNaN();
    }
  });
});

describe('opening a JSON value', () => {
  it('takes a skeleton as it is, and an elite document\'s skeleton with its generation', () => {
    const doc = drawn();
    expect(documentOf(doc)).toEqual({ doc });
    expect(documentOf({ skeleton: doc, chromosome: [1], generation: 12 })).toEqual({ doc, elite: { generation: 12 } });
    expect(documentOf({ skeleton: doc, fitness: { total: 1 } })).toEqual({ doc, elite: { generation: undefined } });
    // a skeleton field alone is not an elite
    expect(documentOf({ skeleton: doc })).toEqual({ doc: { skeleton: doc } });
  });

  it('finds the bone a library message is about from its path', () => {
    expect(boneOfPath('bones[3].width')).toBe(3);
    expect(boneOfPath('skeleton.bones[12]')).toBe(12);
    expect([boneOfPath('head.radius'), boneOfPath(undefined), boneOfPath('x.bones[1]')]).toEqual([-1, -1, -1]);
  });
});
