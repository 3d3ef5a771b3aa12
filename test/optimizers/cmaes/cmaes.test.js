// CMA-ES on functions whose optimum is known, against evaluation counts that
// the reference implementations document, before any creature:
// - pycma, cma.fmin's docstring: the 10-D Rosenbrock function from x0 = 0.1,
//   σ0 = 0.3, to f < 1e-12 in fewer than 8,000 evaluations (its doctest
//   asserts `res[2] < 8000`); pycma's CMAAdaptSigmaTPA docstring: to 1e-8
//   "typically < 5500".
// - pycma, purecma.fmin's docstring: the 3-D ellipsoid (condition 1e6) from
//   x0 = 0.5, σ0 = 0.3, to 5e-14 in 1,421 evaluations.
// - pycma, test.py: CMA-ES is rotation invariant, the rotated ellipsoid takes
//   less than twice the evaluations of the unrotated one.
// - pycma, test.py: a 4-D ellipsoid with three integer variables from x0 = 5,
//   σ0 = 10 reaches 1e-9 in fewer than 1,800 evaluations.
// - the 10-D sphere from x0 = 1, σ0 = 0.5 to 1e-10: about 1,500 evaluations
//   is the usual figure; we measure 1,540–1,740 on seeds 1–5.
// Each problem is put in the optimizer's box with its optimum well inside,
// where the bound transform is the identity.
import { describe, it, expect } from 'vitest';
import { createCmaes, cmaesParameters, integerStdLowerBound, defaultPopulationSize, CMAES_DEFAULTS } from '../../../lib/optimizers/cmaes/cmaes.js';
import { createBoundTransform } from '../../../lib/optimizers/cmaes/bound-transform.js';
import { createGeneSpace } from '../../../lib/genome/gene-space.js';
import { normalQuantile } from '../../../lib/optimizers/normal.js';
import { createRandom } from '../../../lib/support/random.js';
import { symmetricEigen } from '../../../lib/node/engines/eigen.js';
import { genesFor } from '../../../lib/controllers/open-loop/genes.js';

const real = (min, max) => ({ name: 'x', min, max, kind: 'real', unit: '', description: '' });
const int = (min, max) => ({ name: 'k', min, max, kind: 'integer', unit: '', description: '' });

const sphere = (x) => x.reduce((a, v) => a + v * v, 0);
const rosenbrock = (x) => { let s = 0; for (let i = 0; i < x.length - 1; i++) s += 100 * (x[i] ** 2 - x[i + 1]) ** 2 + (x[i] - 1) ** 2; return s; };
const ellipsoid = (x) => x.reduce((a, v, i) => a + 1e6 ** (i / (x.length - 1)) * v * v, 0);

/** A random orthogonal matrix (Gram–Schmidt on normal deviates). */
function rotation(n, seed) {
  const r = createRandom(seed);
  const normal = () => Math.sqrt(-2 * Math.log(1 - r.next())) * Math.cos(2 * Math.PI * r.next());
  const m = Array.from({ length: n }, () => Array.from({ length: n }, normal));
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < i; j++) {
      const d = m[i].reduce((a, v, k) => a + v * m[j][k], 0);
      for (let k = 0; k < n; k++) m[i][k] -= d * m[j][k];
    }
    const len = Math.hypot(...m[i]);
    for (let k = 0; k < n; k++) m[i][k] /= len;
  }
  return m;
}

/**
 * Minimises f over genes with CMA-ES until f ≤ target; returns the
 * evaluations used (or Infinity past the budget).
 */
function evaluationsTo(f, { genes, x0, sigma0, target, seed, budget = 20_000, settings = {} }) {
  const box = (v, g) => ((v - g.min) / (g.max - g.min)) * 10;
  // σ0 in the problem's units, into box units (every gene here has one width)
  const scale = 10 / (genes[0].max - genes[0].min);
  const es = createCmaes({ genes, eigen: symmetricEigen, seed, mean0: genes.map((g) => box(x0, g)), settings: { sigma0: sigma0 * scale, ...settings } });
  let evaluations = 0;
  while (evaluations < budget) {
    const xs = es.ask();
    const fs = xs.map(f);
    evaluations += xs.length;
    if (Math.min(...fs) <= target) return { evaluations, es };
    es.tell(fs.map((v) => -v));
  }
  return { evaluations: Infinity, es };
}

