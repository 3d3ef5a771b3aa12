// Property-based and fuzz tests (fast-check): random valid creatures never
// crash the simulation; random invalid documents are always rejected with
// a validation error, never a crash; and a share of `npm run fuzz`'s
// documents of every kind (test/support/fuzz-documents.js) each get one line.
import { describe, it, expect, beforeAll } from 'vitest';
import fc from 'fast-check';
import { validateSkeleton } from '../lib/creature/skeleton.js';
import { simulate } from '../lib/simulation/simulate.js';
import { randomChromosome } from '../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../lib/support/random.js';
import { parseEliteDocument, createEliteDocument } from '../lib/run/elite.js';
import { resolveConfig } from '../lib/run/config.js';
import { SkeletonError, SkelevoError } from '../lib/support/errors.js';
import { createEngine } from '../adapters/box2d-wasm.js';
import { KINDS, baseDocuments, answerContext, fuzzKind } from './support/fuzz-documents.js';
import { bodyPlan, MIN_BONE_SHARE, MAX_BODY_RANGE } from '../lib/creature/body.js';
import { boneCorners } from '../lib/creature/skeleton.js';
import { creatureSize } from '../lib/creature/scale.js';
import { randomGenes } from '../lib/genome/chromosome.js';
import { resolveConfig, simulationOptions } from '../lib/run/config.js';
import { chromosomeGenes } from '../lib/run/genes.js';

export const FUZZ_RUNS = { creatures: 150, bodies: 120, invalidSkeletons: 600, invalidElites: 300, perKind: 400 };

/** A random valid skeleton: a torso, children jointed at random points on random parents, lifted clear of the ground. */
const skeletonArb = fc.record({
  torso: fc.record({ length: fc.double({ min: 0.3, max: 2, noNaN: true }), angle: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), width: fc.double({ min: 0.05, max: 0.4, noNaN: true }) }),
  children: fc.array(fc.record({
    parent: fc.nat(), t: fc.double({ min: -1, max: 1, noNaN: true }), angle: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
    length: fc.double({ min: 0.1, max: 1.2, noNaN: true }), width: fc.double({ min: 0.03, max: 0.3, noNaN: true }),
  }), { minLength: 1, maxLength: 6 }),
  head: fc.double({ min: 0.05, max: 0.4, noNaN: true }),
  lift: fc.double({ min: 0.01, max: 1, noNaN: true }),
  goal: fc.double({ min: 0.5, max: 20, noNaN: true }),
  friction: fc.double({ min: 0, max: 3, noNaN: true }),
}).map(({ torso, children, head, lift, goal, friction }) => {
  const bones = [{ id: 'b0', from: [0, 0], to: [torso.length * Math.cos(torso.angle), torso.length * Math.sin(torso.angle)], width: torso.width }];
  children.forEach((c, i) => {
    const p = bones[c.parent % bones.length];
    const k = (c.t + 1) / 2 * 0.999 + 0.0005; // strictly inside the parent's length
    const from = [p.from[0] + (p.to[0] - p.from[0]) * k, p.from[1] + (p.to[1] - p.from[1]) * k];
    bones.push({ id: `b${i + 1}`, parent: p.id, from, to: [from[0] + c.length * Math.cos(c.angle), from[1] + c.length * Math.sin(c.angle)], width: c.width, friction });
  });
  // lift everything so the lowest corner and the head's bottom are `lift` above the ground
  let lowest = bones[0].to[1] - head;
  for (const b of bones) {
    const a = Math.atan2(b.to[1] - b.from[1], b.to[0] - b.from[0]);
    const cy = (b.from[1] + b.to[1]) / 2;
    const half = Math.hypot(b.to[0] - b.from[0], b.to[1] - b.from[1]) / 2;
    lowest = Math.min(lowest, cy - Math.abs(Math.sin(a)) * half - Math.abs(Math.cos(a)) * b.width / 2);
  }
  const dy = lift - lowest;
  for (const b of bones) { b.from = [b.from[0], b.from[1] + dy]; b.to = [b.to[0], b.to[1] + dy]; }
  return { version: 1, name: 'fuzz', head: { radius: head }, bones, goal: { distance: goal }, world: { groundFriction: friction } };
});

