// Terrain through the stack: the ground a run is bred on is set from run
// options into the skeleton document, so the elite records it; the same
// seed gives the same ground and the same elites on any number of workers;
// a replay reproduces the recorded fitness exactly, and a replay on an
// unseen seed says how the elite did there.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runEvolution } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { replayElite } from '../../lib/run/replay.js';
import { simulate } from '../../lib/simulation/simulate.js';
import { withTerrain, terrainFor, sampleSeeds } from '../../lib/creature/ground.js';
import { buildTerrain } from '../../lib/terrain/index.js';
import { bodyLength } from '../../lib/creature/skeleton.js';
import { randomChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../lib/support/random.js';

const say = (f) => { try { f(); } catch (e) { return `${e.constructor.name}: ${String(e)}`; } return "no error"; };

describe('terrain from run options', () => {
  it('goes into the skeleton document, with sizes in the creature\'s body lengths', () => {
    const human = withTerrain(loadPreset('human'), { kind: 'hills', seed: 7 });
    expect(human.document.world.terrain).toEqual({ kind: 'hills', seed: 7 });
    const L = bodyLength(human);
    expect(human.world.terrain.params).toEqual({ amplitude: 0.1 * L, wavelength: 2 * L });
    const mudfish = withTerrain(loadPreset('mudfish'), { kind: 'stairs' });
    expect(mudfish.world.terrain.params.stepHeight).toBeCloseTo(0.1 * bodyLength(mudfish), 12);
    expect(mudfish.world.terrain.seed).toBe(1);
  });

  it('leaves a flat creature on flat ground untouched, document and all', () => {
    const model = loadPreset('spider');
    expect(withTerrain(model, {})).toBe(model);
    expect(withTerrain(model, { kind: 'flat' })).toBe(model);
  });

  it('refuses what cannot be, with one line naming the option', () => {
    const model = loadPreset('human');
    expect(say(() => withTerrain(model, { kind: 'lava' }))).toBe('ConfigError: terrain: expected one of flat, hills, stairs, gaps, stumps, course, polyline, found "lava"');
    expect(say(() => withTerrain(model, { seed: 3 }))).toBe('ConfigError: terrainSeed: flat ground has no seed (seeded kinds: hills, stairs, gaps, stumps, course)');
    expect(say(() => withTerrain(model, { kind: 'polyline' }))).toMatch(/^ConfigError: terrain: a polyline is the user's own points/);
  });

  it('refuses a creature that would start inside a hill, naming the field', () => {
    const doc = structuredClone(loadPreset('human').document);
    doc.world = { terrain: { kind: 'hills', start: -0.5, amplitude: 1 } };
    const model = { document: doc, world: { terrain: { kind: 'flat' } } };
    const message = say(() => withTerrain(/** @type {any} */ (model), { seed: 1 }));
    expect(message).toMatch(/^SkeletonError: world\.terrain\.start: the creature would start inside the hills \(seed 1\): bone "[\w-]+" reaches y = /);
    expect(message.split('\n')).toHaveLength(1);
  });

  it('builds the same ground for the same seed, and other ground for another', () => {
    const model = withTerrain(loadPreset('human'), { kind: 'course', seed: 5 });
    const frame = { goalX: model.head.x + model.goal.distance, L: bodyLength(model) };
    const a = buildTerrain(model.world.terrain, frame, 5);
    const b = buildTerrain(model.world.terrain, frame, 5);
    const c = buildTerrain(model.world.terrain, frame, 6);
    expect(Array.from(a.ground)).toEqual(Array.from(b.ground));
    expect(a.obstacles.map((o) => Array.from(o))).toEqual(b.obstacles.map((o) => Array.from(o)));
    expect(Array.from(a.ground)).not.toEqual(Array.from(c.ground));
    expect(terrainFor(model)).toBe(terrainFor(model, 5));
    expect(sampleSeeds(model, 3)).toEqual([5, 6, 7]);
  });
});

describe('runs on terrain, on real physics', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  async function run(workers, { kind = 'hills', seed = 2, config = {} } = {}) {
    const outDir = mkdtempSync(join(tmpdir(), `skelevo-terrain-${workers}-`));
    const model = withTerrain(loadPreset('mudfish'), { kind, seed });
    await runEvolution({ run: await prepareRun({ model, engine, config: { seed: 4, generations: 4, populationSize: 12, ...config }, outDir }), workers });
    const elite = readFileSync(join(outDir, 'elite.json'), 'utf8');
    const generations = readFileSync(join(outDir, 'generations.jsonl'), 'utf8').trim().split('\n')
      .map((l) => { const { seconds, ...g } = JSON.parse(l); return JSON.stringify(g); });
    return { elite, generations, doc: JSON.parse(elite) };
  }

  it('gives the same elites on 1 and 2 workers; the elite records its terrain and replays exactly', async () => {
    const one = await run(1);
    const two = await run(2);
    expect(two.elite).toBe(one.elite);
    expect(two.generations).toEqual(one.generations);
    expect(one.doc.skeleton.world.terrain).toEqual({ kind: 'hills', seed: 2 });
    const r = replayElite(one.doc, engine);
    expect(r.matches).toBe(true);
    expect(r.result.fitness).toEqual(one.doc.fitness);
  });

  it('scores over several seeds with terrainSamples, the same on 1 and 2 workers, and replays exactly', async () => {
    const config = { terrainSamples: 3 };
    const one = await run(1, { kind: 'stairs', config });
    const two = await run(2, { kind: 'stairs', config });
    expect(two.elite).toBe(one.elite);
    expect(two.generations).toEqual(one.generations);
    const r = replayElite(one.doc, engine);
    expect(r.matches).toBe(true);
    expect(r.result.samples.map((s) => s.seed)).toEqual([2, 3, 4]);
    // the fitness is the mean over the seeds
    const mean = r.result.samples.reduce((a, s) => a + s.total, 0) / 3;
    expect(r.result.fitness.total).toBeCloseTo(mean, 6);
  });

  it('resumes a run over several seeds to exactly the uninterrupted result', async () => {
    const model = withTerrain(loadPreset('mudfish'), { kind: 'course', seed: 3 });
    const config = { seed: 6, populationSize: 10, terrainSamples: 2, task: 'obstacles' };
    const whole = mkdtempSync(join(tmpdir(), 'skelevo-terrain-whole-'));
    await runEvolution({ run: await prepareRun({ model, engine, config: { ...config, generations: 4 }, outDir: whole }), workers: 1 });
    const parts = mkdtempSync(join(tmpdir(), 'skelevo-terrain-parts-'));
    await runEvolution({ run: await prepareRun({ model, engine, config: { ...config, generations: 2 }, outDir: parts }), workers: 1 });
    await runEvolution({ run: await prepareRun({ engine, config: { generations: 4 }, outDir: parts, resume: true }), workers: 2 });
    const lines = (dir) => readFileSync(join(dir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => { const { seconds, ...g } = JSON.parse(l); return g; });
    expect(lines(parts)).toEqual(lines(whole));
    expect(readFileSync(join(parts, 'elite.json'), 'utf8')).toBe(readFileSync(join(whole, 'elite.json'), 'utf8'));
  });

  it('replays on an unseen seed: another track, the same result each time, and whether the goal was reached', async () => {
    const { doc } = await run(1);
    const a = replayElite(doc, engine, { terrainSeed: 1234 });
    const b = replayElite(doc, engine, { terrainSeed: 1234 });
    expect(a.unseen).toBe(true);
    expect(typeof a.result.goalReached).toBe('boolean');
    expect(a.result.fitness).toEqual(b.result.fitness);
    expect(a.result.fitness).not.toEqual(doc.fitness);
    expect(say(() => replayElite({ ...doc, skeleton: loadPreset('mudfish').document }, engine, { terrainSeed: 3 })))
      .toBe('ConfigError: terrainSeed: the elite was bred on flat ground, which has no seed (seeded kinds: hills, stairs, gaps, stumps, course)');
  });

  it('runs on flat ground exactly as before terrain existed: options left out or given as their defaults', () => {
    const model = loadPreset('spider');
    const chromosome = randomChromosome(model.joints.length, createRandom(9));
    const plain = simulate(engine, model, chromosome, { recordEvery: 5 });
    const spelled = simulate(engine, model, chromosome, { recordEvery: 5, task: 'distance', terrainSamples: 1 });
    expect(spelled.fitness).toEqual(plain.fitness);
    expect(Array.from(spelled.trajectory.poses)).toEqual(Array.from(plain.trajectory.poses));
    expect(plain.trajectory.terrain).toBeNull();
    expect(plain.samples).toBeUndefined();
  });
});

describe('terrain and tasks with every optimizer', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it.each([
    ['cmaes', { optimizer: 'cmaes', evaluations: 60 }],
    ['map-elites', { optimizer: 'map-elites', evaluations: 60 }],
    ['ga', { optimizer: 'ga', generations: 3, populationSize: 10, controller: 'cpg' }],
    ['ga', { optimizer: 'ga', generations: 3, populationSize: 10, controller: 'neural' }],
  ])('%s breeds on stairs over 2 seeds for the climb task: the same on 1 and 2 workers, and replays exactly (%o)', async (name, opt) => {
    const model = withTerrain(loadPreset('mudfish'), { kind: 'stairs', seed: 3 });
    const config = { ...opt, seed: 1, task: 'climb', fitness: 'natural', terrainSamples: 2 };
    const runOn = async (workers) => {
      const outDir = mkdtempSync(join(tmpdir(), `skelevo-terrain-${name}-${opt.controller ?? ''}-${workers}-`));
      await runEvolution({ run: await prepareRun({ model, engine, config, outDir }), workers, archiveMedia: false });
      return readFileSync(join(outDir, 'elite.json'), 'utf8');
    };
    const one = await runOn(1);
    expect(await runOn(2)).toBe(one);
    const doc = JSON.parse(one);
    expect(doc.config).toMatchObject({ optimizer: name, task: 'climb', terrainSamples: 2, ...(opt.controller ? { controller: opt.controller } : {}) });
    expect(Object.keys(doc.fitness)).toContain('climb');
    expect(replayElite(doc, engine).matches).toBe(true);
  });
});
