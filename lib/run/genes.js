// A run's chromosome: its controller's genes, then (with an evolving body,
// lib/creature/body.js) the body's, behind one gene table, so that every
// optimizer and every controller sees one flat chromosome as before.
import { controllerGenes, validateControllerChromosome } from '../controllers/index.js';
import { validateGenes } from '../genome/chromosome.js';
import { bodyPlan } from '../creature/body.js';
import { bodyFacts } from '../creature/body-facts.js';

/**
 * What a chromosome holds: the controller (absent: the report's open loop)
 * and the body spec (absent or null: the drawn body). Simulation options
 * have exactly these two fields.
 * @typedef {{ controller?: import('../controllers/index.js').ControllerSpec, body?: import('../creature/body.js').BodySpec | null }} ChromosomeSpec
 */

/**
 * The gene of each chromosome position.
 * @param {import('../creature/skeleton.js').SkeletonModel} model  the drawn body
 * @param {ChromosomeSpec} spec
 */
export function chromosomeGenes(model, { controller, body }) {
  const genes = controllerGenes(model, controller, bodyFacts(model));
  return body ? [...genes, ...bodyPlan(model, body).genes] : genes;
}

/**
 * Throws a ChromosomeError naming the first gene that does not fit.
 * @param {unknown} chromosome
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {ChromosomeSpec} spec
 * @param {{ file?: string, path?: string }} [where]
 * @returns {number[]}
 */
export function validateRunChromosome(chromosome, model, spec, where = {}) {
  if (!spec.body) return validateControllerChromosome(chromosome, model, spec.controller, bodyFacts(model), where);
  return validateGenes(chromosome, chromosomeGenes(model, spec), where);
}

/**
 * A chromosome's two parts.
 * @param {ArrayLike<number>} chromosome
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('../creature/body.js').BodySpec | null | undefined} body
 */
export function splitChromosome(chromosome, model, body) {
  const n = body ? bodyPlan(model, body).genes.length : 0;
  const c = Array.from(chromosome);
  return { controller: c.slice(0, c.length - n), body: c.slice(c.length - n) };
}