const valid = () => ({
  name: 'w', head: { radius: 0.1 }, goal: { distance: 5 },
  bones: [{ id: 't', from: [0, 1], to: [1, 1], width: 0.2 }, { id: 'a', parent: 't', from: [0.5, 1], to: [0.5, 0.5], width: 0.1 }],
});

const junk = fc.oneof(fc.constant(null), fc.constant(undefined), fc.string(), fc.integer(), fc.double(), fc.boolean(),
  fc.constant([]), fc.constant({}), fc.array(fc.integer(), { maxLength: 3 }), fc.constant(-1), fc.constant(0), fc.constant(1e308));

/** Ways to break a valid skeleton document. */
const breakArb = fc.oneof(
  fc.record({ kind: fc.constant('set'), path: fc.constantFrom('name', 'head', 'head.radius', 'bones', 'goal', 'goal.distance', 'bones.0', 'bones.1', 'bones.1.from', 'bones.1.to', 'bones.1.width', 'bones.1.parent', 'bones.0.id', 'bones.1.from.0', 'world', 'world.gravity', 'version', 'bones.1.density', 'head.friction'), value: junk }),
  fc.record({ kind: fc.constant('delete'), path: fc.constantFrom('name', 'head', 'head.radius', 'bones', 'goal', 'goal.distance', 'bones.1.parent', 'bones.1.width', 'bones.0.from', 'bones.1.id') }),
  fc.record({ kind: fc.constant('semantic'), which: fc.constantFrom('unknown-parent', 'off-parent', 'zero-length', 'duplicate-id', 'below-ground', 'head-on-ground', 'cycle', 'unknown-field', 'torso-parent', 'one-bone') }),
  fc.record({ kind: fc.constant('root'), value: fc.anything() }),
);

function applyBreak(b) {
  if (b.kind === 'root') return b.value;
  const d = valid();
  if (b.kind === 'semantic') {
    const [t, a] = d.bones;
    switch (b.which) {
      case 'unknown-parent': a.parent = 'shin'; break;
      case 'off-parent': a.from = [0.5, 1.5]; break;
      case 'zero-length': a.to = [...a.from]; break;
      case 'duplicate-id': a.id = 't'; break;
      case 'below-ground': a.to = [0.5, -0.5]; break;
      case 'head-on-ground': d.head.radius = 1.2; break;
      case 'cycle': d.bones.push({ id: 'x', parent: 'y', from: [0.5, 0.6], to: [0.7, 0.6], width: 0.05 }, { id: 'y', parent: 'x', from: [0.6, 0.6], to: [0.6, 0.3], width: 0.05 }); break;
      case 'unknown-field': t.colour = 'red'; break;
      case 'torso-parent': t.parent = 'a'; break;
      case 'one-bone': d.bones = [t]; break;
      default: throw new Error(b.which);
    }
    return d;
  }
  const keys = b.path.split('.');
  let o = d;
  for (const k of keys.slice(0, -1)) o = o[k] ?? (o[k] = {});
  if (b.kind === 'delete') delete o[keys.at(-1)];
  else o[keys.at(-1)] = b.value;
  return d;
}

describe('fuzz: the simulation', () => {
  let engine;
  beforeAll(async () => { engine = await createEngine(); });

  it(`never crashes and always gives a finite fitness, on ${FUZZ_RUNS.creatures} random creatures and chromosomes`, () => {
    fc.assert(fc.property(skeletonArb, fc.integer({ min: 0, max: 0xffffffff }), (doc, seed) => {
      const model = validateSkeleton(doc);
      const r = simulate(engine, model, randomChromosome(model.joints.length, createRandom(seed)), { maxSteps: 120 });
      for (const v of Object.values(r.fitness)) expect(Number.isFinite(v)).toBe(true);
      expect(r.steps).toBeLessThanOrEqual(120);
    }), { numRuns: FUZZ_RUNS.creatures, seed: 7 });
  });
});

