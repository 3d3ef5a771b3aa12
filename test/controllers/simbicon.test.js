// The simbicon controller (lib/controllers/simbicon/): its gene table, made by
// shape from the legs a creature has; its refusal of a creature without
// legs; and its state machine, driven by hand: mirrored legs half a stride
// apart, a swing foot's landing starting its stance, the clock waiting for a
// foot still in the air, torque-driven stance hips that hold the torso, and
// swing hips placed by the balance feedback.
import { describe, it, expect, beforeAll } from 'vitest';
import { simbicon, SIMBICON_DEFAULTS } from '../../lib/controllers/simbicon/index.js';
import { planOf, SPREAD, LAG_NUDGE } from '../../lib/controllers/simbicon/plan.js';
import { stridePeriod, dutyFactor, DEFAULT_FROUDE } from '../../lib/controllers/simbicon/gait.js';
import { findLegs } from '../../lib/creature/legs.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { gravityOf } from '../../lib/creature/scale.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { controllerSpec, controllerGenes } from '../../lib/controllers/index.js';
import { bodyFacts } from '../../lib/creature/body-facts.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { ConfigError } from '../../lib/support/errors.js';

const human = loadPreset('human');

describe('the simbicon gene table', () => {
  it("is the stride's, the torso's and the balance feedback's genes, one program for the human's two legs, and one for its two arms", () => {
    const names = simbicon.genes(human, SIMBICON_DEFAULTS, bodyFacts(human)).map((g) => g.name);
    expect(names.slice(0, 8)).toEqual(['stride', 'duty', 'lean', 'torsoStiffness', 'torsoDamping', 'balanceDistance', 'balanceSpeed', 'start']);
    expect(names.filter((n) => n.startsWith('girdle0.'))).toEqual([
      'girdle0.hip.swingEarly', 'girdle0.hip.swingLate',
      'girdle0.shin.stance', 'girdle0.shin.push', 'girdle0.shin.swingEarly', 'girdle0.shin.swingLate',
      'girdle0.foot.stance', 'girdle0.foot.push', 'girdle0.foot.swingEarly', 'girdle0.foot.swingLate',
    ]);
    // the waist on its own; the arms' two joints each shared by both arms
    expect(names.slice(18)).toEqual(['abdomen.offset', 'abdomen.amplitude', 'abdomen.phase', 'upper-arm.offset', 'upper-arm.amplitude', 'upper-arm.phase',
      'forearm.offset', 'forearm.amplitude', 'forearm.phase']);
    // 27 genes where the cpg has 67
    expect(names).toHaveLength(27);
  });

  it('starts each gene inside its range at SIMBICON\'s walk, with a search\'s first step a share of the range', () => {
    for (const name of ['human', 'spider', 'strider', 'mudfish']) {
      for (const g of simbicon.genes(loadPreset(name), SIMBICON_DEFAULTS, bodyFacts(loadPreset(name)))) {
        expect(g.min, g.name).toBeLessThan(g.max);
        expect(g.initial, g.name).toBeGreaterThanOrEqual(g.min);
        expect(g.initial, g.name).toBeLessThanOrEqual(g.max);
        expect(g.spread).toBe(SPREAD);
      }
    }
    const g = Object.fromEntries(simbicon.genes(human, SIMBICON_DEFAULTS, bodyFacts(human)).map((x) => [x.name, x]));
    // the knee bent forward early in the swing (a human's knee), the toes up
    expect(g['girdle0.shin.swingEarly'].initial).toBeCloseTo(-1.1, 9);
    expect(g['girdle0.foot.swingEarly'].initial).toBeGreaterThan(g['girdle0.foot.stance'].initial);
  });

  it('gives a quadruped a lag for its second girdle and one program per girdle, each leg turned from its own drawn pose', () => {
    const strider = loadPreset('strider');
    const names = simbicon.genes(strider, SIMBICON_DEFAULTS, bodyFacts(strider)).map((x) => x.name);
    expect(names).toContain('girdle1.lag');
    // the strider's girdles each hold two legs of two bones (of different shapes): one program per girdle
    expect(names.filter((n) => n.endsWith('.hip.swingEarly'))).toEqual(['girdle0.hip.swingEarly', 'girdle1.hip.swingEarly']);
    expect(planOf(strider, bodyFacts(strider)).legTurns.some((t) => t.hip !== 0)).toBe(true);
    expect(planOf(human, bodyFacts(human)).legTurns.every((t) => t.hip === 0 && t.joints.every((x) => x === 0))).toBe(true);
    // a walk's footfall order is built in (the fore girdle a quarter stride behind the hind); the gene only nudges it
    expect(planOf(strider, bodyFacts(strider)).walkLag).toEqual([0, 0.25]);
    const lag = Object.fromEntries(simbicon.genes(strider, SIMBICON_DEFAULTS, bodyFacts(strider)).map((x) => [x.name, x]))['girdle1.lag'];
    expect([lag.min, lag.initial, lag.max]).toEqual([-LAG_NUDGE, 0, LAG_NUDGE]);
  });

  it('reads shapes, not names: a human with renamed bones gets the same table, bone for bone', () => {
    const doc = structuredClone(human.document);
    const rename = (id) => `b${doc.bones.findIndex((b) => b.id === id)}`;
    const renamed = validateSkeleton({ ...doc, bones: doc.bones.map((b) => ({ ...b, id: rename(b.id), ...(b.parent ? { parent: rename(b.parent) } : {}) })) });
    const strip = (genes) => genes.map((g) => [g.min, g.max, g.initial]);
    expect(strip(simbicon.genes(renamed, SIMBICON_DEFAULTS, bodyFacts(renamed)))).toEqual(strip(simbicon.genes(human, SIMBICON_DEFAULTS, bodyFacts(human))));
  });

  it('refuses a creature with fewer than two legs, naming the controller and what to use instead', () => {
    const snake = loadPreset('snake');
    expect(() => controllerGenes(snake, controllerSpec(resolveConfig({ controller: 'simbicon' })), bodyFacts(snake))).toThrow(ConfigError);
    expect(() => simbicon.genes(snake, SIMBICON_DEFAULTS, bodyFacts(snake))).toThrow(expect.objectContaining({ path: 'controller', message: expect.stringMatching(/needs a creature with two or more legs.*"snake" has 0: use cpg or neural/) }));
  });
});

