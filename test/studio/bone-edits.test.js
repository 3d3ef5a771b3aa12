// The editor's bone tools (studio/bone-edits.js), in Node: the module is
// pure, and what it returns is checked by the library's own validator, as
// the page checks it.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { emptyDoc } from '../../studio/skeleton-doc.js';
import { mirroredName, mirrorBone, nameProblem, renameBone, cycleBone, addChild, nudgeEnd, jointsOf, KEY_TORSO } from '../../studio/bone-edits.js';

const human = () => JSON.parse(readFileSync(new URL('../../fixtures/human.json', import.meta.url), 'utf8'));
/** The human with its left limbs only: what a user draws before mirroring. */
const oneSided = () => { const h = human(); return { ...h, bones: h.bones.filter((b) => !b.id.startsWith('right-')) }; };
const ids = (doc) => doc.bones.map((b) => b.id);

describe('mirrorBone', () => {
  it('gives a one-sided human its other leg and arm, reflected about each joint, named for their side, and valid', () => {
    let doc = oneSided();
    for (const id of ['left-thigh', 'left-upper-arm']) {
      const r = mirrorBone(doc, doc.bones.findIndex((b) => b.id === id));
      if (!('doc' in r)) throw new Error(r.problem);
      doc = r.doc;
    }
    expect(ids(doc).slice(-5)).toEqual(['right-thigh', 'right-shin', 'right-foot', 'right-upper-arm', 'right-forearm']);
    const bone = (id) => doc.bones.find((b) => b.id === id);
    // the hips are at x = 0: the thigh drawn to +0.1 comes back to −0.1, from the same joint and parent
    expect(bone('right-thigh')).toEqual({ id: 'right-thigh', parent: 'abdomen', from: [0, 0.75], to: [-0.1, 0.4], width: 0.12 });
    expect(bone('right-shin')).toEqual({ id: 'right-shin', parent: 'right-thigh', from: [-0.1, 0.4], to: [-0.05, 0.02], width: 0.1 });
    expect(bone('right-foot')).toEqual({ id: 'right-foot', parent: 'right-shin', from: [-0.05, 0.05], to: [-0.25, 0.05], width: 0.06 });
    expect(bone('right-forearm').parent).toBe('right-upper-arm');
    const model = validateSkeleton(doc, { file: 'skeleton' });
    expect(model.joints).toHaveLength(11);
  });

  it('reflects about the joint, not about x = 0, and leaves the original alone', () => {
    const doc = { ...emptyDoc(), bones: [{ id: 'torso', from: [0, 0.5], to: [1, 0.5], width: 0.1 }, { id: 'leg', parent: 'torso', from: [0.8, 0.5], to: [1, 0.1], width: 0.1 }] };
    const before = JSON.stringify(doc);
    const r = /** @type {any} */ (mirrorBone(doc, 1));
    expect(r.doc.bones[2]).toEqual({ id: 'leg-2', parent: 'torso', from: [0.8, 0.5], to: [0.6, 0.1], width: 0.1 });
    expect(JSON.stringify(doc)).toBe(before);
    expect(() => validateSkeleton(r.doc)).not.toThrow();
  });

  it('numbers a copy whose mirrored name is taken, and refuses the torso and no selection', () => {
    const doc = human();
    const r = /** @type {any} */ (mirrorBone(doc, doc.bones.findIndex((b) => b.id === 'left-thigh')));
    expect(r.ids).toEqual(['right-thigh-2', 'right-shin-2', 'right-foot-2']);
    const again = /** @type {any} */ (mirrorBone(r.doc, doc.bones.findIndex((b) => b.id === 'left-thigh')));
    expect(again.ids).toEqual(['right-thigh-3', 'right-shin-3', 'right-foot-3']);
    expect(mirrorBone(doc, 0)).toEqual({ problem: 'mirror: the torso has no joint to mirror about; select a limb' });
    expect(mirrorBone(doc, -1)).toEqual({ problem: 'mirror: select a limb first ([ and ] or a click in the select tool)' });
  });

  it('swaps side words as names write them, and only whole words', () => {
    expect(['leg-left', 'left_arm', 'LEFT-ARM', 'leftLeg', 'upperRightArm', 'front-paw', 'foreLeg', 'hind', 'backbone', 'bone3', 'leftover'].map(mirroredName))
      .toEqual(['leg-right', 'right_arm', 'RIGHT-ARM', 'rightLeg', 'upperLeftArm', 'back-paw', 'hindLeg', 'fore', 'backbone', 'bone3', 'leftover']);
  });
});

