// The report's controller as a registered kind: seven genes per joint (the
// gene table of lib/controllers/open-loop/genes.js), each joint its own timer, blind to the body.
// Its state machine is lib/controllers/open-loop/controller.js, unchanged; this module only
// registers it, so that open-loop runs stay bit-identical to the report's.
import { GENES, GENES_PER_JOINT } from './genes.js';
import { createController } from './controller.js';

export const OPEN_LOOP_DEFAULTS = Object.freeze({});

/** @type {import('../index.js').ControllerKind} */
export const openLoop = Object.freeze({
  name: 'open-loop',
  description: "the reference report's: per joint limits, a speed, and active/rest/stuck timers; no senses",
  defaults: OPEN_LOOP_DEFAULTS,
  rules: {},
  genes: (model) => Array.from({ length: model.joints.length * GENES_PER_JOINT }, (_, i) => GENES[i % GENES_PER_JOINT]),
  // The simulation's hot loop calls update() per joint, as it always has.
  create: (model, settings, chromosome) => createController(chromosome),
});