const SEEDS = [1, 2, 3, 4, 5];
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

describe('CMA-ES on functions with a known optimum', () => {
  it('10-D sphere from x0 = 1, σ0 = 0.5: to 1e-10 in under 2,000 evaluations on every seed', () => {
    const genes = Array.from({ length: 10 }, () => real(-5, 5));
    const used = SEEDS.map((seed) => evaluationsTo(sphere, { genes, x0: 1, sigma0: 0.5, target: 1e-10, seed }).evaluations);
    for (const e of used) expect(e).toBeLessThan(2000);
  });

  it("10-D Rosenbrock from x0 = 0.1, σ0 = 0.3: to 1e-12 in under pycma's 8,000 evaluations, median under 6,000", () => {
    const genes = Array.from({ length: 10 }, () => real(-5, 5));
    const used = SEEDS.map((seed) => evaluationsTo(rosenbrock, { genes, x0: 0.1, sigma0: 0.3, target: 1e-12, seed }).evaluations);
    for (const e of used) expect(e).toBeLessThan(8000);
    expect(median(used)).toBeLessThan(6000);
  });

  it("3-D ellipsoid from x0 = 0.5, σ0 = 0.3: to 1e-13 in about purecma's 1,421 evaluations", () => {
    const genes = Array.from({ length: 3 }, () => real(-5, 5));
    const used = SEEDS.map((seed) => evaluationsTo(ellipsoid, { genes, x0: 0.5, sigma0: 0.3, target: 1e-13, seed }).evaluations);
    expect(median(used)).toBeLessThan(1800);
    for (const e of used) expect(e).toBeLessThan(2500);
  });

  it('10-D rotated ellipsoid: to 1e-10 in under 6,000 evaluations, and within twice the unrotated ones (rotation invariance)', () => {
    const genes = Array.from({ length: 10 }, () => real(-5, 5));
    const R = rotation(10, 7);
    const rotated = (x) => ellipsoid(R.map((row) => row.reduce((a, r, k) => a + r * x[k], 0)));
    const plain = SEEDS.map((seed) => evaluationsTo(ellipsoid, { genes, x0: 1, sigma0: 1, target: 1e-10, seed }).evaluations);
    const turned = SEEDS.map((seed) => evaluationsTo(rotated, { genes, x0: 1, sigma0: 1, target: 1e-10, seed }).evaluations);
    for (const e of turned) expect(e).toBeLessThan(6000);
    expect(median(turned)).toBeLessThan(2 * median(plain));
  });

  it("4-D ellipsoid with three integer variables from x0 = 5, σ0 = 10: the exact optimum in under pycma's 1,800 evaluations", () => {
    const genes = [int(-10, 10), int(-10, 10), real(-10, 10), int(-10, 10)];
    // σ0 = 10 integer steps, a third of the box at most (pycma caps it too)
    const used = SEEDS.map((seed) => evaluationsTo(ellipsoid, { genes, x0: 5, sigma0: 10 * (20 / 21), target: 1e-9, seed }).evaluations);
    for (const e of used) expect(e).toBeLessThan(1800);
  });
});

