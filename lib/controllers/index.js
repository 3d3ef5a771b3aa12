// Every controller kind a run can use. A kind owns its gene table (names,
// ranges, integer or real), its settings (one defaults object and its rules)
// and its state machine; nothing else knows what a gene means. The
// optimizers see only the table, the simulation only the controller it
// makes. Nothing here is engine-specific: controllers read numbers the
// simulation senses through the adapter contract (senses.js). Nor is it
// creature code: what a kind needs of the body beyond the drawn model (its
// size, natural time, gravity, legs) the run hands in as `body`
// (lib/creature/body-facts.js).
import { openLoop } from './open-loop/index.js';
import { cpg } from './cpg.js';
import { neural } from './neural.js';
import { simbicon } from './simbicon/index.js';
import { checkOptions } from '../support/options.js';
import { validateGenes } from '../genome/chromosome.js';
import { ConfigError } from '../support/errors.js';
import { isResolvedConfig } from '../support/resolved.js';

/**
 * @typedef {object} Controller  what every kind's create() makes: the simulation knows no other shape
 * @property {number} jointCount
 * @property {Float64Array} lower  per joint limits, rad
 * @property {Float64Array} upper
 * @property {import('./senses.js').SenseNeeds} needs  what drive() reads
 * @property {(senses: import('./senses.js').Senses, out: Float64Array, limits: Float64Array | null) => void} drive
 *   writes each joint's motor speed (rad/s) for the next step, and with limitsTorque each motor's torque
 *   limit (N·m, >= 0; the motor's own most where it is larger) in `limits`
 * @property {boolean} [limitsTorque]  it sets its motors' torque limits too: with a speed the joint cannot
 *   reach, a limit is the torque the motor applies (a torque-driven joint)
 */


/**
 * A controller kind. A kind states its own key and defaults' type
 * (`ControllerKind<'cpg', typeof CPG_DEFAULTS>`), from which RunConfig's key
 * for its settings is derived (lib/run/config.js); a kind that leaves them
 * out types its key as any string, and RunConfig gains no key from it.
 * @template {string | null} [Key=string | null]
 * @template {Readonly<Record<string, unknown>>} [Defaults=Readonly<Record<string, unknown>>]
 * @typedef {object} ControllerKind
 * @property {string} name
 * @property {string} label  its name in a sentence
 * @property {string} description
 * @property {Key} settingsKey  where a run's config keeps its settings; null: it has none
 * @property {Defaults} defaults  its settings' defaults
 * @property {Record<string, import('../support/options.js').Rule>} rules  and their rules, each with its spec and help
 * @property {(model: import('../creature/skeleton.js').SkeletonModel, settings: any, body: BodyFacts) => readonly import('../genome/gene.js').Gene[]} genes
 *   the gene of each chromosome position, for this creature
 * @property {(model: import('../creature/skeleton.js').SkeletonModel, settings: any, chromosome: ArrayLike<number>, body: BodyFacts) => Controller} create
 * @property {(chromosome: unknown, model: import('../creature/skeleton.js').SkeletonModel, where: { file?: string, path?: string }) => number[]} [validate]
 *   its own check of a chromosome, for messages more telling than the gene table's (the report's, for open-loop)
 * @property {Readonly<Record<string, { description: string, range: [number, number], measure: (chromosome: ArrayLike<number>) => number }>>} [measures]
 *   what its genes say about a chromosome, as MAP-Elites measures (only its own runs may name them)
 */

/** @typedef {import('../creature/body-facts.js').BodyFacts} BodyFacts */

/**
 * @typedef {object} ControllerSpec  what a run's config says about its controller
 * @property {string} kind
 * @property {Record<string, unknown>} settings  every setting, defaults filled in
 */

// Each kind with its own type, kept for RunConfig's keys to be derived from;
// CONTROLLERS is the same object, typed for lookup by any name. A kind's
// description here is its config key's too (lib/run/config.js, KeysOf).
const REGISTERED = Object.freeze({
  'open-loop': openLoop,
  /** the cpg controller, a central pattern generator (controller cpg): in a run's config, its settings */
  cpg,
  /** the neural controller (controller neural): in a run's config, its settings */
  neural,
  /** the simbicon controller (controller simbicon): in a run's config, its settings */
  simbicon,
});

/** @typedef {typeof REGISTERED} ControllerRegistry  every kind under its name, each with its own key and defaults' type */

/** @type {Readonly<Record<string, ControllerKind>>} */
export const CONTROLLERS = REGISTERED;
export const CONTROLLER_NAMES = Object.freeze(Object.keys(CONTROLLERS));

/** Every kind's own MAP-Elites measures, by name, each with the kind that owns it. */
export const CONTROLLER_MEASURES = Object.freeze(Object.fromEntries(Object.values(CONTROLLERS)
  .flatMap((k) => Object.entries(k.measures ?? {}).map(([name, m]) => [name, Object.freeze({ ...m, kind: k.name })]))));