describe('fuzz: evolving bodies of creatures not in this repository', () => {
  let engine;
  beforeAll(async () => { engine = await createEngine(); });

  it(`build a sound body from any genes in the table, and simulate it, on ${FUZZ_RUNS.bodies} random drawn creatures`, () => {
    const lowest = (m) => Math.min(m.head.y - m.head.radius, ...m.bones.map((b) => Math.min(...boneCorners(b).map((p) => p[1]))));
    fc.assert(fc.property(skeletonArb, fc.constantFrom('proportions', 'symmetric-proportions'), fc.double({ min: 0.01, max: MAX_BODY_RANGE, noNaN: true }),
      fc.integer({ min: 0, max: 0xffffffff }), fc.constantFrom('open-loop', 'cpg', 'neural'), (doc, mode, range, seed, controller) => {
        const drawn = validateSkeleton(doc);
        const sim = simulationOptions(resolveConfig({ body: mode, bodyRange: range, controller }));
        const chromosome = randomGenes(chromosomeGenes(drawn, sim), createRandom(seed));
        const plan = bodyPlan(drawn, sim.body);
        const values = chromosome.slice(-plan.genes.length);
        const evolved = plan.model(values); // checked by validateSkeleton: every joint on its parent
        const size = creatureSize(drawn);
        evolved.bones.forEach((b, i) => {
          const d = drawn.bones[i];
          expect(2 * b.halfLength).toBeGreaterThanOrEqual(Math.min(2 * d.halfLength, MIN_BONE_SHARE * size) * (1 - 1e-12));
        });
        // stood where the drawn body stands: not in the ground
        expect(lowest(evolved)).toBeGreaterThan(-1e-9);
        const r = simulate(engine, drawn, chromosome, { ...sim, maxSteps: 60 });
        for (const v of Object.values(r.fitness)) expect(Number.isFinite(v)).toBe(true);
      }), { numRuns: FUZZ_RUNS.bodies, seed: 9 });
  });
});

describe('fuzz: validation', () => {
  it(`rejects every broken skeleton document with a SkeletonError (${FUZZ_RUNS.invalidSkeletons} cases)`, () => {
    let rejected = 0;
    fc.assert(fc.property(breakArb, (b) => {
      const doc = applyBreak(b);
      let error;
      try { validateSkeleton(doc, { file: 'f.json' }); } catch (e) { error = e; }
      // Some 'set' breaks are still valid documents (e.g. density 1): those must validate cleanly.
      if (error === undefined) return;
      rejected += 1;
      expect(error).toBeInstanceOf(SkeletonError);
      expect(String(error)).toMatch(/^f\.json: /);
      expect(String(error)).not.toMatch(/\n/);
    }), { numRuns: FUZZ_RUNS.invalidSkeletons, seed: 11 });
    expect(rejected).toBeGreaterThan(FUZZ_RUNS.invalidSkeletons * 0.8); // the generator really breaks documents
  });

  it('rejects each semantic break and each deletion of a required field, without exception', () => {
    for (const which of ['unknown-parent', 'off-parent', 'zero-length', 'duplicate-id', 'below-ground', 'head-on-ground', 'cycle', 'unknown-field', 'torso-parent', 'one-bone']) {
      expect(() => validateSkeleton(applyBreak({ kind: 'semantic', which })), which).toThrow(SkeletonError);
    }
    for (const path of ['name', 'head', 'head.radius', 'bones', 'goal', 'goal.distance', 'bones.1.parent', 'bones.1.width', 'bones.0.from', 'bones.1.id']) {
      expect(() => validateSkeleton(applyBreak({ kind: 'delete', path })), path).toThrow(SkeletonError);
    }
  });

  it(`rejects every broken elite document with a skelevo error, never a crash (${FUZZ_RUNS.invalidElites} cases)`, async () => {
    const engine = await createEngine();
    const model = validateSkeleton(valid());
    const config = resolveConfig({});
    const chromosome = randomChromosome(1, createRandom(1));
    const r = simulate(engine, model, chromosome);
    const good = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: { chromosome, fitness: r.fitness, generation: 0, steps: r.steps, goalReached: r.goalReached }, config, engine })));
    const paths = ['version', 'skeleton', 'chromosome', 'chromosome.0', 'chromosome.6', 'fitness', 'fitness.total', 'config', 'config.seed', 'config.mutationRate', 'engine', 'skeleton.bones.1.parent', 'skeleton.head'];
    let rejected = 0;
    fc.assert(fc.property(fc.constantFrom(...paths), junk, fc.boolean(), (path, value, del) => {
      const d = JSON.parse(JSON.stringify(good));
      const keys = path.split('.');
      let o = d;
      for (const k of keys.slice(0, -1)) o = o[k];
      if (del) delete o[keys.at(-1)]; else o[keys.at(-1)] = value;
      try { parseEliteDocument(d, { file: 'e.json' }); } catch (e) {
        rejected += 1;
        expect(e).toBeInstanceOf(SkelevoError);
        expect(String(e)).toMatch(/^e\.json: /);
      }
    }), { numRuns: FUZZ_RUNS.invalidElites, seed: 13 });
    expect(rejected).toBeGreaterThan(FUZZ_RUNS.invalidElites * 0.7);
  });
});

