// CMA-ES (Hansen's covariance matrix adaptation evolution strategy) with IPOP
// restarts, as an ask/tell strategy over an explicit random source.
//
// The settings and update equations are those of Hansen's tutorial ("The CMA
// Evolution Strategy: A Tutorial", arXiv:1604.00772, eqs. 38–58, with active
// CMA's negative weights), which pycma (cma/evolution_strategy.py,
// cma/options_parameters.py) and evosax (cma_es.py) implement. Where this
// module follows pycma rather than the tutorial it says so.
//
// The search runs in the normalised box of gene-space.js ([0, 10] for every
// gene, Hansen's advice). Samples are unbounded; pycma's BoundTransform maps
// them into the box before they become chromosomes, and integer genes take
// the value of the cell their coordinate falls in. Integer coordinates keep a
// floor under their standard deviation (pycma's integer_std_lower_bound), so
// that the search never freezes on one integer value without having looked at
// its neighbours.
//
// The eigendecomposition of the covariance matrix is passed in (`eigen`), so
// that this module stays in the browser-safe core while Node uses ml-matrix's
// (lib/node/engines/eigen.js).
import { createRandom } from '../../support/random.js';
import { checkOptions, integerIn, numberIn, boolean, withSpec, plainObject, seedRule } from '../../support/options.js';
import { ConfigError } from '../../support/errors.js';
import { createGeneSpace, BOX } from '../../genome/gene-space.js';
import { createBoundTransform } from './bound-transform.js';
import { fillNormal, normalQuantile } from '../normal.js';
import { createAskGuard } from '../ask-tell.js';
import { runLimits, recordProgress, stopReason, nextLambda } from './restarts.js';
import { exp, log, pow } from '../../math/index.js';

/**
 * @typedef {object} CmaesSettings  the run's `cmaes` settings (config.cmaes)
 * @property {number} [populationSize]  λ of the first run (default 4 + ⌊3 ln n⌋)
 * @property {number} sigma0            initial step size in box units (the box is [0, 10] per gene)
 * @property {number} restarts          IPOP restarts that grow the population; later ones keep its size
 * @property {number} populationGrowth  factor on λ at each IPOP restart (pycma's incpopsize)
 * @property {number} [stallGenerations]  restart when a run's best has not improved for this many
 *   generations (default 10 + ⌈30 n / λ⌉)
 * @property {number} tolFun           restart when the last generations' best and the current spread are within this
 * @property {number} tolFunHist       restart when the last generations' best are within this
 * @property {number} tolX             restart when every coordinate's std (and σ·pc) is below this
 * @property {number} tolConditionCov  restart when the covariance's condition number exceeds this
 * @property {number} [tolFlatFitness] restart after this many generations whose best equals their ⌈λ/4⌉-th best
 *   (default pycma's with integer variables: 3 + 30 n_int / n)
 * @property {boolean} active           active CMA (negative weights for the worst half)
 * @property {boolean} elitist          pycma's CMA_elitist: the run's best so far joins every ranking
 */

/** @type {Readonly<CmaesSettings>} */
export const CMAES_DEFAULTS = Object.freeze({
  // Hansen: "an initial σ of about 2–3" in a [0, 10] box; 3 keeps a sample's
  // std within pycma's cap of a third of the box (maxstd_boundrange).
  sigma0: 3,
  // pycma's restart count when restarts are on (default_restart_number_if_not_zero).
  restarts: 9,
  populationGrowth: 2,
  tolFun: 1e-11,
  tolFunHist: 1e-12,
  tolX: 1e-11,
  tolConditionCov: 1e14,
  active: true,
  elitist: false,
});

/** The largest population (λ) of a run or of a saved state. */
const MAX_POPULATION = 100_000;

