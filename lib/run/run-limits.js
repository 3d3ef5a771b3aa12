// Checks of a run's products against one profile of the limits table
// (lib/support/limits.js): the steps of one evaluation, one generation and
// the whole run, and the genes of a generation, which need the controller's
// gene table (and so sit with the run, not with the limits).
import { LIBRARY_LIMITS, whose, shown } from '../support/limits.js';
import { ConfigError, SkelevoError } from '../support/errors.js';
import { hasSeed } from '../terrain/index.js';
import { controllerSpec } from '../controllers/index.js';
import { chromosomeGenes } from './genes.js';
import { bodySpec } from '../creature/body.js';
import { sampleSeeds, terrainFor } from '../creature/ground.js';
import { worldCost } from '../creature/world-cost.js';
import { OPTIMIZERS } from '../optimizers/index.js';
import { optimizerEntry, optimizerSettings } from './optimizer.js';

/** @typedef {import('../support/limits.js').Limits} Limits */

const stepsPerEvaluation = /** @param {{ maxSteps: number, perturbTrain?: number, terrainSamples?: number }} config */ (config) => config.maxSteps * Math.max(1, config.perturbTrain ?? 0) * (config.terrainSamples ?? 1);

/**
 * The ground of every terrain seed an evaluation samples, against what a
 * world may cost the physics (lib/creature/world-cost.js): the skeleton's
 * validation held its own seed to the limits, and another seed's features
 * are drawn anew.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('./config.js').RunConfig} config
 * @param {Limits} limits
 * @param {(message: string, path?: string) => never} fail
 */
function checkSampledGround(model, config, limits, fail) {
  const { kind, seed: own } = model.world.terrain;
  // flat ground and a polyline have one ground, which the skeleton's own checks held, and no seeds to sample
  if (!hasSeed(kind)) {
    try {
      sampleSeeds(model, config.terrainSamples ?? 1);
    } catch (e) {
      if (e instanceof ConfigError) fail(e.message, 'terrainSamples');
      throw e;
    }
    return;
  }
  for (const seed of sampleSeeds(model, config.terrainSamples ?? 1)) {
    if (seed === own) continue;
    let terrain;
    try {
      terrain = /** @type {import('../terrain/index.js').Terrain} */ (terrainFor(model, seed));
    } catch (e) {
      if (e instanceof SkelevoError && !e.file) fail(e.message, 'terrainSamples');
      throw e;
    }
    const cost = worldCost(model, terrain);
    const [what, bound, found] = cost.deepest > limits.groundDensity ? ['segments of ground within 0.1 m of one x', limits.groundDensity, cost.deepest]
      : cost.pairs > limits.worldPairs ? ['pairs of shapes whose boxes overlap in x as the world is built', limits.worldPairs, cost.pairs] : [];
    if (what) fail(`expected at most ${shown(/** @type {number} */ (bound))} ${what} on every terrain sample (${whose(limits)}), found ${shown(/** @type {number} */ (found))} on seed ${seed}: sample fewer seeds, or make the terrain's features larger`, 'terrainSamples');
  }
}

const MiB = 1024 * 1024;
/** Bytes of one number as JSON writes it, at most (-1.2345678901234567e-300, and its comma). */
const NUMBER = 25;
/**
 * Bytes of one individual's evaluation details, at most: its fitness terms,
 * gait metrics, behaviour descriptor and failure, as a checkpoint holds them
 * (the largest seen, with the gait, is about 500).
 */
const DETAILS = 1024;

/**
 * What a run's saved state could grow to: its checkpoint (what the
 * optimizer's state holds, as its registry entry declares it: the GA's
 * population and its elites, CMA-ES's covariance, MAP-Elites' archive) and,
 * for an optimizer that keeps an archive, the run's archive.json (every cell
 * an elite document), each bounded from above, so that a run within the
 * limits never writes a file its resume refuses.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('./config.js').RunConfig} config
 * @param {number} genes  per individual
 * @param {number} largest  the largest population
 * @param {number} evaluations  the run's, at most
 * @returns {{ bytes: number, file: string, why: string, path: string }}
 */
function savedStateBytes(model, config, genes, largest, evaluations) {
  const individual = genes * NUMBER + DETAILS;
  const entry = optimizerEntry(config);
  const held = entry.stateSize({ settings: optimizerSettings(entry, config), genes, largest, evaluations });
  const checkpoint = { bytes: held.numbers * NUMBER + held.individuals * individual + (held.overhead ?? 0), file: 'checkpoint.json', why: held.why, path: held.path };
  if (!entry.archive) return checkpoint;
  const cells = held.cells ?? 0;
  // archive.json: each cell an elite document, with the skeleton (written with indents: twice its JSON at most)
  const elite = 2 * (JSON.stringify(model.document).length + genes * NUMBER + DETAILS) + 4096;
  return elite * cells > checkpoint.bytes
    ? { bytes: elite * cells, file: 'archive.json', why: `${shown(cells)} cells, each an elite document`, path: held.path }
    : checkpoint;
}

