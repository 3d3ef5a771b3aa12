// Emitters propose new individuals for a MAP-Elites archive (pyribs' term).
// They work in the normalised box of gene-space.js and keep no state of their
// own, so the random source is the only thing a checkpoint needs to continue
// them; an adaptive emitter (CMA-ME's) would add its state next to the
// archive's.
/** @typedef {import('./archive.js').GridArchive} GridArchive */
/** @typedef {import('./archive.js').ArchiveEntry} ArchiveEntry */
/** @typedef {import('./archive.js').ArchiveState} ArchiveState */
/** @typedef {import('./archive.js').DescriptorSpec} DescriptorSpec */
import { BOX } from '../../genome/gene-space.js';
import { fillNormal } from '../normal.js';

/**
 * @typedef {object} Emitter
 * @property {string} name
 * @property {(archive: GridArchive, count: number,
 *   random: import('../../support/random.js').Random) => number[][]} ask  `count` genotypes (points of the box)
 */

/**
 * Uniform random genotypes: MAP-Elites' initial population, and what any
 * emitter falls back to while the archive is empty.
 * @param {number} n
 * @param {number} count
 * @param {import('../../support/random.js').Random} random
 */
export function randomGenotypes(n, count, random) {
  return Array.from({ length: count }, () => Array.from({ length: n }, () => random.uniform(0, BOX)));
}

const clip = /** @param {number} v */ (v) => Math.min(BOX, Math.max(0, v));

/**
 * The Iso+LineDD operator of Vassiliades & Mouret (2018, "Discovering the
 * elite hypervolume by leveraging interspecies correlation"; pyribs'
 * IsoLineEmitter): from two elites x and y drawn uniformly from the archive,
 *   child = x + σ_iso · N(0, I) + σ_line · N(0, 1) · (y − x),
 * clipped to the box. The isotropic part explores around x; the line part
 * moves along the direction in which elites differ, which in a full archive
 * points along the ridge of good solutions. With lineSigma 0 it is the
 * Gaussian mutation of the original MAP-Elites. Sigmas are fractions of each
 * gene's range.
 * @param {{ dimension: number, isoSigma: number, lineSigma: number }} options
 * @returns {Emitter}
 */
export function createIsoLineEmitter({ dimension: n, isoSigma, lineSigma }) {
  return {
    name: 'iso-line',
    ask(archive, count, random) {
      if (archive.size === 0) return randomGenotypes(n, count, random);
      const z = new Float64Array(n);
      const line = new Float64Array(1);
      const out = [];
      for (let k = 0; k < count; k++) {
        const [x, y] = archive.sample(2, random);
        fillNormal(random, z);
        fillNormal(random, line);
        out.push(x.genotype.map((v, i) => clip(v + isoSigma * BOX * z[i] + lineSigma * line[0] * (y.genotype[i] - v))));
      }
      return out;
    },
  };
}