/** Rules for the settings (shared with the run configuration). */
export const CMAES_RULES = Object.freeze({
  populationSize: withSpec(integerIn(2, MAX_POPULATION), { description: 'λ of the first run (default 4 + ⌊3 ln n⌋, n the genes)' }),
  sigma0: withSpec(numberIn(0, BOX, { openMin: true }), { description: 'initial step size, in units of a [0, 10] box' }),
  restarts: withSpec(integerIn(0, 1000), { description: 'IPOP restarts, each growing the population' }),
  populationGrowth: withSpec(numberIn(1, 100), { description: 'factor on λ per restart' }),
  stallGenerations: withSpec(integerIn(1), { description: "generations without a better best before a restart (default 10 + ⌈30 n / λ⌉)" }),
  tolFun: withSpec(numberIn(0, 1e300), { description: "restart once the last generations' best scores and this one's lie within it" }),
  tolFunHist: withSpec(numberIn(0, 1e300), { description: "restart once the last generations' best scores lie within it" }),
  tolX: withSpec(numberIn(0, 1e300), { description: "restart once every coordinate's step is below it" }),
  tolConditionCov: withSpec(numberIn(1, Number.MAX_VALUE), { description: "restart once the covariance's condition number is above it" }),
  tolFlatFitness: withSpec(integerIn(1), { description: 'generations in a row of a flat ranking before a restart (default round(3 + 30 n_int / n))' }),
  active: withSpec(boolean, { description: 'negative weights for the worst half (active CMA)' }),
  elitist: withSpec(boolean, { description: "the run's best so far joins every ranking" }),
});

/**
 * A symmetric eigendecomposition: `values[k]` and its eigenvector, the column
 * `vectors[.][k]` (so `vectors` is the orthogonal matrix B of C = B diag(values) Bᵀ).
 * @typedef {(matrix: number[][]) => { values: ArrayLike<number>, vectors: ArrayLike<ArrayLike<number>> }} SymmetricEigen
 */

/**
 * @typedef {object} CmaesOptions
 * @property {readonly import('../../genome/gene.js').Gene[]} genes  the gene of each chromosome position; required
 * @property {SymmetricEigen} eigen  required
 * @property {Partial<CmaesSettings>} [settings]
 * @property {number[]} [mean0]  the first run's mean, in box units (default: uniform in the box; restarts always draw one)
 * @property {import('../../support/random.js').Random} [random]  default createRandom(seed)
 * @property {number} [seed]
 * @property {CmaesState} [state]  continue from getState(); `random` must then be rebuilt from state.random
 */

/**
 * @typedef {object} CmaesState  plain data, JSON-safe
 * @property {'cmaes'} optimizer
 * @property {number} generation   generations told, over all runs
 * @property {number} evaluations  individuals told, over all runs
 * @property {number} restart      0 for the first run
 * @property {number} lambda       the current run's population size
 * @property {number} runGeneration  generations of the current run
 * @property {number[]} mean
 * @property {number} sigma
 * @property {number[][]} C
 * @property {number[]} pc
 * @property {number[]} ps
 * @property {number[]} history     the current run's best score of each of its last generations, oldest first
 * @property {number | null} runBest  the current run's best score
 * @property {number} runBestGeneration  the run generation it was found in
 * @property {number[] | null} runBestX  its point (genotype)
 * @property {number} flat          consecutive generations with flat fitness
 * @property {import('../ga/genetic-algorithm.js').Individual[]} best  the best individual of all runs (one)
 * @property {number[]} random
 */

/**
 * pycma's integer_std_lower_bound: the smallest std (in units of one integer
 * value) an integer coordinate keeps, the least of 0.2, μeff / n, and the std
 * at which a centred mean still mutates the value with probability about
 * 2 / (2 + n + n_int).
 * @param {number} n
 * @param {number} mueff
 * @param {number} nInt
 * @param {boolean} binary
 */
export function integerStdLowerBound(n, mueff, nInt, binary) {
  const target = 2 / (2 + n + nInt);
  return Math.min(0.2, mueff / n, 0.5 / -normalQuantile(target / (binary ? 1 : 2)));
}

/**
 * The strategy parameters for dimension n and population λ (tutorial eqs. 49–58).
 * @param {number} n
 * @param {number} lambda
 * @param {boolean} active
 */
export function cmaesParameters(n, lambda, active = true) {
  const mu = Math.floor(lambda / 2);
  const raw = Array.from({ length: lambda }, (_, i) => log((lambda + 1) / 2) - log(i + 1));
  const pos = raw.slice(0, mu);
  const neg = raw.slice(mu);
  const sumPos = pos.reduce((a, b) => a + b, 0);
  const mueff = sumPos ** 2 / pos.reduce((a, b) => a + b * b, 0);
  const sumNeg = neg.reduce((a, b) => a + b, 0);
  const mueffNeg = neg.length ? sumNeg ** 2 / neg.reduce((a, b) => a + b * b, 0) : 0;
  const cs = (mueff + 2) / (n + mueff + 5);
  const ds = 1 + 2 * Math.max(0, Math.sqrt((mueff - 1) / (n + 1)) - 1) + cs;
  const cc = (4 + mueff / n) / (n + 4 + (2 * mueff) / n);
  const c1 = 2 / ((n + 1.3) ** 2 + mueff);
  const cmu = Math.min(1 - c1, (2 * (0.25 + mueff + 1 / mueff - 2)) / ((n + 2) ** 2 + mueff));
  const alphaNeg = Math.min(1 + c1 / cmu, 1 + (2 * mueffNeg) / (mueff + 2), (1 - c1 - cmu) / (n * cmu));
  const weights = raw.map((w, i) => (i < mu ? w / sumPos
    // raw weights past μ are ≤ 0; the middle one of an odd λ is exactly 0
    : active && sumNeg < 0 ? (alphaNeg * w) / -sumNeg : 0));
  const chiN = Math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  return { lambda, mu, weights, mueff, cs, ds, cc, c1, cmu, chiN };
}

