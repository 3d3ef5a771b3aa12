// A walking controller after SIMBICON (Yin, Loken & van de Panne 2007), for
// any creature with two or more legs (lib/creature/legs.js); its gene table
// is the plan's (plan.js). One stride clock drives every leg; a girdle's legs
// run one program half a stride apart (three legs a third apart), so that
// mirrored legs can only alternate (SIMBICON's and Geijtenbeek et al. 2013's
// symmetry), and each girdle after the first lags the first in a walk's
// footfall order, nudged by a gene. A leg
// is in stance for the first `duty` of its stride and swings for the rest:
//   - A swing foot that lands late in its swing starts its stance then and
//     there, moving the clock with it; the clock waits (up to half a stride)
//     for one that has not landed by the end of its swing. The rhythm follows
//     the feet, and no leg lifts before the one swinging ahead of it is down.
//   - A planted stance hip holds the torso at its lean in world coordinates:
//     the planted hips between them (of every girdle) put a PD torque on the
//     torso's tilt and take up what the swing hips put on it (SIMBICON's
//     τ_stance = −τ_torso − τ_swing), their motors driven by torque. (Stance
//     legs that swept back to a target angle instead, on a creature with
//     several girdles, fought each other: only the longest reached the ground.)
//   - A swing hip holds its thigh at a world angle from straight down,
//     early then late in the swing, plus the balance feedback c_d·d + c_v·v:
//     d the centre of mass's distance ahead of the planted feet, v its speed
//     over the speed the fitness asks for (the speed itself where none is
//     asked), so that a creature that falls ahead or lags steps to match.
//   - Every other joint of a leg holds an angle between its bones in stance,
//     turns to another for the push-off that ends it, and holds two in the
//     swing; the joints outside the legs swing with the stride.
// Gains and times are in the creature's own units (its leg length and
// √(leg / g)), so that one gene table means the same on every creature.
import { servoSpeed } from '../servo.js';
import { numberIn, withSpec } from '../../support/options.js';
import { planOf, wrap, frac, KNEE_SPAN, LIMB_SPAN } from './plan.js';
import { stridePeriod, dutyFactor, DEFAULT_FROUDE } from './gait.js';
import { cos } from '../../math/index.js';

export const SIMBICON_DEFAULTS = Object.freeze({
  /** the servos' gain, per leg time √(leg/g): 3 is 11 /s on the human */
  stiffness: 3,
  /** rad per leg time: the servos' top speed (a torque-driven hip's speed it never reaches) */
  maxSpeed: 25,
  /** rad: each joint's limits lie this far beyond the range its genes can ask */
  limitMargin: 0.3,
  /** share of a swing after which a swing foot that touches the ground has landed */
  minSwing: 0.7,
  /** strides the clock waits, at most, for a swing foot that has not landed by the end of its swing */
  maxWait: 0.5,
});

export const SIMBICON_RULES = {
  stiffness: withSpec(numberIn(0, 1e3, { openMin: true }), { description: "the servos' gain, per leg time √(leg/g)" }),
  maxSpeed: withSpec(numberIn(0, 1e4, { openMin: true }), { description: "rad per leg time: the servos' top speed" }),
  limitMargin: withSpec(numberIn(0, 3), { description: "rad: each joint's limits lie this far beyond the range its genes can ask" }),
  minSwing: withSpec(numberIn(0, 1), { description: 'share of a swing after which a swing foot that touches the ground has landed' }),
  maxWait: withSpec(numberIn(0, 100), { description: 'strides the clock waits, at most, for a swing foot that has not landed' }),
};

const SWING = 0, PLANTED = 1, REACHING = 2;

/** 0 before `from`, 1 after `to`, a half cosine between. @param {number} x @param {number} from @param {number} to */
const ramp = (x, from, to) => (x <= from ? 0 : x >= to ? 1 : 0.5 - 0.5 * cos((Math.PI * (x - from)) / (to - from)));

