// The report's controller as a registered kind: seven genes per joint (the
// gene table of lib/controllers/open-loop/genes.js), each joint its own timer, blind to the body.
// Its state machine is lib/controllers/open-loop/controller.js, unchanged; this module only
// registers it, so that open-loop runs stay bit-identical to the report's.
import { GENES_PER_JOINT, GENE, genesFor } from './genes.js';
import { createController } from './controller.js';
import { validateChromosome } from './chromosome.js';

export const OPEN_LOOP_DEFAULTS = Object.freeze({});

/** @type {import('../index.js').ControllerKind<null, typeof OPEN_LOOP_DEFAULTS>} */
export const openLoop = Object.freeze({
  name: 'open-loop',
  label: "the report's open loop",
  // the report's config had no settings for it, and its files keep none
  settingsKey: null,
  description: "the reference report's: per joint limits, a speed, and active/rest/stuck timers; no senses",
  defaults: OPEN_LOOP_DEFAULTS,
  rules: {},
  // What its genes say about a chromosome, for MAP-Elites (it reads this kind's genes, so only its runs may name it).
  measures: Object.freeze({
    drive: Object.freeze({
      description: "mean over joints of activeTime / (activeTime + restTime): the share of the time the motors drive (a controller measure, not a behaviour)",
      range: /** @type {[number, number]} */ ([0, 1]),
      /** @param {ArrayLike<number>} c */
      measure: (c) => {
        let sum = 0;
        const joints = c.length / GENES_PER_JOINT;
        for (let j = 0; j < joints; j++) {
          const active = c[j * GENES_PER_JOINT + GENE.activeTime];
          const rest = c[j * GENES_PER_JOINT + GENE.restTime];
          sum += active + rest > 0 ? active / (active + rest) : 0.5;
        }
        return sum / joints;
      },
    }),
  }),
  genes: (model) => genesFor(model.joints.length),
  // the report's messages for a chromosome that does not fit
  validate: (chromosome, model, where) => validateChromosome(chromosome, model.joints.length, where),
  // Behind the one controller shape: each joint's update, in joint order, as
  // the report called it (update reads only its own joint, so writing every
  // motor after computing them all sets the same speeds).
  create: (model, settings, chromosome) => {
    const machine = createController(chromosome);
    const { jointCount } = machine;
    return {
      jointCount, lower: machine.lower, upper: machine.upper, needs: BLIND,
      drive(senses, out) { for (let j = 0; j < jointCount; j++) out[j] = machine.update(j, senses.angles[j], senses.speeds[j]); },
    };
  },
});

/** The report's controller senses nothing but its own joints. */
const BLIND = Object.freeze({});