/** The default population of dimension n: 4 + ⌊3 ln n⌋. @param {number} n */
export const defaultPopulationSize = (n) => 4 + Math.floor(3 * log(n));

/** @type {Record<string, (v: any) => string | null>} each rule reads its option as given */
const OPTION_RULES = {
  ...CMAES_RULES,
  genes: (v) => (Array.isArray(v) && v.length > 0 ? null : 'expected the gene of each chromosome position'),
  eigen: (v) => (typeof v === 'function' ? null : 'expected a symmetric eigensolver function (skelevo passes ml-matrix\'s in Node)'),
  settings: plainObject,
  mean0: (v) => (Array.isArray(v) && v.every(Number.isFinite) ? null : 'expected an array of numbers'),
  random: (v) => (v && typeof v.next === 'function' && typeof v.getState === 'function' ? null : 'expected a random source (createRandom)'),
  seed: seedRule,
  state: (v) => (v && typeof v === 'object' && /** @type {any} */ (v).optimizer === 'cmaes' ? null : 'expected a CMA-ES state from getState()'),
};

/**
 * Resolves CMA-ES settings: defaults merged once, unknown keys refused.
 * @param {unknown} [settings]
 * @param {{ prefix?: string, file?: string }} [where]
 * @returns {CmaesSettings}
 */
export function resolveCmaesSettings(settings, { prefix = '', file } = {}) {
  return /** @type {CmaesSettings} */ (checkOptions(CMAES_RULES, CMAES_DEFAULTS, settings, { prefix, file }));
}

const matrix = /** @param {any} v  as saved @param {number} n */ (v, n) => Array.isArray(v) && v.length === n && v.every((row) => Array.isArray(row) && row.length === n && row.every(Number.isFinite));
const vector = /** @param {unknown} v @param {number} n */ (v, n) => Array.isArray(v) && v.length === n && v.every(Number.isFinite);

/**
 * Whether a finite n × n matrix can be a saved covariance: what the
 * decomposition needs to be handed (a damaged one made ml-matrix's throw).
 * @param {number[][]} C
 * @param {number} n
 */
function covariance(C, n) {
  for (let i = 0; i < n; i++) {
    if (!(C[i][i] > 0 && C[i][i] <= 1e100)) return false;
    for (let j = 0; j < i; j++) {
      // within rounding of symmetric, and of a correlation in [-1, 1]
      const scale = Math.sqrt(C[i][i] * C[j][j]);
      if (Math.abs(C[i][j] - C[j][i]) > 1e-9 * scale || Math.abs(C[i][j]) > scale * (1 + 1e-9)) return false;
    }
  }
  return true;
}

/** Throws a ConfigError naming the first malformed field of a saved state. @param {any} s  as saved @param {number} n */
function checkState(s, n) {
  /** @param {string} path @param {string} what @returns {never} */
  const bad = (path, what) => { throw new ConfigError(`expected ${what}`, { path: `state.${path}` }); };
  for (const k of ['generation', 'evaluations', 'restart', 'runGeneration', 'runBestGeneration', 'flat']) {
    if (!Number.isInteger(s[k]) || s[k] < 0) bad(k, 'an integer >= 0');
  }
  // IPOP restarts grow λ past the first population's bound; the run's limits (lib/support/limits.js) bound it too
  if (!Number.isInteger(s.lambda) || s.lambda < 2 || s.lambda > 100 * MAX_POPULATION) bad('lambda', `an integer in [2, ${100 * MAX_POPULATION}]`);
  for (const k of ['mean', 'pc', 'ps']) if (!vector(s[k], n)) bad(k, `${n} numbers`);
  if (!matrix(s.C, n)) bad('C', `a ${n} × ${n} matrix`);
  if (!covariance(s.C, n)) bad('C', 'a covariance matrix (symmetric, a positive diagonal, each |C[i][j]| at most √(C[i][i] C[j][j]), every entry at most 1e100)');
  if (!(s.sigma > 0 && s.sigma <= 1e100)) bad('sigma', 'a number in (0, 1e100]');
  if (!Array.isArray(s.history) || !s.history.every(Number.isFinite)) bad('history', 'an array of numbers');
  if (s.runBest !== null && !Number.isFinite(s.runBest)) bad('runBest', 'a number or null');
  if (s.runBestX !== null && s.runBestX !== undefined && !vector(s.runBestX, n)) bad('runBestX', `null or ${n} numbers`);
  if (!Array.isArray(s.best)) bad('best', 'an array of individuals');
}

