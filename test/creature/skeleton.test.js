import { describe, it, expect } from 'vitest';
import { validateSkeleton, bodyLength } from '../../lib/creature/skeleton.js';
import { SkeletonError } from '../../lib/support/errors.js';

const base = () => ({
  version: 1,
  name: 'inchworm',
  head: { radius: 0.3 },
  bones: [
    { id: 'torso', from: [0, 1.0], to: [1.2, 1.0], width: 0.25 },
    { id: 'tail', parent: 'torso', from: [0, 1.0], to: [-1.0, 0.6], width: 0.2 },
  ],
  goal: { distance: 15 },
});

/** The one line a user would see for a document. */
function errorOf(mutate, file = 'worm.json') {
  const doc = base();
  mutate(doc);
  try {
    validateSkeleton(doc, { file });
  } catch (e) {
    expect(e).toBeInstanceOf(SkeletonError);
    return String(e);
  }
  throw new Error('expected a SkeletonError');
}

describe('skeleton model', () => {
  it("accepts the issue's example and derives bones, head and joints", () => {
    const m = validateSkeleton(base());
    expect(m.name).toBe('inchworm');
    expect(m.bones.map((b) => b.id)).toEqual(['torso', 'tail']);
    expect(m.bones[0]).toMatchObject({ parent: -1, x: 0.6, y: 1, angle: 0, halfLength: 0.6, halfWidth: 0.125 });
    expect(m.bones[1].parent).toBe(0);
    expect(m.joints).toEqual([{ child: 1, parent: 0, x: 0, y: 1, name: 'tail' }]);
    expect(m.head).toMatchObject({ x: 1.2, y: 1.0, radius: 0.3 });
    expect(m.world).toEqual({ gravity: [0, -10], groundFriction: 0.8, terrain: { kind: 'flat', params: {} } });
    expect(m.mass).toBeCloseTo(1.2 * 0.25 + Math.hypot(1, 0.4) * 0.2 + Math.PI * 0.09, 12);
  });

  it('measures the body as the larger side of its bounding box', () => {
    // x from -1.0 (tail) to 1.5 (head edge)
    expect(bodyLength(validateSkeleton(base()))).toBeCloseTo(2.5, 12);
  });

  it('names the file, the field and what was wrong, on one line', () => {
    expect(errorOf((d) => { d.bones[1].parent = 'shin'; })).toBe('worm.json: bones[1].parent: unknown bone "shin"');
    expect(errorOf((d) => { d.bones[1].width = -1; })).toBe('worm.json: bones[1].width: expected a number > 0, found number -1');
    expect(errorOf((d) => { delete d.goal; })).toBe('worm.json: goal: required field is missing');
    expect(errorOf((d) => { d.bones[0].widht = 1; })).toBe('worm.json: bones[0].widht: unknown field (check its spelling)');
    expect(errorOf((d) => { d.bones[1].from = [0, 'a']; })).toBe('worm.json: bones[1].from[1]: expected number, found string "a"');
    expect(errorOf((d) => { d.bones = [d.bones[0]]; })).toBe('worm.json: bones: expected at least 2 bones, found 1: a creature needs a torso and at least one bone jointed to it (its joints are what move)');
    for (const line of [errorOf((d) => { d.head = 3; })]) expect(line).not.toMatch(/\n/);
  });

  it('checks a one-bone skeleton as fully as any other before refusing its count: its real fault comes first', () => {
    const one = (mutate) => errorOf((d) => { d.bones = [d.bones[0]]; mutate(d); });
    expect(one((d) => { d.bones[0].width = -0.2; })).toBe('worm.json: bones[0].width: expected a number > 0, found number -0.2');
    expect(one((d) => { d.goal.distance = -4; })).toBe('worm.json: goal.distance: expected a number > 0, found number -4');
    expect(one((d) => { d.bones[0].to = [0, 1]; })).toBe('worm.json: bones[0].to: bone has zero length (from equals to)');
    expect(one((d) => { d.head.radius = 2; })).toMatch(/^worm\.json: head\.radius: head starts touching the ground/);
    expect(one(() => {})).toMatch(/^worm\.json: bones: expected at least 2 bones, found 1/);
    // no bones at all: nothing else to check
    expect(errorOf((d) => { d.bones = []; })).toBe('worm.json: bones: expected at least 2 items, found an array of 0');
  });

  it('requires the torso first and a parent for every other bone', () => {
    expect(errorOf((d) => { d.bones[0].parent = 'tail'; })).toMatch(/bones\[0\]\.parent: the first bone is the torso/);
    expect(errorOf((d) => { delete d.bones[1].parent; })).toMatch(/bones\[1\]\.parent: every bone but the first/);
    expect(errorOf((d) => { d.bones[1].id = 'torso'; })).toMatch(/bones\[1\]\.id: duplicate bone id "torso"/);
  });

  it('rejects parents that form a cycle instead of a tree rooted at the torso', () => {
    const msg = errorOf((d) => {
      d.bones.push({ id: 'a', parent: 'b', from: [-1, 0.6], to: [-1, 0.3], width: 0.1 });
      d.bones.push({ id: 'b', parent: 'a', from: [-1, 0.4], to: [-1.2, 0.4], width: 0.1 });
    });
    expect(msg).toMatch(/bones\[2\]\.parent: parents form a cycle \(a → b → a\)/);
    expect(errorOf((d) => { d.bones[1].parent = 'tail'; })).toMatch(/cannot be its own parent/);
  });

  it('requires each joint point to lie on its parent bone', () => {
    expect(errorOf((d) => { d.bones[1].from = [0, 1.2]; d.bones[1].to = [-1, 1.2]; }))
      .toBe('worm.json: bones[1].from: joint point [0,1.2] is not on parent bone "torso" (the joint is a child\'s "from" and must lie inside its parent\'s box)');
    // on the far corner of the parent's box is still on it
    expect(() => validateSkeleton({ ...base(), bones: [base().bones[0], { ...base().bones[1], from: [1.2, 1.125] }] })).not.toThrow();
  });

  it('rejects degenerate bones and creatures that start in or touching the ground', () => {
    expect(errorOf((d) => { d.bones[1].to = [0, 1.0]; })).toMatch(/bones\[1\]\.to: bone has zero length/);
    expect(errorOf((d) => { d.bones[1].to = [-1, -0.2]; })).toMatch(/bones\[1\]: bone starts below the ground/);
    expect(errorOf((d) => { d.head.radius = 1.0; })).toMatch(/head\.radius: head starts touching the ground/);
  });

  it('rejects non-positive goals and unknown versions', () => {
    expect(errorOf((d) => { d.goal.distance = 0; })).toMatch(/goal\.distance: expected a number > 0/);
    expect(errorOf((d) => { d.version = 2; })).toMatch(/version: expected 1, found number 2/);
  });

  it('takes per-bone density and friction and a world block', () => {
    const d = base();
    d.bones[1].density = 3;
    d.bones[1].friction = 0.1;
    d.world = { gravity: [0, -9.81], groundFriction: 1.5 };
    const m = validateSkeleton(d);
    expect(m.bones[1]).toMatchObject({ density: 3, friction: 0.1 });
    expect(m.world).toEqual({ gravity: [0, -9.81], groundFriction: 1.5, terrain: { kind: 'flat', params: {} } });
  });
});