/** Senses as the simulation fills them, set by hand: the creature standing as drawn. */
function senses(model) {
  const n = model.joints.length;
  const nb = model.bones.length + 1;
  const s = {
    step: 0, time: 0, angles: new Float64Array(n), speeds: new Float64Array(n), tilt: 0, torsoSpeed: 0, contacts: new Uint8Array(model.bones.length),
    headHeight: 0, headVx: 0, headVy: 0, targetSpeed: NaN, poses: new Float64Array(nb * 3), velocities: new Float64Array(nb * 3), torques: new Float64Array(n), read() {},
  };
  model.bones.forEach((b, i) => s.poses.set([b.x, b.y, b.angle], 3 * i));
  s.poses.set([model.head.x, model.head.y, 0], 3 * model.bones.length);
  return s;
}

describe('the simbicon state machine', () => {
  const genes = simbicon.genes(human, SIMBICON_DEFAULTS, bodyFacts(human));
  const at = (name) => genes.findIndex((g) => g.name === name);
  const chromosome = (set = {}) => genes.map((g) => set[g.name] ?? g.initial);
  const [left, right] = findLegs(human).legs;
  const hipOf = (l) => l.joints[0];
  const tL = Math.sqrt(findLegs(human).hipHeight / gravityOf(human));
  const foot = (s, l, down) => { for (const x of l.soles) s.contacts[x.bone] = down ? 1 : 0; };
  /** One drive: the motor speeds and torque limits it writes. */
  const drive = (ctrl, s) => {
    const out = new Float64Array(human.joints.length);
    const limits = new Float64Array(human.joints.length).fill(-1);
    ctrl.drive(s, out, limits);
    s.step += 1;
    s.time = s.step / 60;
    return { out, limits };
  };
  const stance = (r, l) => Number.isFinite(r.limits[hipOf(l)]);

  it("starts with the front leg's swing and the back leg's stance: a swing hip is a servo, a stance hip on the ground is driven by torque", () => {
    const ctrl = simbicon.create(human, SIMBICON_DEFAULTS, chromosome(), bodyFacts(human));
    const s = senses(human);
    foot(s, left, true); foot(s, right, true);
    const r = drive(ctrl, s);
    // the human's left foot is drawn in front
    expect(stance(r, left)).toBe(false);
    expect(stance(r, right)).toBe(true);
    expect(r.limits[hipOf(right)]).toBeGreaterThanOrEqual(0);
  });

  it('puts the torque on the torso that the lean asks for, split between the planted hips, and takes up a swing hip\'s', () => {
    // the clock started at the left leg's stance: both legs in stance (the left at 0, the right at 0.5, the duty 0.58)
    const c = chromosome({ lean: -0.2, torsoDamping: 0, start: -dutyFactor(DEFAULT_FROUDE) });
    const ctrl = simbicon.create(human, SIMBICON_DEFAULTS, c, bodyFacts(human));
    const s = senses(human);
    foot(s, left, true); foot(s, right, true);
    const r = drive(ctrl, s);
    const K = c[at('torsoStiffness')] * planOf(human, bodyFacts(human)).upperWeight;
    // a torque of K × (lean − tilt) on the torso, half from each hip: each motor drives its thigh with the opposite
    expect(r.limits[hipOf(left)]).toBeCloseTo((K * 0.2) / 2, 12);
    expect(r.limits[hipOf(right)]).toBeCloseTo((K * 0.2) / 2, 12);
    expect(Math.sign(r.out[hipOf(left)])).toBe(1);
  });

  it('lifts no leg before the one swinging ahead of it lands: the clock waits for a swing foot still in the air', () => {
    const ctrl = simbicon.create(human, SIMBICON_DEFAULTS, chromosome(), bodyFacts(human));
    const s = senses(human);
    foot(s, right, true);
    // the left foot swings and never comes down: its swing ends at 0.4 of a stride, and the right leg stays
    // in stance while the clock waits half a stride more
    const period = stridePeriod(DEFAULT_FROUDE) * tL;
    let swingsTogether = 0;
    for (let k = 0; k < Math.round(0.9 * period * 60); k++) {
      const r = drive(ctrl, s);
      if (!stance(r, left) && !stance(r, right)) swingsTogether += 1;
    }
    expect(swingsTogether).toBe(0);
    // and no longer: a foot that never lands does not stop the stride for good
    let swung = false;
    for (let k = 0; k < Math.round(0.5 * period * 60); k++) if (!stance(drive(ctrl, s), right)) swung = true;
    expect(swung).toBe(true);
  });

  it('lands a swing foot that touches the ground late in its swing, and swings the other leg after its stance', () => {
    const ctrl = simbicon.create(human, SIMBICON_DEFAULTS, chromosome(), bodyFacts(human));
    const s = senses(human);
    foot(s, right, true);
    const period = stridePeriod(DEFAULT_FROUDE) * tL;
    const duty = dutyFactor(DEFAULT_FROUDE);
    // the left leg's swing lasts (1 − duty) of the stride: let it pass 80% of that in the air, then land it
    for (let k = 0; k < Math.floor(0.8 * (1 - duty) * period * 60) - 1; k++) expect(stance(drive(ctrl, s), left)).toBe(false);
    foot(s, left, true);
    expect(stance(drive(ctrl, s), left)).toBe(true);
    // both down, then the right leg's stance ends half a stride after the left's began, less the double support
    let k = 0;
    while (stance(drive(ctrl, s), right) && k < 600) k += 1;
    expect(k / 60).toBeCloseTo((duty - 0.5) * period, 1);
  });

  it('steps further ahead the further the centre of mass is ahead of the planted feet (c_d) and the faster than asked it goes (c_v)', () => {
    const hipTarget = (set, move) => {
      const ctrl = simbicon.create(human, { ...SIMBICON_DEFAULTS, stiffness: 1 }, chromosome(set), bodyFacts(human));
      const s = senses(human);
      foot(s, right, true);
      move(s);
      // stiffness 1 and the hip at its drawn angle: the servo's speed is (target − 0) / tL
      return drive(ctrl, s).out[hipOf(left)] * tL;
    };
    const still = (s) => {};
    const ahead = (s) => { for (let b = 0; b < s.poses.length / 3; b++) if (b !== right.foot) s.poses[3 * b] += 0.1; };
    const fast = (s) => { for (let b = 0; b < s.velocities.length / 3; b++) s.velocities[3 * b] = 1; };
    const h = findLegs(human).hipHeight;
    expect(hipTarget({ balanceDistance: 1, balanceSpeed: 0 }, ahead) - hipTarget({ balanceDistance: 1, balanceSpeed: 0 }, still)).toBeCloseTo(0.1 / h, 1);
    expect(hipTarget({ balanceDistance: 0, balanceSpeed: 1 }, fast) - hipTarget({ balanceDistance: 0, balanceSpeed: 1 }, still)).toBeCloseTo(1 / (h / tL), 6);
  });
});