/** @type {import('../index.js').ControllerKind<'simbicon', typeof SIMBICON_DEFAULTS>} */
export const simbicon = Object.freeze({
  name: 'simbicon',
  label: 'a walking state machine after SIMBICON for creatures with legs',
  settingsKey: 'simbicon',
  description: 'a stride state machine after SIMBICON for a creature with two or more legs: a girdle\'s legs half a stride apart, stepping when their feet land; stance hips hold the torso, swing hips place the foot with balance feedback',
  defaults: SIMBICON_DEFAULTS,
  rules: SIMBICON_RULES,
  genes: (model, settings, body) => planOf(model, body).genes,
  create(model, settings, c, body) {
    const plan = planOf(model, body);
    const { legs, programs, legProgram, legTurns, limbs, drawnRel } = plan;
    const bones = model.bones;
    const n = model.joints.length;
    const L = plan.hipHeight;
    const tL = Math.sqrt(L / body.gravity);
    const vL = L / tL;
    const g = body.gravity;
    const strideShare = c[0], dutyShift = c[1];
    const lean = c[2], torsoK = c[3] * plan.upperWeight, damping = c[4] * tL, cd = c[5], cv = c[6];
    // the stride at the speed asked for: its period and duty follow what animals do at that speed
    let period = 0, duty = 0, asked = NaN;
    const stride = /** @param {number} speed */ (speed) => {
      asked = speed;
      const froude = speed >= 0 ? (speed * speed) / (g * L) : DEFAULT_FROUDE;
      period = strideShare * stridePeriod(froude) * tL;
      duty = Math.min(0.85, Math.max(0.2, dutyFactor(froude) + dutyShift));
    };
    stride(NaN);
    const gain = settings.stiffness / tL;
    const maxSpeed = settings.maxSpeed / tL;
    const { minSwing, maxWait } = settings;
    const psi = legs.map((l) => plan.legOffset[l.index] + plan.walkLag[l.girdle] + (plan.lag[l.girdle] >= 0 ? c[plan.lag[l.girdle]] : 0));
    const { lower, upper } = jointLimits(plan, n, settings.limitMargin);
    const mass = [...bones.map((b) => b.mass), model.head.mass];
    const totalMass = mass.reduce((a, b) => a + b, 0);
    const soleBones = legs.map((l) => [...new Set(l.soles.map((x) => x.bone))]);
    const down = /** @param {import('../senses.js').Senses} s @param {import('../../creature/legs.js').Leg} l */ (s, l) => { for (const b of soleBones[l.index]) if (s.contacts[b]) return true; return false; };
    /**
     * The hip's target joint angle for the thigh at θ from straight down, given its parent's angle now.
     * @param {Float64Array} P  the bodies' poses @param {import('../../creature/legs.js').Leg} l @param {number} theta
     */
    const hipTarget = (P, l, theta) => wrap(-Math.PI / 2 + theta - bones[l.bones[0]].angle) - (P[3 * l.parent + 2] - bones[l.parent].angle);
    const state = new Uint8Array(legs.length);
    // whether each leg has landed since its last swing (every leg stands at the start)
    const landed = new Uint8Array(legs.length).fill(1);
    // set at the first step, once the stride's duty at the speed asked for is known
    let clock = NaN;
    let lastTime = 0;
    let waited = 0;
    const land = /** @param {import('../../creature/legs.js').Leg} l */ (l) => { landed[l.index] = 1; };

    /** The clock's advance this step, waiting for a swing foot still in the air, then moved on by a landing. @param {import('../senses.js').Senses} s */
    function tick(s) {
      if (s.targetSpeed !== asked && !(Number.isNaN(s.targetSpeed) && Number.isNaN(asked))) stride(s.targetSpeed);
      if (Number.isNaN(clock)) clock = frac(duty - plan.frontOffset + c[plan.start]);
      const dt = (s.time - lastTime) / period;
      lastTime = s.time;
      let reaching = false;
      for (const l of legs) {
        if (frac(clock + psi[l.index]) >= duty) landed[l.index] = 0;
        else if (!landed[l.index]) { if (down(s, l)) land(l); else reaching = true; }
      }
      // (once past the longest wait, the clock goes on until every foot is down again)
      if (!reaching) waited = 0;
      if (reaching && waited < maxWait) waited += dt; else clock += dt;
      for (const l of legs) {
        const phi = frac(clock + psi[l.index]);
        if (phi >= duty && (phi - duty) / (1 - duty) >= minSwing && down(s, l)) { clock += 1 - phi; land(l); break; }
      }
    }

    return {
      jointCount: n, lower, upper,
      needs: { torso: true, contacts: true, bodies: true, torques: true },
      limitsTorque: true,
      drive(s, out, limits) {
        tick(s);
        // the centre of mass, and the planted feet's mean x (every foot's when none is planted)
        const P = s.poses, V = s.velocities;
        let cx = 0, cvx = 0;
        for (let b = 0; b < mass.length; b++) { cx += mass[b] * P[3 * b]; cvx += mass[b] * V[3 * b]; }
        cx /= totalMass; cvx /= totalMass;
        let fx = 0, planted = 0, swingTorque = 0;
        for (const l of legs) {
          const swinging = frac(clock + psi[l.index]) >= duty;
          state[l.index] = swinging ? SWING : down(s, l) ? PLANTED : REACHING;
          if (state[l.index] === PLANTED) { fx += footX(P, l, bones); planted += 1; }
          if (swinging) swingTorque += s.torques[l.joints[0]];
        }
        if (planted === 0) { for (const l of legs) fx += footX(P, l, bones); fx /= legs.length; } else fx /= planted;
        const d = (cx - fx) / L;
        const v = (cvx - (s.targetSpeed >= 0 ? s.targetSpeed : 0)) / vL;
        const stanceTorque = (-torsoK * (lean - s.tilt - damping * s.torsoSpeed) - swingTorque) / (planted || 1);
        for (const l of legs) {
          const p = programs[legProgram[l.index]];
          const turn = legTurns[l.index];
          const hip = l.joints[0];
          const phi = frac(clock + psi[l.index]);
          const sw = state[l.index] === SWING ? (phi - duty) / (1 - duty) : 1;
          // limitsTorque: the simulation hands this kind the motors' limits
          /** @type {Float64Array} */ (limits)[hip] = Infinity;
          if (state[l.index] === PLANTED) {
            // a speed it never reaches: the motor applies its limit, the torque
            out[hip] = stanceTorque > 0 ? maxSpeed : -maxSpeed;
            /** @type {Float64Array} */ (limits)[hip] = Math.abs(stanceTorque);
          } else {
            // swinging: from the early target to the late one with the feedback; reaching: the late one
            const w = ramp(sw, 0.45, 0.55);
            out[hip] = servoSpeed(hipTarget(P, l, (1 - w) * c[p.hipEarly] + w * c[p.hipLate] + turn.hip + cd * d + cv * v), s.angles[hip], gain, maxSpeed);
          }
          const w = ramp(sw, 0.45, 0.55);
          const u = ramp(sw, 0, 0.1);
          // in stance from its angle there to the push-off over the stance's last 40%; in the swing from there on
          const push = state[l.index] === SWING ? 1 : ramp(phi / duty, 0.6, 1);
          p.joints.forEach((pj, k) => {
            const j = l.joints[k + 1];
            const held = (1 - push) * c[pj.stance] + push * c[pj.push];
            const a = turn.joints[k] + (state[l.index] === PLANTED ? held : (1 - w) * ((1 - u) * held + u * c[pj.early]) + w * c[pj.late]);
            out[j] = servoSpeed(wrap(a - drawnRel[j + 1]), s.angles[j], gain, maxSpeed);
            /** @type {Float64Array} */ (limits)[j] = Infinity;
          });
        }
        for (const o of limbs) {
          const p = o.program;
          const a = p.centre + c[p.offset] + c[p.amplitude] * cos(2 * Math.PI * (clock + c[p.phase] + o.shift));
          out[o.joint] = servoSpeed(wrap(a - drawnRel[o.joint + 1]), s.angles[o.joint], gain, maxSpeed);
        }
      },
    };
  },
});

