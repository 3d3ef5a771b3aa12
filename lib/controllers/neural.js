// A small feed-forward network whose weights are the genes (Karl Sims 1994;
// Keiwan's Evolution). Inputs, each scaled by the creature's own size and
// natural time so that one setting fits every creature:
//   each joint's angle (rad) and speed (/ maxSpeed), each bone's ground
//   contact (0/1), the torso's tilt (rad) and angular speed (× natural time),
//   the head's height above its start (/ size) and velocity (/ size per
//   natural time), a clock (sin and cos of 2π t / period) and a bias.
// One hidden layer of tanh units (none with hidden 0); each output, through
// tanh, is a joint's angle target within ±outputRange, held by the servo.
// Each layer divides its sums by √(its inputs), so that weights drawn over
// the genes' range neither saturate nor vanish however many inputs there are.
import { servoSpeed, SERVO_DEFAULTS } from './servo.js';
import { PERIOD_GENE } from './cpg.js';
import { integerIn, numberIn, withSpec } from '../support/options.js';
import { cos, sin, tanh } from '../math/index.js';

export const NEURAL_DEFAULTS = Object.freeze({
  ...SERVO_DEFAULTS,
  /** hidden tanh units (0: the inputs drive the outputs directly) */
  hidden: 4,
  /** rad: the largest joint target; the joint's limits lie limitMargin beyond it */
  outputRange: 1.2,
  limitMargin: 0.3,
});

export const NEURAL_RULES = {
  servoGain: withSpec(numberIn(0, 1e4, { openMin: true }), { description: '1/s: how fast the servo closes on its target' }),
  maxSpeed: withSpec(numberIn(0, 1e3, { openMin: true }), { description: "rad/s: the servo's top speed" }),
  hidden: withSpec(integerIn(0, 64), { description: 'hidden tanh units (0: the inputs drive the outputs directly)' }),
  outputRange: withSpec(numberIn(0, 3, { openMin: true }), { description: 'rad: the largest joint target' }),
  limitMargin: withSpec(numberIn(0, 3), { description: "rad: each joint's limits lie this far beyond its targets' range" }),
};

/** Weight genes range over [−WEIGHT, WEIGHT] (Keiwan's initial range). */
const WEIGHT = 3;

/**
 * Inputs of the network for a creature (the bias included).
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 */
export const inputCount = (model) => 2 * model.joints.length + model.bones.length + 2 + 3 + 2 + 1;

/** @type {import('./index.js').ControllerKind<'neural', typeof NEURAL_DEFAULTS>} */
export const neural = Object.freeze({
  name: 'neural',
  label: 'a neural network',
  settingsKey: 'neural',
  description: 'a feed-forward network reading joints, contacts, torso, head and a clock; outputs joint targets held by a servo',
  defaults: NEURAL_DEFAULTS,
  rules: NEURAL_RULES,
  genes(model, settings) {
    const inputs = inputCount(model);
    const n = model.joints.length;
    const h = settings.hidden;
    /** @type {import('../genome/gene.js').Gene[]} */
    const genes = [PERIOD_GENE];
    const weight = /** @param {string} name */ (name) => genes.push(Object.freeze({ name, min: -WEIGHT, max: WEIGHT, kind: 'real', unit: '', description: 'a weight of the network' }));
    if (h > 0) {
      for (let u = 0; u < h; u++) for (let i = 0; i < inputs; i++) weight(`hidden${u}.in${i}`);
      for (let o = 0; o < n; o++) for (let u = 0; u <= h; u++) weight(`${model.joints[o].name}.${u === h ? 'bias' : `hidden${u}`}`);
    } else {
      for (let o = 0; o < n; o++) for (let i = 0; i < inputs; i++) weight(`${model.joints[o].name}.in${i}`);
    }
    return genes;
  },
  create(model, settings, chromosome, body) {
    const n = model.joints.length;
    const bones = model.bones.length;
    const inputs = inputCount(model);
    const h = settings.hidden;
    const t0 = body.naturalTime;
    const size = body.size;
    const period = chromosome[0] * t0;
    const w = Float64Array.from(chromosome).subarray(1);
    const x = new Float64Array(inputs);
    const hid = new Float64Array(h + 1);
    hid[h] = 1;
    const inScale = 1 / Math.sqrt(inputs);
    const hidScale = 1 / Math.sqrt(h + 1);
    const { servoGain, maxSpeed, outputRange } = settings;
    const limit = outputRange + settings.limitMargin;
    const lower = new Float64Array(n).fill(-limit);
    const upper = new Float64Array(n).fill(limit);
    const omega = 2 * Math.PI / period;
    return {
      jointCount: n, lower, upper,
      needs: { torso: true, contacts: true, head: true },
      /**
       * @param {import('./senses.js').Senses} s
       * @param {Float64Array} out  motor speeds, rad/s
       */
      drive(s, out) {
        let k = 0;
        for (let j = 0; j < n; j++) { x[k++] = s.angles[j]; x[k++] = s.speeds[j] / maxSpeed; }
        for (let b = 0; b < bones; b++) x[k++] = s.contacts[b];
        x[k++] = s.tilt; x[k++] = s.torsoSpeed * t0;
        x[k++] = s.headHeight / size; x[k++] = (s.headVx * t0) / size; x[k++] = (s.headVy * t0) / size;
        x[k++] = sin(omega * s.time); x[k++] = cos(omega * s.time);
        x[k] = 1;
        let g = 0;
        if (h > 0) {
          for (let u = 0; u < h; u++) {
            let sum = 0;
            for (let i = 0; i < inputs; i++) sum += w[g++] * x[i];
            hid[u] = tanh(sum * inScale);
          }
          for (let j = 0; j < n; j++) {
            let sum = 0;
            for (let u = 0; u <= h; u++) sum += w[g++] * hid[u];
            out[j] = servoSpeed(outputRange * tanh(sum * hidScale), s.angles[j], servoGain, maxSpeed);
          }
        } else {
          for (let j = 0; j < n; j++) {
            let sum = 0;
            for (let i = 0; i < inputs; i++) sum += w[g++] * x[i];
            out[j] = servoSpeed(outputRange * tanh(sum * inScale), s.angles[j], servoGain, maxSpeed);
          }
        }
      },
    };
  },
});