/** The report's controller, and the default. */
export const DEFAULT_CONTROLLER = 'open-loop';

/** The config key holding a kind's settings (its entry's; open-loop has none). @param {string} kind */
export const settingsKeyOf = (kind) => (Object.hasOwn(CONTROLLERS, kind) ? CONTROLLERS[kind].settingsKey : null);

/**
 * A kind's settings over its defaults, checked.
 * @param {string} kind
 * @param {unknown} settings
 * @param {{ file?: string }} [where]
 */
export function resolveControllerSettings(kind, settings, { file } = {}) {
  const k = CONTROLLERS[kind];
  if (!k) throw new ConfigError(`unknown controller (known: ${CONTROLLER_NAMES.join(', ')})`, { path: 'controller', file });
  return checkOptions(k.rules, k.defaults, /** @type {object | undefined} */ (settings), { prefix: `${kind}.`, file });
}

/**
 * The controller a resolved run config uses.
 * @param {{ controller?: string } & Record<string, any>} config
 * @returns {ControllerSpec}
 */
export function controllerSpec(config) {
  const kind = config.controller ?? DEFAULT_CONTROLLER;
  const key = settingsKeyOf(kind);
  // a resolved config's settings were checked when it was resolved
  if (isResolvedConfig(config)) return { kind, settings: key ? config[key] : {} };
  return { kind, settings: key ? resolveControllerSettings(kind, config[key]) : {} };
}

const OPEN_LOOP = Object.freeze({ kind: DEFAULT_CONTROLLER, settings: Object.freeze({}) });

/**
 * @param {ControllerSpec | undefined} spec
 * @returns {ControllerKind}
 */
function kindOf(spec) {
  const k = CONTROLLERS[(spec ?? OPEN_LOOP).kind];
  if (!k) throw new ConfigError(`unknown controller (known: ${CONTROLLER_NAMES.join(', ')})`, { path: 'controller' });
  return k;
}

/**
 * The gene of each chromosome position, for a creature and a controller
 * (default: the report's).
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ControllerSpec | undefined} spec
 * @param {BodyFacts} body  the creature's (bodyFacts(model))
 */
export function controllerGenes(model, spec, body) {
  return kindOf(spec).genes(model, (spec ?? OPEN_LOOP).settings, body);
}

/**
 * The controller for one chromosome (already validated against the genes).
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ControllerSpec | undefined} spec
 * @param {ArrayLike<number>} chromosome
 * @param {BodyFacts} body  the creature's (bodyFacts(model))
 * @returns {Controller}
 */
export function createControllerFor(model, spec, chromosome, body) {
  return kindOf(spec).create(model, (spec ?? OPEN_LOOP).settings, chromosome, body);
}

/**
 * Fills in a run config's controller settings (under the kind's own key, e.g.
 * `config.cpg`), so that the run records every setting it used, and refuses
 * settings of a kind the run does not use (they would be silently ignored).
 * @param {Record<string, any>} config   the merged config, changed in place
 * @param {Record<string, any>} options  as given
 * @param {{ file?: string }} [where]
 */
export function resolveControllerConfig(config, options, { file } = {}) {
  for (const kind of CONTROLLER_NAMES) {
    const key = settingsKeyOf(kind);
    if (!key) continue;
    if (config.controller === kind) config[key] = resolveControllerSettings(kind, options[key], { file });
    else if (options[key] !== undefined) {
      throw new ConfigError(`settings of a controller this run does not use (its controller is "${config.controller}")`, { path: key, file });
    }
  }
  // A controller's own measure reads its genes: only its runs may name it.
  const names = config.mapElites?.descriptor?.names;
  const foreign = Array.isArray(names) ? names.find((n) => Object.hasOwn(CONTROLLER_MEASURES, n) && CONTROLLER_MEASURES[n].kind !== config.controller) : undefined;
  if (foreign) {
    throw new ConfigError(`the "${foreign}" measure reads ${CONTROLLER_MEASURES[foreign].kind} genes, and this run's controller is "${config.controller}": name other measures (e.g. ["time", "progress"])`,
      { path: 'mapElites.descriptor.names', file });
  }
}

/**
 * Throws a ChromosomeError naming the first gene that does not fit the
 * controller's table for this creature (the report's messages for open-loop).
 * @param {unknown} chromosome
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ControllerSpec | undefined} spec
 * @param {BodyFacts} body  the creature's (bodyFacts(model))
 * @param {{ file?: string, path?: string }} [where]
 * @returns {number[]}
 */
export function validateControllerChromosome(chromosome, model, spec, body, where = {}) {
  const k = kindOf(spec);
  if (k.validate) return k.validate(chromosome, model, where);
  return validateGenes(chromosome, k.genes(model, (spec ?? OPEN_LOOP).settings, body), where);
}