// npm run fuzz runs 10^6 in all, watched for hangs; here a share of them,
// with another seed each time the share is changed.
describe('fuzz: documents of every kind skelevo reads', () => {
  let bases;
  let context;
  beforeAll(async () => {
    bases = await baseDocuments();
    context = answerContext(bases);
  }, 60_000);

  it.each(KINDS)(`answers ${FUZZ_RUNS.perKind} broken %s documents with a value or one line of skelevo's, never a crash or a trap`, (kind) => {
    const t = fuzzKind({ kind, bases: bases[kind], context, to: FUZZ_RUNS.perKind, seed: 2032 });
    expect(t.crashes).toEqual([]);
    expect(t.traps).toEqual([]);
    expect(t.bad).toEqual([]);
    expect(t.refused).toBeGreaterThan(FUZZ_RUNS.perKind * 0.5); // the generator really breaks documents
    expect(t.accepted).toBeGreaterThan(0); // and reaches the checks behind the first
  }, 120_000);
});

describe('fuzz: what the fuzzer found', () => {
  it("names the elite file and the config's field of a cpg reset bone that is none of its skeleton's", async () => {
    const engine = await createEngine();
    const model = validateSkeleton(valid());
    const config = resolveConfig({ controller: 'cpg' });
    const chromosome = randomGenes(chromosomeGenes(model, simulationOptions(config)), createRandom(1));
    const r = simulate(engine, model, chromosome, simulationOptions(config));
    const doc = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: { chromosome, fitness: r.fitness, generation: 0, steps: r.steps, goalReached: r.goalReached }, config, engine })));
    doc.config.cpg = { ...doc.config.cpg, resetBone: 'constructor' };
    expect(() => parseEliteDocument(doc, { file: 'e.json' })).toThrow(expect.objectContaining({ file: 'e.json', path: 'config.cpg.resetBone' }));
  });
});

describe('fuzz: what the fuzzer found, at 10^6', () => {
  it('names the elite file of terrain samples on flat ground, which has no seed to sample', async () => {
    const engine = await createEngine();
    const model = validateSkeleton(valid());
    const config = resolveConfig({});
    const chromosome = randomChromosome(model.joints.length, createRandom(1));
    const r = simulate(engine, model, chromosome, simulationOptions(config));
    const doc = JSON.parse(JSON.stringify(createEliteDocument({ model, elite: { chromosome, fitness: r.fitness, generation: 0, steps: r.steps, goalReached: r.goalReached }, config, engine })));
    doc.config.terrainSamples = 2;
    expect(() => parseEliteDocument(doc, { file: 'e.json' })).toThrow(expect.objectContaining({ file: 'e.json', path: 'terrainSamples' }));
  });
});
