// A central pattern generator: one shared clock for the whole creature (its
// period is a gene) and, per joint, a wave with an amplitude, a phase, a duty
// cycle and an offset. The wave is the joint's angle target, plus a gain on
// the torso's tilt (the feedback that keeps a biped upright) and one on its
// angular speed (a damper on that feedback), held by the servo. Optionally the clock restarts when a chosen bone lands, which
// entrains the rhythm to the body (Ijspeert 2008).
//
// The shared clock and per-joint amplitude/phase/duty follow Cully et al.'s
// hexapod controller (2015), with a smooth duty-cycle wave in place of their
// Gaussian-smoothed square wave.
import { servoSpeed, SERVO_DEFAULTS } from './servo.js';
import { numberIn, withSpec } from '../support/options.js';
import { ConfigError } from '../support/errors.js';
import { brief, briefKey } from '../support/brief.js';
import { cos } from '../math/index.js';

export const CPG_DEFAULTS = Object.freeze({
  ...SERVO_DEFAULTS,
  /** rad: each joint's limits lie this far beyond the range its wave sweeps */
  limitMargin: 0.3,
  /** the id of the bone whose landing restarts the clock; null: the clock runs free */
  resetBone: /** @type {string | null} */ (null),
});

export const CPG_RULES = {
  servoGain: withSpec(numberIn(0, 1e4, { openMin: true }), { description: '1/s: how fast the servo closes on its target' }),
  maxSpeed: withSpec(numberIn(0, 1e3, { openMin: true }), { description: "rad/s: the servo's top speed" }),
  limitMargin: withSpec(numberIn(0, 3), { description: "rad: each joint's limits lie this far beyond the range its wave sweeps" }),
  resetBone: withSpec((v) => (v === null || (typeof v === 'string' && v.length > 0) ? null : 'expected a bone id or null'),
    { type: ['string', 'null'], description: 'the id of the bone whose landing restarts the clock; null: the clock runs free' }),
};

/** The per-joint genes, in order. */
/** @type {readonly import('../genome/gene.js').Gene[]} */
const JOINT_GENES = Object.freeze([
  { name: 'amplitude', min: 0, max: 1.5, kind: 'real', unit: 'rad', description: 'half the swing of the joint target' },
  { name: 'phase', min: 0, max: 1, kind: 'real', unit: 'periods', description: 'where in the shared period this joint starts its wave' },
  { name: 'duty', min: 0.1, max: 0.9, kind: 'real', unit: '', description: 'share of the period spent sweeping from +amplitude to −amplitude' },
  { name: 'offset', min: -1, max: 1, kind: 'real', unit: 'rad', description: 'centre of the swing, from the drawn pose' },
  { name: 'tiltGain', min: -2, max: 2, kind: 'real', unit: 'rad/rad', description: "added to the target per radian of the torso's tilt" },
  { name: 'tiltRateGain', min: -1, max: 1, kind: 'real', unit: 'rad per rad/√(size/g)', description: "added to the target per unit of the torso's angular speed (in radians per natural time)" },
]);
export const CPG_GENES_PER_JOINT = JOINT_GENES.length;

/** The shared period gene, in units of the creature's natural time √(size/g) (the body's naturalTime). */
/** @type {Readonly<import('../genome/gene.js').Gene>} */
export const PERIOD_GENE = Object.freeze({
  name: 'period', min: 1, max: 8, kind: 'real', unit: '√(size/g)', description: 'the shared period, in natural times of the creature',
});

/**
 * The wave of a joint: +1 at phase 0, down to −1 at phase `duty`, back to +1
 * at phase 1, along half cosines (continuous, with zero slope at both turns).
 * @param {number} phi  in [0, 1)
 * @param {number} duty in (0, 1)
 */
export function dutyWave(phi, duty) {
  return phi < duty ? cos((Math.PI * phi) / duty) : -cos((Math.PI * (phi - duty)) / (1 - duty));
}

/**
 * The bone index a reset bone id names, or -1.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {string | null} id
 */
export function resetBoneIndex(model, id) {
  if (id === null) return -1;
  const i = model.bones.findIndex((b) => b.id === id);
  // both cut short: the id is a config's, of any length, and a creature may have many bones
  if (i < 0) throw new ConfigError(`unknown bone ${brief(id)} (bones: ${briefKey(model.bones.map((b) => b.id).join(', '), 400)})`, { path: 'cpg.resetBone' });
  return i;
}

/** @type {import('./index.js').ControllerKind<'cpg', typeof CPG_DEFAULTS>} */
export const cpg = Object.freeze({
  name: 'cpg',
  label: 'a central pattern generator',
  settingsKey: 'cpg',
  description: 'a shared clock; per joint amplitude, phase, duty cycle, offset and torso tilt and tilt-rate gains give a target held by a servo',
  defaults: CPG_DEFAULTS,
  rules: CPG_RULES,
  genes(model, settings) {
    resetBoneIndex(model, settings.resetBone);
    /** @type {import('../genome/gene.js').Gene[]} */
    const genes = [PERIOD_GENE];
    for (const j of model.joints) for (const g of JOINT_GENES) genes.push(Object.freeze({ ...g, name: `${j.name}.${g.name}` }));
    return genes;
  },
  create(model, settings, chromosome, body) {
    const n = model.joints.length;
    const period = chromosome[0] * body.naturalTime;
    const amplitude = new Float64Array(n), phase = new Float64Array(n), duty = new Float64Array(n);
    const offset = new Float64Array(n), tiltGain = new Float64Array(n), tiltRateGain = new Float64Array(n);
    const t0 = body.naturalTime;
    const lower = new Float64Array(n), upper = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      const g = 1 + j * CPG_GENES_PER_JOINT;
      amplitude[j] = chromosome[g]; phase[j] = chromosome[g + 1]; duty[j] = chromosome[g + 2];
      offset[j] = chromosome[g + 3]; tiltGain[j] = chromosome[g + 4]; tiltRateGain[j] = chromosome[g + 5] * t0;
      lower[j] = Math.min(0, offset[j] - amplitude[j]) - settings.limitMargin;
      upper[j] = Math.max(0, offset[j] + amplitude[j]) + settings.limitMargin;
    }
    const { servoGain, maxSpeed } = settings;
    const reset = resetBoneIndex(model, settings.resetBone);
    let clockStart = 0;
    let wasTouching = 0;
    return {
      jointCount: n, lower, upper,
      needs: { torso: true, contacts: reset >= 0 },
      /**
       * @param {import('./senses.js').Senses} s
       * @param {Float64Array} out  motor speeds, rad/s
       */
      drive(s, out) {
        if (reset >= 0) {
          const touching = s.contacts[reset];
          if (touching && !wasTouching) clockStart = s.time;
          wasTouching = touching;
        }
        const clock = (s.time - clockStart) / period;
        for (let j = 0; j < n; j++) {
          const p = clock + phase[j];
          const target = offset[j] + amplitude[j] * dutyWave(p - Math.floor(p), duty[j]) + tiltGain[j] * s.tilt + tiltRateGain[j] * s.torsoSpeed;
          out[j] = servoSpeed(target, s.angles[j], servoGain, maxSpeed);
        }
      },
    };
  },
});