/**
 * Each joint's limits, around its drawn pose (0): wide enough for any target
 * its genes can ask, plus the margin; a hip's a half turn either way.
 * @param {import('./plan.js').Plan} plan
 * @param {number} n  joints
 * @param {number} margin  rad
 */
function jointLimits(plan, n, margin) {
  const lower = new Float64Array(n).fill(-Math.PI), upper = new Float64Array(n).fill(Math.PI);
  /** @param {number} joint @param {number} centre @param {number} span */
  const set = (joint, centre, span) => {
    const d = wrap(centre - plan.drawnRel[joint + 1]);
    lower[joint] = Math.min(0, d - span) - margin;
    upper[joint] = Math.max(0, d + span) + margin;
  };
  for (const l of plan.legs) plan.programs[plan.legProgram[l.index]].joints.forEach((pj, k) => set(l.joints[k + 1], pj.centre + plan.legTurns[l.index].joints[k], pj.span));
  for (const o of plan.limbs) set(o.joint, o.program.centre, LIMB_SPAN);
  return { lower, upper };
}

/**
 * A leg's foot point's world x: the middle of its sole on the foot bone.
 * @param {Float64Array} P  the bodies' poses @param {import('../../creature/legs.js').Leg} leg @param {readonly import('../../creature/skeleton.js').BoneModel[]} bones
 */
function footX(P, leg, bones) {
  const b = leg.foot;
  return P[3 * b] + cos(P[3 * b + 2]) * leg.footPoint * bones[b].halfLength;
}

export { KNEE_SPAN };
