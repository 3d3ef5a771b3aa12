// Checking a document costs time linear in its size, at every kind's
// limits: a document at the limit takes at most twice as long per unit of
// size as one an eighth of its size. Measured as that ratio, never as wall
// clock, so that a loaded machine slows both alike. An algorithm quadratic in
// the size would show about 64×, a cubic one (the parent-cycle check this
// replaced: 57 s for 6,000 bones) about 512×; a linear one shows 8× or less,
// since a smaller document spends more of its time on fixed costs.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { validateSkeleton } from '../lib/creature/skeleton.js';
import { parseEliteDocument } from '../lib/run/elite.js';
import { readConfigFile } from '../lib/node/documents/config-file.js';
import { runEvolution, readCheckpoint } from '../lib/node/runs/run.js';
import { prepareRun } from '../lib/node/runs/prepare.js';
import { loadEngine } from '../lib/node/engines/engine-loader.js';
import { randomChromosome } from '../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../lib/support/random.js';
import { SkelevoError } from '../lib/support/errors.js';

const SCALE = 8;
const LINEAR_SLACK = 2;

/**
 * The least of several timings of fn: the least is the one other work
 * disturbed least. The two documents of a ratio are timed in turn, after
 * warming up on both, so that neither gets the other's compiled code alone.
 */
function costs(fns) {
  const best = fns.map(() => Infinity);
  for (let round = 0; round < 13; round++) {
    fns.forEach((fn, i) => {
      const t0 = performance.now();
      fn();
      if (round >= 3) best[i] = Math.min(best[i], performance.now() - t0);
    });
  }
  return best;
}

/** Refused or accepted, the answer must be skelevo's own. */
const answer = (fn) => () => {
  try { fn(); } catch (e) { if (!(e instanceof SkelevoError)) throw e; }
};

const worm = () => ({ name: 'c', head: { radius: 0.1 }, goal: { distance: 5 }, bones: [{ id: 'b0', from: [0, 1], to: [1, 1], width: 0.2 }] });
/** A chain of n bones, each the child of the one before: the parent-cycle check's worst case. */
const chain = (n) => {
  const d = worm();
  for (let i = 1; i < n; i++) d.bones.push({ id: `b${i}`, parent: `b${i - 1}`, from: [0.5, 1], to: [0.5, 1.5], width: 0.2 });
  return d;
};
const polyline = (n) => ({ ...worm(), bones: chain(2).bones, world: { terrain: { kind: 'polyline', points: Array.from({ length: n }, (_, i) => [-1000 + (i * 2000) / n, (i % 7) * 0.01 - 1]) } } });
const hills = (n) => ({ ...worm(), bones: chain(2).bones, goal: { distance: n }, world: { terrain: { kind: 'hills', start: -n, wavelength: 0.05 } } });

function eliteOf(n) {
  const model = validateSkeleton(chain(n));
  const chromosome = randomChromosome(model.joints.length, createRandom(n));
  return { version: 2, skeleton: model.document, chromosome, fitness: { total: 0, distance: 0, backtrack: 0, headContact: 0, time: 0 }, config: {} };
}

/** `ratio` of the cost of doc(size) to doc(size / SCALE), checked with fn. */
function ratio(make, size, check) {
  const big = make(size);
  const small = make(size / SCALE);
  const [b, s] = costs([answer(() => check(big)), answer(() => check(small))]);
  return b / s;
}

describe('validation cost is linear in the document, at the limits', () => {
  it.each([
    ['skeleton: a chain of 1,000 bones', chain, 1000],
    ['skeleton: a polyline of 200,000 points', polyline, 200_000],
    ['skeleton: hills at their points limit', hills, 1000],
  ])('%s', (name, make, size) => {
    expect(ratio(make, size, (d) => validateSkeleton(d))).toBeLessThan(SCALE * LINEAR_SLACK);
  });

  it('elite: of a 1,000-bone chain, with its 6,993 genes', () => {
    expect(ratio(eliteOf, 1000, (d) => parseEliteDocument(d))).toBeLessThan(SCALE * LINEAR_SLACK);
  });

  it('config: 8 MiB of settings with a fault at the end (where the JSON breaks is searched for)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-cost-'));
    const file = (n) => {
      const f = join(dir, `c${n}.json`);
      writeFileSync(f, `{"seed": 1,${' '.repeat(n)}}`);
      return f;
    };
    expect(ratio(file, 8 * 1024 * 1024, (f) => readConfigFile(f))).toBeLessThan(SCALE * LINEAR_SLACK);
  });

  describe('checkpoint', () => {
    let engine;
    beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });
    it('of a 1,000-bone chain, its population and run-best individuals', async () => {
      const dirs = {};
      for (const n of [1000, 1000 / SCALE]) {
        dirs[n] = join(mkdtempSync(join(tmpdir(), 'skelevo-cost-cp-')), 'run');
        await runEvolution({ run: await prepareRun({ model: validateSkeleton(chain(n)), engine, outDir: dirs[n], config: { generations: 1, populationSize: 8, maxSteps: 1 } }), workers: 1 });
      }
      expect(ratio((n) => dirs[n], 1000, (dir) => readCheckpoint(dir))).toBeLessThan(SCALE * LINEAR_SLACK);
    });
  });
});