describe('renameBone', () => {
  it('renames a bone and its children follow, so that the skeleton stays valid', () => {
    const doc = human();
    const r = /** @type {any} */ (renameBone(doc, 2, 'left-femur'));
    expect(r.doc.bones[2].id).toBe('left-femur');
    expect(r.doc.bones.find((b) => b.id === 'left-shin').parent).toBe('left-femur');
    expect(() => validateSkeleton(r.doc)).not.toThrow();
  });

  it('refuses, in one line naming the field, a name that is empty, padded, too long or taken', () => {
    const doc = human();
    expect(nameProblem(doc, 2, '')).toBe('bone name: expected at least one character, found nothing');
    expect(nameProblem(doc, 2, '  ')).toBe('bone name: expected at least one character, found nothing');
    expect(nameProblem(doc, 2, ' shin')).toBe('bone name: expected no spaces at either end, found " shin"');
    expect(nameProblem(doc, 2, 'x'.repeat(201))).toBe('bone name: expected at most 200 characters, found 201');
    expect(renameBone(doc, 2, 'chest')).toEqual({ problem: 'bone name: expected a name no other bone has, found "chest" (bones[0])' });
    expect(nameProblem(doc, 2, 'left-thigh')).toBeNull(); // its own name
    expect(nameProblem(doc, 2, 'x'.repeat(200))).toBeNull();
  });
});

describe('keyboard drawing', () => {
  it('builds a valid three-bone creature from nothing: torso, a leg at its hips, a second leg moved out', () => {
    let doc = emptyDoc();
    const add = (at) => { const r = /** @type {any} */ (addChild(doc, at, 0.1)); doc = r.doc; return r.index; };
    expect(add(-1)).toBe(0);
    expect(doc.bones[0]).toEqual({ id: 'torso', from: KEY_TORSO.from, to: KEY_TORSO.to, width: 0.1 });
    const leg = add(0);
    // at the hips, the torso's end away from its head, carrying the torso on downwards
    expect(doc.bones[leg]).toEqual({ id: 'bone1', parent: 'torso', from: [0, 0.5], to: [0, 0.2], width: 0.1 });
    const other = add(0);
    doc = nudgeEnd(doc, other, 0.25, 0);
    doc = nudgeEnd(doc, other, 0.05, 0.05);
    expect(doc.bones[other].to).toEqual([0.3, 0.25]);
    expect(validateSkeleton(doc).joints).toHaveLength(2);
  });

  it('keeps a bone added near the ground off it: shortened, or turned forward', () => {
    let doc = /** @type {any} */ (addChild(emptyDoc(), -1, 0.1)).doc;
    doc = /** @type {any} */ (addChild(doc, 0, 0.1)).doc; // hips 0.5 → 0.2
    doc = /** @type {any} */ (addChild(doc, 1, 0.1)).doc; // a shin: only 0.1 m of room above a width's clearance
    expect(doc.bones[2].to).toEqual([0, 0.1]);
    doc = /** @type {any} */ (addChild(doc, 2, 0.1)).doc; // no room at all: a foot, forward
    expect(doc.bones[3]).toMatchObject({ from: [0, 0.1], to: [0.3, 0.1] });
    expect(validateSkeleton(doc).joints).toHaveLength(3);
  });

  it('cycles the selection both ways round the end, and nudging an end carries the bones jointed to it', () => {
    const doc = human();
    expect(cycleBone(doc, -1, 1)).toBe(0);
    expect(cycleBone(doc, -1, -1)).toBe(11);
    expect(cycleBone(doc, 11, 1)).toBe(0);
    expect(cycleBone(doc, 0, -1)).toBe(11);
    expect(cycleBone(emptyDoc(), -1, 1)).toBe(-1);
    const moved = nudgeEnd(doc, 3, 0.05, 0); // the left shin's end: the foot comes along
    expect(moved.bones[3].to).toEqual([0.1, 0.02]);
    expect(moved.bones[10].from[0]).toBeGreaterThan(doc.bones[10].from[0]);
    expect(() => validateSkeleton(moved)).not.toThrow();
  });

  it('lists each joint at its pivot with the bones it joins', () => {
    const doc = human();
    const joints = jointsOf(doc);
    expect(joints).toHaveLength(11);
    expect(joints[0]).toEqual([1, 0, [0, 1.0]]);
    expect(joints.find(([c]) => c === 10)).toEqual([10, 3, [0.05, 0.05]]);
  });
});