describe('simbicon on real physics', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it('gives the same bits twice, and is told the speed the locomotion profile asks for', () => {
    const config = resolveConfig({ controller: 'simbicon', fitness: 'locomotion', locomotion: { seconds: 3 } });
    const c = controllerGenes(human, controllerSpec(config), bodyFacts(human)).map((g) => g.initial);
    const a = simulate(engine, human, c, { ...simulationOptions(config), recordEvery: 10 });
    const b = simulate(engine, human, c, { ...simulationOptions(config), recordEvery: 10 });
    expect(b.fitness).toEqual(a.fitness);
    expect(b.trajectory.poses).toEqual(a.trajectory.poses);
    // another target speed steers it otherwise
    const faster = resolveConfig({ controller: 'simbicon', fitness: 'locomotion', locomotion: { seconds: 3, froude: 1 } });
    expect(simulate(engine, human, c, { ...simulationOptions(faster), recordEvery: 10 }).trajectory.poses).not.toEqual(a.trajectory.poses);
  });
});

describe('the stride at the speed asked for', () => {
  it("takes animals' stride period (Alexander's 2.3 Fr^0.3 leg lengths at √(Fr g h)) and a walk's duty below the walk–run transition, a run's from it", () => {
    expect(stridePeriod(0.25)).toBeCloseTo(2.3 * 0.25 ** -0.2, 12);
    expect(stridePeriod(1)).toBeCloseTo(2.3, 12);
    for (const f of [0.05, 0.1, 0.25, 0.4, 0.49]) expect(dutyFactor(f)).toBeGreaterThan(0.5);
    for (const f of [0.5, 1, 2, 4]) expect(dutyFactor(f)).toBeLessThan(0.5);
  });

  it('walks with both feet down between steps when asked for a walking speed, and runs with both up when asked for a run', () => {
    const genes = simbicon.genes(human, SIMBICON_DEFAULTS, bodyFacts(human));
    const [left, right] = findLegs(human).legs;
    const h = findLegs(human).hipHeight;
    const phases = (froude) => {
      // no early landing (minSwing 1), every foot on the ground when in stance: the clock runs free, its schedule seen whole
      const ctrl = simbicon.create(human, { ...SIMBICON_DEFAULTS, minSwing: 1 }, genes.map((g) => g.initial), bodyFacts(human));
      const s = senses(human);
      s.targetSpeed = Math.sqrt(froude * gravityOf(human) * h);
      for (const x of [...left.soles, ...right.soles]) s.contacts[x.bone] = 1;
      const counts = { both: 0, none: 0 };
      for (let k = 0; k < 600; k++) {
        const out = new Float64Array(human.joints.length), limits = new Float64Array(human.joints.length);
        ctrl.drive(s, out, limits);
        const l = Number.isFinite(limits[left.joints[0]]), r = Number.isFinite(limits[right.joints[0]]);
        if (l && r) counts.both += 1;
        if (!l && !r) counts.none += 1;
        s.step += 1; s.time = s.step / 60;
      }
      return counts;
    };
    const walk = phases(0.25), run = phases(1);
    expect(walk.both).toBeGreaterThan(0);
    expect(walk.none).toBe(0);
    expect(run.none).toBeGreaterThan(0);
    expect(run.both).toBe(0);
  });
});