/**
 * Refuses a score CMA-ES cannot rank: its update weighs samples by rank, and a NaN has none.
 * @param {ArrayLike<number>} scores
 */
function finiteScores(scores) {
  for (let k = 0; k < scores.length; k++) {
    if (!Number.isFinite(scores[k])) throw new RangeError(`tell() expected finite scores, got ${scores[k]} at ${k}`);
  }
}

/**
 * @param {CmaesOptions} options
 */
export function createCmaes(options) {
  const o = checkOptions(OPTION_RULES, { settings: {}, seed: 1 }, options, { required: ['genes', 'eigen'] });
  const settings = resolveCmaesSettings(o.settings, { prefix: 'settings.' });
  const space = createGeneSpace(o.genes);
  const n = space.dimension;
  const eigen = /** @type {SymmetricEigen} */ (o.eigen);
  const random = o.random ?? createRandom(o.seed);
  const transform = createBoundTransform(new Array(n).fill(0), new Array(n).fill(BOX));
  const lambda0 = settings.populationSize ?? defaultPopulationSize(n);
  if (o.mean0 && o.mean0.length !== n) throw new ConfigError(`expected ${n} numbers, found ${o.mean0.length}`, { path: 'mean0' });

  /** @type {CmaesState} */
  let s;
  // A gene with a spread of its own starts with that std (a share of its range; pycma's CMA_stds): a
  // controller whose genes start at a known gait searches near it rather than a third of the box away.
  const variance = o.genes.map(/** @param {import('../../genome/gene.js').Gene} g */ (g) => (g.spread === undefined ? 1 : ((g.spread * BOX) / settings.sigma0) ** 2));
  /** @param {number} restart @param {number} lambda @param {number[]} mean */
  const freshRun = (restart, lambda, mean) => ({
    restart, lambda, runGeneration: 0, mean, sigma: settings.sigma0,
    C: Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? variance[i] : 0))),
    pc: new Array(n).fill(0), ps: new Array(n).fill(0), history: [], runBest: null, runBestGeneration: 0, runBestX: null, flat: 0,
  });
  // A gene with an initial value (a body's drawn size) starts there, every
  // run: the drawn body is the user's own prior, and a random body within
  // its range would make the first generations search a different creature
  // each sample. The draw is taken either way, so the other genes' starts
  // do not depend on which genes have one.
  const initial = space.toBox(o.genes.map(/** @param {import('../../genome/gene.js').Gene} g */ (g) => g.initial ?? g.min));
  const uniformMean = () => Array.from({ length: n }, (_, i) => {
    const u = random.uniform(0, BOX);
    return o.genes[i].initial === undefined ? u : initial[i];
  });
  if (o.state) {
    checkState(o.state, n);
    s = structuredClone(o.state);
  } else {
    s = { optimizer: 'cmaes', generation: 0, evaluations: 0, ...freshRun(0, lambda0, o.mean0 ? o.mean0.slice() : uniformMean()), best: [], random: [] };
  }

  // Derived from the state, never saved: recomputed identically on restore.
  /** @type {ReturnType<typeof cmaesParameters>} */
  let p;         // strategy parameters of the current λ
  /** @type {number[][]} */
  let B;         // eigenvectors of C (columns)
  /** @type {number[]} */
  let D;         // square roots of C's eigenvalues
  /** @type {number[]} */
  let minStd;    // per-coordinate std floor (box units)
  /** @type {import('./restarts.js').RunLimits} */
  let limits;    // how long the current run may go on (restarts.js)
  function derive() {
    p = cmaesParameters(n, s.lambda, settings.active);
    minStd = space.step.map((step, i) => (space.integer[i]
      ? step * integerStdLowerBound(n, p.mueff, space.integerCount, space.boolean[i]) : 0));
    limits = runLimits(n, s.lambda, space.integerCount, settings);
    decompose();
  }
  function decompose() {
    const C = s.C;
    for (let i = 0; i < n; i++) for (let j = 0; j < i; j++) C[i][j] = C[j][i] = (C[i][j] + C[j][i]) / 2;
    const e = eigen(C.map((row) => row.slice()));
    let lo = Infinity;
    let hi = 0;
    for (let k = 0; k < n; k++) { lo = Math.min(lo, e.values[k]); hi = Math.max(hi, e.values[k]); }
    // Rounding can leave an eigenvalue of a nearly singular C at or below
    // zero; loading the diagonal keeps the eigenvectors and makes it positive.
    const load = lo > 1e-14 * hi ? 0 : 1e-14 * hi - lo;
    if (load > 0) for (let i = 0; i < n; i++) C[i][i] += load;
    B = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, k) => e.vectors[i][k]));
    D = Array.from({ length: n }, (_, k) => Math.sqrt(e.values[k] + load));
  }
  derive();

  /** C^(-1/2) v = B D⁻¹ Bᵀ v @param {number[]} v */
  const invSqrt = (v) => {
    const t = new Array(n).fill(0);
    for (let k = 0; k < n; k++) { let a = 0; for (let i = 0; i < n; i++) a += B[i][k] * v[i]; t[k] = a / D[k]; }
    const out = new Array(n).fill(0);
    for (let i = 0; i < n; i++) { let a = 0; for (let k = 0; k < n; k++) a += B[i][k] * t[k]; out[i] = a; }
    return out;
  };

  /** @type {ReturnType<typeof createAskGuard<{ xs: number[][], chromosomes: number[][] }>>} genotypes (xs) handed out by ask() and not yet told */
  const pending = createAskGuard();

  function restartRun() {
    const restart = s.restart + 1;
    Object.assign(s, freshRun(restart, nextLambda(s, restart, lambda0, settings), uniformMean()));
    derive();
  }

  /**
   * CMA-ES's update from one generation's samples, ranked: the mean, the
   * evolution paths, the covariance and the step size.
   * @param {number[][]} xs  the samples, in ask order
   * @param {number[]} order  their indices, best first
   * @param {number[]} sorted  their scores, best first (with the elitist run best, changed in place)
   */
  function adapt(xs, order, sorted) {
    const { mu, weights, mueff, cs, ds, cc, c1, cmu, chiN } = p;
    const old = s.mean;
    let ys = order.map((k) => xs[k].map((v, i) => (v - old[i]) / s.sigma));
    const runBest = s.runBest;
    if (settings.elitist && s.runBestX && runBest !== null && runBest > sorted[0]) {
      // pycma's CMA_elitist: the run's best so far joins the ranking (it
      // is known, so it costs no evaluation), its step clipped to the
      // Mahalanobis length of a typical sample as pycma clips injections.
      const y = s.runBestX.map((v, i) => (v - old[i]) / s.sigma);
      const len = Math.hypot(...invSqrt(y));
      const limit = Math.sqrt(n) + (2 * n) / (n + 2);
      ys = [len > limit ? y.map((v) => (v * limit) / len) : y, ...ys.slice(0, -1)];
      sorted.unshift(runBest);
      sorted.pop();
    }
    const yw = new Array(n).fill(0);
    for (let r = 0; r < mu; r++) for (let i = 0; i < n; i++) yw[i] += weights[r] * ys[r][i];
    s.mean = old.map((m, i) => m + s.sigma * yw[i]);
    const cy = invSqrt(yw);
    const fs = Math.sqrt(cs * (2 - cs) * mueff);
    s.ps = s.ps.map((v, i) => (1 - cs) * v + fs * cy[i]);
    const psNorm = Math.hypot(...s.ps);
    const hsig = psNorm / Math.sqrt(1 - pow(1 - cs, 2 * (s.runGeneration + 1))) < (1.4 + 2 / (n + 1)) * chiN ? 1 : 0;
    const fc = hsig * Math.sqrt(cc * (2 - cc) * mueff);
    s.pc = s.pc.map((v, i) => (1 - cc) * v + fc * yw[i]);
    // Negative weights act on y rescaled to the length of a typical sample
    // (w° of eq. 46), so that a far-off bad sample cannot shrink C to nothing.
    const wo = weights.map((w, r) => {
      if (w >= 0) return w;
      const v = invSqrt(ys[r]);
      return (w * n) / Math.max(1e-300, v.reduce((a, b) => a + b * b, 0));
    });
    const wsum = weights.reduce((a, b) => a + b, 0);
    const keep = 1 + c1 * (1 - hsig) * cc * (2 - cc) - c1 - cmu * wsum;
    const C = s.C;
    for (let i = 0; i < n; i++) {
      for (let j = i; j < n; j++) {
        let rank = 0;
        for (let r = 0; r < ys.length; r++) if (wo[r] !== 0) rank += wo[r] * ys[r][i] * ys[r][j];
        const v = keep * C[i][j] + c1 * s.pc[i] * s.pc[j] + cmu * rank;
        C[i][j] = v;
        C[j][i] = v;
      }
    }
    // pycma caps the exponent at 1: one generation at most multiplies σ by e.
    s.sigma *= exp(Math.min(1, (cs / ds) * (psNorm / chiN - 1)));
    limitStds(C);
  }

  /**
   * Per-coordinate std limits, as a diagonal rescaling of C (which keeps it
   * positive definite and its correlations): integer coordinates keep their
   * floor, and no coordinate's std exceeds a third of the box (pycma's
   * maxstd_boundrange), past which sampling is merely uniform.
   * @param {number[][]} C
   */
  function limitStds(C) {
    for (let i = 0; i < n; i++) {
      const std = s.sigma * Math.sqrt(C[i][i]);
      const f = std < minStd[i] ? minStd[i] / std : std > BOX / 3 ? BOX / 3 / std : 1;
      if (f !== 1) {
        for (let j = 0; j < n; j++) { C[i][j] *= f; C[j][i] *= f; }
      }
    }
  }

  return {
    name: 'cmaes',
    /** Generation number of the next ask() (0-based, over all runs). */
    get generation() { return s.generation; },
    /** Individuals told so far. */
    get evaluations() { return s.evaluations; },
    /** The best individual of all runs (one), best first. */
    get elites() { return s.best.slice(); },
    /** The current run's population size λ. */
    get populationSize() { return s.lambda; },

    /** @returns {number[][]} λ chromosomes */
    ask() {
      return pending.asked(() => {
        const z = fillNormal(random, new Float64Array(n * s.lambda));
        const xs = [];
        const chromosomes = [];
        for (let k = 0; k < s.lambda; k++) {
          const x = new Array(n);
          for (let i = 0; i < n; i++) {
            let a = 0;
            for (let j = 0; j < n; j++) a += B[i][j] * D[j] * z[k * n + j];
            x[i] = s.mean[i] + s.sigma * a;
          }
          xs.push(x);
          chromosomes.push(space.toChromosome(x.map((v, i) => transform.transform(v, i))));
        }
        return { xs, chromosomes };
      }).chromosomes.map((c) => c.slice());
    },

    /**
     * Scores (higher is better) of the last ask()'s chromosomes, in order.
     * @param {ArrayLike<number>} scores
     * @param {unknown[]} [details]
     */
    tell(scores, details) {
      const { xs, chromosomes } = pending.told(scores, finiteScores);
      const generation = s.generation;
      /** @type {import('../ga/genetic-algorithm.js').Individual[]} */
      const evaluated = chromosomes.map((chromosome, k) => ({ chromosome, score: scores[k], generation, details: details?.[k] }));
      // Best first; among equals the earlier sample, so ties break the same way every run.
      const order = evaluated.map((_, k) => k).sort((a, b) => scores[b] - scores[a] || a - b);
      const sorted = order.map((k) => scores[k]);
      const top = evaluated[order[0]];
      if (!s.best.length || top.score > s.best[0].score) s.best = [top];
      adapt(xs, order, sorted);
      s.generation += 1;
      s.evaluations += scores.length;
      recordProgress(s, { best: scores[order[0]], bestX: xs[order[0]], sorted }, limits);
      decompose();
      const stopped = stopReason(s, sorted, D, settings, limits);
      /** @type {{ sigma: number, populationSize: number, restarts: number, restartedOn?: string }} */
      const report = { sigma: s.sigma, populationSize: s.lambda, restarts: s.restart };
      if (stopped) {
        report.restartedOn = stopped;
        restartRun();
      }
      return { generation, evaluated, elite: s.best[0], report };
    },

    /** @returns {CmaesState} */
    getState() {
      pending.idle();
      return structuredClone({ ...s, random: random.getState() });
    },
  };
}