describe('CMA-ES settings', () => {
  it('defaults to λ = 4 + ⌊3 ln n⌋: 13 for the mudfish (21 genes), 15 for the snake (42), 17 for the human (77)', () => {
    expect([21, 42, 77].map(defaultPopulationSize)).toEqual([13, 15, 17]);
    const es = createCmaes({ genes: genesFor(3), eigen: symmetricEigen });
    expect(es.populationSize).toBe(13);
    expect(es.ask()).toHaveLength(13);
  });

  it("computes the tutorial's parameters: positive weights sum to 1, negative ones to −α, μeff as pycma prints it", () => {
    const p = cmaesParameters(20, 12);
    expect(p.mu).toBe(6);
    expect(p.weights.slice(0, 6).reduce((a, b) => a + b, 0)).toBeCloseTo(1, 12);
    // pycma: "(6_w,12)-aCMA-ES (mu_w=3.7,w_1=40%) in dimension 20", c1 0.00437, cmu 0.00922 (options_parameters.py)
    expect(p.mueff).toBeCloseTo(3.7, 1);
    expect(p.weights[0]).toBeCloseTo(0.4024, 4);
    expect(p.weights[1]).toBeCloseTo(0.2534, 4);
    expect(p.c1).toBeCloseTo(0.00437, 4);
    expect(p.cmu).toBeCloseTo(0.00922, 4);
    expect(p.weights.slice(6).every((w) => w < 0)).toBe(true);
    expect(cmaesParameters(20, 12, false).weights.slice(6).every((w) => w === 0)).toBe(true);
  });

  it("floors an integer coordinate's std as pycma does: min(0.2, μeff/n, 0.5/|Φ⁻¹(p/2)|) integer steps", () => {
    expect(normalQuantile(0.5)).toBeCloseTo(0, 9);
    expect(normalQuantile(0.975)).toBeCloseTo(1.959964, 5);
    expect(normalQuantile(0.001)).toBeCloseTo(-3.090232, 5);
    const p = cmaesParameters(21, 13);
    expect(integerStdLowerBound(21, p.mueff, 12, false)).toBeCloseTo(Math.min(0.2, p.mueff / 21), 12);
    expect(integerStdLowerBound(1000, 200, 1000, false)).toBeCloseTo(0.5 / -normalQuantile(1 / 2002), 12);
    expect(integerStdLowerBound(1000, 200, 1000, true)).toBeCloseTo(0.5 / -normalQuantile(2 / 2002), 12);
  });

  it('keeps every integer coordinate at or above its floor while it converges', () => {
    const genes = genesFor(3);
    const space = createGeneSpace(genes);
    const es = createCmaes({ genes, eigen: symmetricEigen, seed: 4, settings: { stallGenerations: 10_000 } });
    const target = genes.map((g) => (g.min + g.max) / 2);
    for (let g = 0; g < 300; g++) {
      const cs = es.ask();
      es.tell(cs.map((c) => -c.reduce((a, v, i) => a + ((v - target[i]) / (genes[i].max - genes[i].min)) ** 2, 0)));
    }
    const s = es.getState();
    const mueff = cmaesParameters(21, s.lambda).mueff;
    space.integer.forEach((isInt, i) => {
      const std = s.sigma * Math.sqrt(s.C[i][i]);
      if (isInt) expect(std).toBeGreaterThanOrEqual(space.step[i] * integerStdLowerBound(21, mueff, space.integerCount, space.boolean[i]) * (1 - 1e-9));
    });
    // the real coordinates did converge
    expect(Math.min(...space.integer.map((isInt, i) => (isInt ? Infinity : s.sigma * Math.sqrt(s.C[i][i]))))).toBeLessThan(0.05);
  });

  it('restarts with a doubled population when the fitness is flat (IPOP), and keeps the best of all runs', () => {
    const es = createCmaes({ genes: genesFor(3), eigen: symmetricEigen, seed: 1 });
    const sizes = [];
    let restartedOn = null;
    // pycma's tolflatfitness with integer variables: 3 + 30 n_int / n = 20 generations here
    for (let g = 0; g < 100 && sizes.length < 3; g++) {
      const cs = es.ask();
      const r = es.tell(cs.map((_, k) => (g === 0 && k === 3 ? 1 : 0)));
      if (r.report.restartedOn) { restartedOn = r.report.restartedOn; sizes.push(es.populationSize); }
    }
    expect(restartedOn).toBe('tolFlatFitness');
    expect(sizes).toEqual([26, 52, 104]);
    expect(es.elites[0].score).toBe(1);
    expect(es.elites[0].generation).toBe(0);
  });

  it("starts a gene that has an initial value (a body's drawn size) there, on every restart, and the others where they started without one", () => {
    const genes = [real(0, 4), { ...real(1, 3), initial: 1.5 }, real(-1, 1), int(0, 9)];
    const plain = createCmaes({ genes: genes.map(({ initial, ...g }) => g), eigen: symmetricEigen, seed: 4 });
    const primed = createCmaes({ genes, eigen: symmetricEigen, seed: 4 });
    const before = plain.getState().mean, mean = primed.getState().mean;
    expect(mean[1]).toBe(2.5); // 1.5 in [1, 3] is a quarter of the box's 10
    expect([mean[0], mean[2], mean[3]]).toEqual([before[0], before[2], before[3]]);
    // a flat fitness restarts (IPOP): each restart's mean is drawn anew, but not the primed gene's
    const restarts = [];
    for (let g = 0; g < 200 && restarts.length < 2; g++) {
      const r = primed.tell(primed.ask().map(() => 0));
      if (r.report.restartedOn) restarts.push(primed.getState().mean);
    }
    expect(restarts).toHaveLength(2);
    for (const m of restarts) expect(m[1]).toBe(2.5);
    expect(restarts[0][0]).not.toBe(restarts[1][0]);
  });

  it("with pycma's elitist option, lets the run's best so far join each ranking, at no evaluation", () => {
    const genes = Array.from({ length: 4 }, () => real(-5, 5));
    const run = (elitist) => {
      const es = createCmaes({ genes, eigen: symmetricEigen, seed: 6, mean0: [5, 5, 5, 5], settings: { sigma0: 1, elitist } });
      const asked = [];
      for (let g = 0; g < 8; g++) {
        const xs = es.ask();
        asked.push(xs.length);
        // a fitness that only the first generation's best ever reaches
        es.tell(xs.map((x, k) => (g === 0 && k === 0 ? 10 : -sphere(x.map((v) => v - 3)))));
      }
      return { es, asked };
    };
    const plain = run(false);
    const elitist = run(true);
    expect(elitist.asked).toEqual(plain.asked); // no extra evaluations
    expect(elitist.es.getState().runBestX).toEqual(plain.es.getState().runBestX);
    expect(elitist.es.getState().mean).not.toEqual(plain.es.getState().mean);
    expect(JSON.stringify(run(true).es.getState())).toBe(JSON.stringify(elitist.es.getState()));
  });

  it('refuses bad settings and a state of another shape, naming the field', () => {
    const genes = genesFor(1);
    expect(() => createCmaes({ genes, eigen: symmetricEigen, settings: { sigma0: 0 } })).toThrow(expect.objectContaining({ path: 'settings.sigma0' }));
    expect(() => createCmaes({ genes, eigen: symmetricEigen, settings: { popsize: 5 } })).toThrow(expect.objectContaining({ path: 'settings.popsize' }));
    expect(() => createCmaes({ genes })).toThrow(expect.objectContaining({ path: 'eigen', message: 'required option is missing' }));
    const es = createCmaes({ genes, eigen: symmetricEigen });
    const state = es.getState();
    expect(() => createCmaes({ genes, eigen: symmetricEigen, state: { ...state, mean: [1, 2] } })).toThrow(expect.objectContaining({ path: 'state.mean', message: 'expected 7 numbers' }));
    expect(() => createCmaes({ genes: genesFor(2), eigen: symmetricEigen, state })).toThrow(expect.objectContaining({ path: 'state.mean' }));
    expect(CMAES_DEFAULTS.sigma0).toBe(3);
  });
});

