// A creature's legs (lib/creature/legs.js), found by shape in the drawn pose:
// chains that hang from a branching bone and reach the ground, grouped into
// girdles by where they hang, with their feet where the drawn pose stands.
import { describe, it, expect } from 'vitest';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { findLegs, legLength, onSole, alongBone } from '../../lib/creature/legs.js';

const ids = (m, legs) => legs.map((l) => l.bones.map((b) => m.bones[b].id));

describe('findLegs', () => {
  it("finds the human's two legs (thigh, shin, foot) as one girdle at the hip, and not its arms", () => {
    const human = loadPreset('human');
    const { legs, girdles, hipHeight } = findLegs(human);
    expect(ids(human, legs)).toEqual([['left-thigh', 'left-shin', 'left-foot'], ['right-thigh', 'right-shin', 'right-foot']]);
    expect(girdles).toEqual([{ legs: [0, 1], hip: [0, 0.75], parent: 1 }]);
    // the hip above the legs' lowest point: the shin's lower corner, under the drawn foot
    expect(hipHeight).toBeGreaterThan(0.73);
    expect(hipHeight).toBeLessThan(0.75);
    expect(legs[0].foot).toBe(human.bones.findIndex((b) => b.id === 'left-foot'));
  });

  it('gives a foot the parts of its bones the drawn pose stands on: the shin\'s lower end and the whole foot bone', () => {
    const human = loadPreset('human');
    const [left] = findLegs(human).legs;
    const shin = human.bones.findIndex((b) => b.id === 'left-shin');
    const foot = human.bones.findIndex((b) => b.id === 'left-foot');
    expect(left.soles.map((s) => s.bone)).toEqual([shin, foot]);
    const sole = left.soles[0];
    expect(sole.to).toBe(1);
    expect(sole.from).toBeGreaterThan(0.5);
    expect(left.soles[1]).toEqual({ bone: foot, from: -1, to: 1 });
    // a contact at the knee end of the shin is not the foot's; at its lower end it is
    expect(onSole(left.soles, shin, -1)).toBe(false);
    expect(onSole(left.soles, shin, 1)).toBe(true);
    expect(onSole(left.soles, human.bones.findIndex((b) => b.id === 'left-thigh'), 1)).toBe(false);
  });

  it("groups the strider's four legs into two girdles, rear then front, with a foot at each shin's tip", () => {
    const strider = loadPreset('strider');
    const { legs, girdles } = findLegs(strider);
    expect(girdles.map((g) => g.hip)).toEqual([[0.05, 1], [0.3, 1]]);
    expect(girdles.map((g) => g.legs.map((l) => legs[l].id))).toEqual([['mid-rear-thigh', 'rear-thigh'], ['front-thigh', 'mid-front-thigh']]);
    for (const l of legs) {
      expect(l.soles).toHaveLength(1);
      expect(l.soles[0].bone).toBe(l.foot);
      expect(l.soles[0].to).toBe(1);
      expect(l.soles[0].from).toBeGreaterThan(0.5);
    }
  });

  it("finds the mudfish's fins as legs of two girdles, and not its tail, which does not reach the ground", () => {
    const mudfish = loadPreset('mudfish');
    const { legs, girdles } = findLegs(mudfish);
    expect(legs.map((l) => l.id)).toEqual(['back-fin', 'front-fin']);
    expect(girdles).toHaveLength(2);
  });

  it('finds no legs on a chain of bones (the snake, the chain): no bone branches', () => {
    for (const name of ['snake', 'chain']) expect(findLegs(loadPreset(name)).legs).toEqual([]);
  });

  it('reads shapes, not names: bones renamed and listed in another order give the same legs', () => {
    const human = loadPreset('human');
    const doc = structuredClone(human.document);
    const rename = (id) => `b${doc.bones.findIndex((b) => b.id === id)}`;
    const renamed = doc.bones.map((b) => ({ ...b, id: rename(b.id), ...(b.parent ? { parent: rename(b.parent) } : {}) }));
    const reordered = { ...doc, bones: [renamed[0], ...renamed.slice(1).reverse()] };
    const m = validateSkeleton(reordered);
    const legs = findLegs(m).legs;
    expect(legs).toHaveLength(2);
    expect(legs.map((l) => l.bones.map((b) => m.bones[b].id).sort()).sort()).toEqual([['b10', 'b2', 'b3'], ['b11', 'b4', 'b5']]);
    expect(findLegs(m).hipHeight).toBeCloseTo(findLegs(human).hipHeight, 12);
  });

  it('measures from the creature\'s own lowest point, so a creature drawn in the air has the same legs', () => {
    const human = loadPreset('human');
    const doc = structuredClone(human.document);
    for (const b of doc.bones) { b.from[1] += 2; b.to[1] += 2; }
    const lifted = validateSkeleton(doc);
    expect(findLegs(lifted).legs).toHaveLength(2);
    expect(findLegs(lifted).hipHeight).toBeCloseTo(findLegs(human).hipHeight, 9);
  });

  it('takes a chain that branches again as no leg, and looks for legs below its branching bone', () => {
    // a torso with one pelvis bone, from which two legs hang
    const doc = {
      version: 1, name: 'pelvis', head: { radius: 0.1 },
      bones: [
        { id: 't', from: [0, 1], to: [0, 1.5], width: 0.2 },
        { id: 'p', parent: 't', from: [0, 1], to: [0, 0.9], width: 0.2 },
        { id: 'a', parent: 'p', from: [0, 0.9], to: [0.1, 0.02], width: 0.1 },
        { id: 'b', parent: 'p', from: [0, 0.9], to: [-0.1, 0.02], width: 0.1 },
      ],
      goal: { distance: 5 },
    };
    const m = validateSkeleton(doc);
    expect(findLegs(m).legs.map((l) => l.id)).toEqual(['a', 'b']);
  });
});

describe('legLength', () => {
  it("is the hips' drawn height for a creature with legs, the torso's height for one without", () => {
    expect(legLength(loadPreset('human'))).toBe(findLegs(loadPreset('human')).hipHeight);
    const snake = loadPreset('snake');
    // the torso's centre over the creature's lowest point
    expect(legLength(snake)).toBeCloseTo(snake.bones[0].y - (0.11 - 0.1), 9);
  });
});

describe('alongBone', () => {
  it("gives a point's place along a bone's axis in half lengths: −1 at its from end, +1 at its to end", () => {
    expect(alongBone(1, 0, 0, 0, 0, 1)).toBeCloseTo(1, 12);
    expect(alongBone(0, -2, 0, 0, -Math.PI / 2, 2)).toBeCloseTo(1, 12);
    expect(alongBone(0.5, 0.3, 0, 0, 0, 1)).toBeCloseTo(0.5, 12);
  });
});