/**
 * The largest generation a run can have, as its optimizer declares it: the
 * GA's and MAP-Elites' population, CMA-ES's first λ grown by every IPOP
 * restart its generations and evaluation budget leave room for.
 * @param {import('./config.js').RunConfig} config
 * @param {number} genes  per individual
 */
export function largestPopulation(config, genes) {
  const entry = optimizerEntry(config);
  return entry.largestPopulation(optimizerSettings(entry, config), genes, config.populationSize, { evaluations: config.evaluations, generations: config.generations });
}

/**
 * Checks the products a run's skeleton and config imply: the steps of one
 * evaluation, of one generation and of the whole run, what one simulation
 * records, and the genes of one generation.
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('./config.js').RunConfig} config
 * @param {object} [where]
 * @param {Limits} [where.limits]
 * @param {string} [where.file]
 * @param {string} [where.prefix]
 * @param {boolean} [where.run]  false: one simulation (an elite's replay), not a run
 */
export function checkRunLimits(model, config, { limits = LIBRARY_LIMITS, file, prefix = '', run = true } = {}) {
  /** @param {string} message @param {string} [path] @returns {never} */
  const fail = (message, path) => { throw new ConfigError(message, { file, path: prefix + path }); };
  const of = `(${whose(limits)})`;
  const trials = Math.max(1, config.perturbTrain ?? 0);
  const samples = config.terrainSamples ?? 1;
  const perEvaluation = stepsPerEvaluation(config);
  if (perEvaluation > limits.stepsPerEvaluation) {
    fail(`expected maxSteps × perturbTrain × terrainSamples at most ${shown(limits.stepsPerEvaluation)} steps an evaluation ${of}, `
      + `found ${config.maxSteps} × ${trials} × ${samples} = ${shown(perEvaluation)}`, trials > 1 ? 'perturbTrain' : samples > 1 ? 'terrainSamples' : 'maxSteps');
  }
  checkSampledGround(model, config, limits, fail);
  const bodies = model.bones.length + 1;
  if (config.maxSteps * bodies > limits.bodySteps) {
    fail(`expected maxSteps × bodies at most ${shown(limits.bodySteps)} ${of}, found ${config.maxSteps} × ${bodies} = ${shown(config.maxSteps * bodies)} `
      + '(a simulation records every body at every step)', 'maxSteps');
  }
  if (!run) return;
  let genes;
  try {
    genes = chromosomeGenes(model, { controller: controllerSpec(config), body: bodySpec(config) }).length;
  } catch (e) {
    // the config against this creature (a cpg's reset bone must be one of its bones): the config's file's error
    if (e instanceof ConfigError && !e.file) fail(e.message, e.path);
    throw e;
  }
  const optimizer = optimizerEntry(config);
  const bound = optimizer.maxGenes && limits[optimizer.maxGenes.limit];
  if (optimizer.maxGenes && genes > /** @type {number} */ (bound)) {
    const others = Object.values(OPTIMIZERS).filter((o) => !o.maxGenes || !(genes > limits[o.maxGenes.limit])).map((o) => o.label);
    fail(`expected at most ${bound} genes per individual with ${optimizer.label} ${of}, found ${genes} (${optimizer.maxGenes.why(genes)}): use ${others.join(' or ')}`, 'optimizer');
  }
  const largest = largestPopulation(config, genes);
  const perGeneration = perEvaluation * largest.size;
  const grown = largest.grown ? ` (${largest.grown})` : '';
  if (!(perGeneration <= limits.stepsPerGeneration)) {
    fail(`expected steps a generation at most ${shown(limits.stepsPerGeneration)} ${of}, found ${shown(perEvaluation)} steps an evaluation × ${shown(largest.size)} individuals${grown} = ${shown(perGeneration)}`, largest.path);
  }
  if (!(largest.size * genes <= limits.populationGenes)) {
    fail(`expected genes a generation at most ${shown(limits.populationGenes)} ${of}, found ${shown(largest.size)} individuals${grown} × ${genes} genes = ${shown(largest.size * genes)}`, largest.path);
  }
  const evaluations = Math.min(config.evaluations ?? Infinity, config.generations * largest.size);
  const saved = savedStateBytes(model, config, genes, largest.size, evaluations);
  if (saved.bytes > limits.checkpointBytes) {
    fail(`expected what a run saves to resume from at most ${shown(limits.checkpointBytes / MiB)} MiB, what resume reads ${of}: this run's ${saved.file} could reach `
      + `${shown(Math.ceil(saved.bytes / MiB))} MiB (${saved.why}): lower the population, or the genes per individual`, saved.path);
  }
  if (!(evaluations * perEvaluation <= limits.stepsPerRun)) {
    fail(`expected steps a run at most ${shown(limits.stepsPerRun)} ${of}, found ${shown(evaluations)} evaluations × ${shown(perEvaluation)} steps = ${shown(evaluations * perEvaluation)}`,
      config.evaluations !== undefined && config.evaluations <= config.generations * largest.size ? 'evaluations' : 'generations');
  }
}