describe("pycma's bound transform", () => {
  const t = createBoundTransform([0], [10]);
  it('is the identity well inside the box and maps everything into it', () => {
    for (const x of [0.05, 1, 5, 9.5]) expect(t.transform(x, 0)).toBe(x);
    const r = createRandom(1);
    for (let k = 0; k < 1000; k++) {
      const y = t.transform(r.uniform(-100, 100), 0);
      expect(y).toBeGreaterThanOrEqual(0);
      expect(y).toBeLessThanOrEqual(10);
    }
  });

  it('is continuous across the bounds and periodic beyond them, never clipping', () => {
    // margins: max(1, |bound|) / 20, so 0.05 at 0 and 0.5 at 10
    expect(t.transform(-0.05, 0)).toBe(0);
    expect(t.transform(10.5, 0)).toBe(10);
    expect(t.transform(-0.1, 0)).toBeCloseTo(t.transform(0, 0), 12); // mirrored
    expect(Math.abs(t.transform(9.5 + 1e-9, 0) - 9.5)).toBeLessThan(1e-8);
    const period = 2 * (10 + 0.05 + 0.5);
    expect(t.transform(3 + period, 0)).toBeCloseTo(3, 9);
    expect(t.transform(11, 0)).not.toBe(t.transform(12, 0));
  });

  it('inverts inside the box', () => {
    for (const y of [0, 0.01, 0.05, 3, 9.7, 10]) expect(t.transform(t.inverse(y, 0), 0)).toBeCloseTo(y, 12);
  });
});
