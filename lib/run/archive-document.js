// A MAP-Elites run's archive.json document: every filled cell with a
// complete elite document, which `skelevo replay --cell` and `render` take as
// it is. Made from the optimizer's state, so that the CLI (lib/node/runs/)
// and the static page, which keeps that state in IndexedDB with each
// generation, write the same file from the same run.
import { createGridArchive } from '../optimizers/map-elites/archive.js';
import { createEliteDocument } from './elite.js';
import { failedTerms } from '../fitness/index.js';
import { VERSION } from '../support/version.js';
import { FileFormatError, ConfigError } from '../support/errors.js';
import { brief } from '../support/brief.js';
import { resolveDescriptorSpec } from './descriptors.js';

export const ARCHIVE_FORMAT_VERSION = 1;

/**
 * A cell of archive.json as checkArchiveShape passed it: its place in the grid, its descriptor, and its
 * elite document, of which only the fitness and the outcome are checked (the rest when it is replayed).
 * @typedef {object} ArchiveCell
 * @property {number} index       in the grid, row-major
 * @property {number[]} bin       that index's bin in every dimension
 * @property {number[]} descriptor  one number per measure
 * @property {{ fitness: { total: number, [term: string]: unknown }, goalReached: boolean, [field: string]: unknown }} elite
 */

/**
 * archive.json as checkArchiveShape passed it (archiveDocument writes it).
 * @typedef {object} ArchiveDocument
 * @property {typeof ARCHIVE_FORMAT_VERSION} version
 * @property {'skelevo-archive'} kind
 * @property {unknown} [skelevo]  the version that wrote it, as the file has it (not checked: shown only)
 * @property {import('../optimizers/map-elites/archive.js').DescriptorSpec} descriptor  the file's, resolved (ranges left out
 *   are the measures' own), so that what draws the archive has every dimension's range
 * @property {number} generation
 * @property {number} evaluations
 * @property {number} coverage
 * @property {number} qdScore
 * @property {number} qdScoreOffset
 * @property {ArchiveCell[]} cells
 */

/**
 * The archive.json document of a MAP-Elites state.
 * @param {{ model: import('../creature/skeleton.js').SkeletonModel, config: import('./config.js').RunConfig,
 *   engine: import('../simulation/physics-adapter.js').Engine, state: import('../optimizers/map-elites/map-elites.js').MapElitesState }} run
 */
export function archiveDocument({ model, config, engine, state }) {
  const spec = /** @type {import('../optimizers/map-elites/map-elites.js').MapElitesSettings} */ (config.mapElites).descriptor;
  const archive = createGridArchive(spec, { state: state.archive });
  const offset = failedTerms(config).total;
  return {
    version: ARCHIVE_FORMAT_VERSION,
    kind: 'skelevo-archive',
    skelevo: VERSION,
    descriptor: spec,
    generation: state.generation,
    evaluations: state.evaluations,
    coverage: archive.coverage,
    qdScore: archive.qdScore(offset),
    qdScoreOffset: offset,
    cells: archive.entries().map((c) => {
      const d = /** @type {import('./evaluator.js').EvaluationResult} */ (c.details);
      const elite = { chromosome: c.chromosome, fitness: d.fitness, generation: c.generation, steps: d.steps, goalReached: d.goalReached };
      return { index: c.index, bin: archive.binsOf(c.index), descriptor: c.descriptor, elite: createEliteDocument({ model, elite, config, engine }) };
    }),
  };
}

/**
 * An archive.json's own fields, each checked as whatever reads it uses it:
 * its kind, version and descriptor (a spec MAP-Elites accepts); its numbers;
 * and a list of at most a grid's cells, each once, each with its place in the
 * grid (its index, and its bin in every dimension, that index's), its
 * descriptor, and an elite document with its fitness and outcome (each cell's
 * elite is checked whole when it is replayed).
 * @param {unknown} value
 * @param {string} [file]
 * @returns {ArchiveDocument}
 */
export function checkArchiveShape(value, file) {
  const doc = /** @type {any} */ (value);
  /** @param {string} message @param {string | undefined} path @returns {never} */
  const fail = (message, path) => { throw new FileFormatError(message, { file, path }); };
  if (doc?.kind !== 'skelevo-archive') fail('expected a skelevo archive (kind "skelevo-archive")', 'kind');
  if (doc.version !== ARCHIVE_FORMAT_VERSION) fail(`expected version ${ARCHIVE_FORMAT_VERSION}, found ${brief(doc.version)}`, 'version');
  let spec;
  try {
    spec = resolveDescriptorSpec(doc.descriptor, { file });
  } catch (e) {
    if (e instanceof ConfigError) fail(e.message, e.path);
    throw e;
  }
  for (const k of ['coverage', 'qdScore', 'qdScoreOffset']) if (!Number.isFinite(doc[k])) fail(`expected a number, found ${brief(doc[k])}`, k);
  for (const k of ['generation', 'evaluations']) if (!(Number.isInteger(doc[k]) && doc[k] >= 0)) fail(`expected an integer ≥ 0, found ${brief(doc[k])}`, k);
  if (!Array.isArray(doc.cells)) fail('expected an array of cells', 'cells');
  const grid = spec.bins.reduce((a, b) => a * b, 1);
  if (doc.cells.length > grid) fail(`expected at most the grid's ${grid} cells, found ${doc.cells.length}`, 'cells');
  const seen = new Set();
  doc.cells.forEach(/** @param {any} cell  as the file has it, checked here @param {number} i */ (cell, i) => {
    const at = `cells[${i}]`;
    if (cell === null || typeof cell !== 'object' || Array.isArray(cell)) fail('expected a cell: { index, bin, descriptor, elite }', at);
    if (!Number.isInteger(cell.index) || cell.index < 0 || cell.index >= grid) fail(`expected the cell's index in the grid, an integer in [0, ${grid - 1}], found ${brief(cell.index)}`, `${at}.index`);
    if (seen.has(cell.index)) fail(`expected each cell once, found index ${cell.index} again`, `${at}.index`);
    seen.add(cell.index);
    // row-major, the first dimension slowest (archive.js)
    let rest = cell.index;
    const bins = spec.bins.map((_, k) => spec.bins.slice(k + 1).reduce((a, b) => a * b, 1)).map((size) => { const b = Math.floor(rest / size); rest %= size; return b; });
    if (!Array.isArray(cell.bin) || cell.bin.length !== bins.length || cell.bin.some(/** @param {unknown} b @param {number} k */ (b, k) => b !== bins[k])) fail(`expected the bins of index ${cell.index}, ${brief(bins)}, found ${brief(cell.bin)}`, `${at}.bin`);
    if (!Array.isArray(cell.descriptor) || cell.descriptor.length !== spec.names.length || !cell.descriptor.every(Number.isFinite)) {
      fail(`expected ${spec.names.length} numbers, one per measure, found ${brief(cell.descriptor)}`, `${at}.descriptor`);
    }
    const e = cell.elite;
    if (e === null || typeof e !== 'object' || Array.isArray(e)) fail('expected the cell\'s elite document', `${at}.elite`);
    if (!Number.isFinite(e.fitness?.total)) fail(`expected the elite's fitness terms, with a total, found ${brief(e.fitness)}`, `${at}.elite.fitness`);
    if (typeof e.goalReached !== 'boolean') fail(`expected true or false, found ${brief(e.goalReached)}`, `${at}.elite.goalReached`);
  });
  return /** @type {ArchiveDocument} */ ({ ...doc, descriptor: spec });
}

