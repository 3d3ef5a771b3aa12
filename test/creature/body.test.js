// Bodies that evolve (lib/creature/body.js): the gene table a drawn body
// gives, the bodies its genes build (always sound, feet where the drawn feet
// are), mirrored limbs kept equal, and an evolved body simulated exactly as
// if it had been drawn that way.
import { describe, it, expect, beforeAll } from 'vitest';
import { loadPreset, listPresets } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { bodyPlan, drawnBodyValues, BODY_MEASURES, MIN_BONE_SHARE, legChain } from '../../lib/creature/body.js';
import { boneCorners, validateSkeleton } from '../../lib/creature/skeleton.js';
import { creatureSize } from '../../lib/creature/scale.js';
import { createRandom } from '../../lib/support/random.js';
import { randomGenes } from '../../lib/genome/chromosome.js';
import { resolveConfig, simulationOptions } from '../../lib/run/config.js';
import { chromosomeGenes, splitChromosome } from '../../lib/run/genes.js';
import { simulate, motorTorques } from '../../lib/simulation/simulate.js';
import { ConfigError } from '../../lib/support/errors.js';

const P = { mode: 'proportions', range: 0.5 };
const S = { mode: 'symmetric-proportions', range: 0.5 };
const lowest = (m) => Math.min(m.head.y - m.head.radius, ...m.bones.map((b) => Math.min(...boneCorners(b).map((p) => p[1]))));

describe('the body genes of a drawn skeleton', () => {
  it('are a length and a width per bone, and a joint place for each joint drawn partway along its parent, each around the drawn value', () => {
    const human = loadPreset('human');
    const genes = bodyPlan(human, P).genes;
    // human: 12 bones; the arms hang partway down the chest, the feet partway up the shins
    expect(genes.filter((g) => g.name.endsWith('.length'))).toHaveLength(12);
    expect(genes.filter((g) => g.name.endsWith('.width'))).toHaveLength(12);
    expect(genes.filter((g) => g.name.endsWith('.joint')).map((g) => g.name))
      .toEqual(['body.left-upper-arm.joint', 'body.right-upper-arm.joint', 'body.left-foot.joint', 'body.right-foot.joint']);
    const thigh = genes.find((g) => g.name === 'body.left-thigh.length');
    const drawn = Math.hypot(0.1, 0.35);
    expect(thigh.min).toBeCloseTo(drawn * 0.5, 12);
    expect(thigh.max).toBeCloseTo(drawn * 1.5, 12);
    expect(thigh.unit).toBe('m');
    // where a search that starts from one point (CMA-ES) starts: the drawn body
    expect(thigh.initial).toBeCloseTo(drawn, 12);
    expect(genes.find((g) => g.name === 'body.left-foot.joint').initial).toBeGreaterThan(0);
    for (const g of genes) {
      expect(g.min).toBeLessThan(g.max);
      expect(g.initial).toBeGreaterThanOrEqual(g.min);
      expect(g.initial).toBeLessThanOrEqual(g.max);
    }
  });

  it('rebuild the drawn body from the drawn values', () => {
    for (const name of listPresets()) {
      const drawn = loadPreset(name);
      if ((drawn.document.world?.terrain?.kind ?? 'flat') !== 'flat') continue;
      const m = bodyPlan(drawn, P).model(drawnBodyValues(drawn, P));
      m.bones.forEach((b, i) => {
        for (const k of ['x', 'y', 'angle', 'halfLength', 'halfWidth', 'mass']) expect(b[k]).toBeCloseTo(drawn.bones[i][k], 9);
      });
      expect(m.mass).toBeCloseTo(drawn.mass, 12);
    }
  });

  it('never build a bone shorter than its floor, a joint off its parent, or a body that starts in the ground: feet stay where the drawn ones stand', () => {
    const random = createRandom(7);
    for (const name of listPresets()) {
      const drawn = loadPreset(name);
      if ((drawn.document.world?.terrain?.kind ?? 'flat') !== 'flat') continue;
      for (const spec of [P, S, { mode: 'proportions', range: 0.9 }]) {
        const plan = bodyPlan(drawn, spec);
        const floor = MIN_BONE_SHARE * creatureSize(drawn);
        for (let k = 0; k < 60; k++) {
          // the corners of the table too, where a body is most extreme
          const values = k < 2 ? plan.genes.map((g) => (k ? g.max : g.min)) : randomGenes(plan.genes, random);
          const m = plan.model(values); // validateSkeleton: a joint off its parent or a bone in the ground throws
          m.bones.forEach((b, i) => expect(2 * b.halfLength).toBeGreaterThanOrEqual(Math.min(2 * drawn.bones[i].halfLength, floor) * (1 - 1e-12)));
          expect(lowest(m)).toBeCloseTo(lowest(drawn), 9);
          m.bones.forEach((b, i) => expect(b.mass).toBeCloseTo(b.density * 2 * b.halfLength * b.width, 12));
        }
      }
    }
  });

  it('under symmetric-proportions, are shared by sibling limbs of the same drawn shape, found by shape and not by name', () => {
    const human = loadPreset('human');
    const genes = bodyPlan(human, S).genes;
    expect(genes.map((g) => g.name).filter((n) => n.includes('right-'))).toEqual([]);
    expect(genes.length).toBe(bodyPlan(human, P).genes.length / 2 + 2);
    const m = bodyPlan(human, S).model(randomGenes(genes, createRandom(3)));
    const bone = (id) => m.bones.find((b) => b.id === id);
    for (const part of ['thigh', 'shin', 'foot', 'upper-arm', 'forearm']) {
      expect(bone(`right-${part}`).halfLength).toBeCloseTo(bone(`left-${part}`).halfLength, 14);
      expect(bone(`right-${part}`).width).toBe(bone(`left-${part}`).width);
    }
    // a bone of a shape of its own keeps its own genes: renamed limbs are still found
    const doc = structuredClone(human.document);
    doc.bones.forEach((b) => { b.id = b.id.replace('left', 'port').replace('right', 'starboard'); if (b.parent) b.parent = b.parent.replace('left', 'port').replace('right', 'starboard'); });
    expect(bodyPlan(validateSkeleton(doc), S).genes).toHaveLength(genes.length);
    // limbs drawn unequal are not mirrored: the arms part (an upper arm's 3 genes and a forearm's 2)
    doc.bones.find((b) => b.id === 'port-forearm').to = [0.25, 0.9];
    expect(bodyPlan(validateSkeleton(doc), S).genes.length).toBe(genes.length + 5);
  });

  it('give body measures of 1 for the drawn body, and leg over torso and mass as shares of the drawn', () => {
    const human = loadPreset('human');
    expect(legChain(human).map((i) => human.bones[i].id)).toEqual(['left-shin', 'left-thigh', 'abdomen']);
    const drawn = bodyPlan(human, P).model(drawnBodyValues(human, P));
    expect(BODY_MEASURES.legRatio.measure(drawn, human)).toBeCloseTo(1, 9);
    expect(BODY_MEASURES.massRatio.measure(drawn, human)).toBeCloseTo(1, 9);
    const big = bodyPlan(human, P).model(bodyPlan(human, P).genes.map((g) => g.max));
    // every bone 1.5 times as long and as wide, the head as drawn
    expect(BODY_MEASURES.massRatio.measure(big, human)).toBeCloseTo((2.25 * (human.mass - human.head.mass) + human.head.mass) / human.mass, 9);
    expect(BODY_MEASURES.legRatio.measure(big, human)).toBeCloseTo(1, 9);
  });

  it('are refused on a terrain the body would have to be placed on anew, and for a range that could shrink a bone to nothing', () => {
    const hills = validateSkeleton({ ...loadPreset('human').document, world: { terrain: { kind: 'hills' } } });
    expect(() => bodyPlan(hills, P)).toThrow(ConfigError);
    const tooWide = (() => { try { resolveConfig({ body: 'proportions', bodyRange: 1 }); } catch (e) { return e; } })();
    expect(tooWide).toBeInstanceOf(ConfigError);
    expect(String(tooWide)).toBe('bodyRange: expected a number in (0, 0.9], found 1');
    expect(() => resolveConfig({ bodyRange: 0.3 })).toThrow(/a body range is for a body that evolves/);
    expect(() => resolveConfig({ optimizer: 'map-elites', mapElites: { descriptor: { names: ['legRatio', 'tilt'], bins: [3, 3] } } })).toThrow(/describes an evolving body/);
  });
});

describe('a run config with an evolving body', () => {
  it('fills in the range and puts the body spec in the simulation options; without one, adds nothing', () => {
    const c = resolveConfig({ body: 'symmetric-proportions' });
    expect(c.bodyRange).toBe(0.5);
    expect(simulationOptions(c).body).toEqual({ mode: 'symmetric-proportions', range: 0.5 });
    const fixed = resolveConfig({});
    expect('body' in fixed || 'bodyRange' in fixed).toBe(false);
    expect('body' in simulationOptions(fixed)).toBe(false);
    expect('body' in simulationOptions(resolveConfig({ body: 'fixed' }))).toBe(false);
  });
});

describe('an evolved body, simulated', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it('scores exactly as the same body drawn that way, with torques and time scales from its own size and mass', () => {
    const human = loadPreset('human');
    const config = resolveConfig({ body: 'proportions', controller: 'cpg', fitness: 'locomotion', locomotion: { seconds: 2 }, jointSpeed: 4 });
    const sim = simulationOptions(config);
    const genes = chromosomeGenes(human, sim);
    const chromosome = randomGenes(genes, createRandom(11));
    const parts = splitChromosome(chromosome, human, sim.body);
    const evolved = validateSkeleton(JSON.parse(JSON.stringify(bodyPlan(human, sim.body).document(parts.body))));
    const { body, ...drawnSim } = sim;
    const a = simulate(engine, human, chromosome, sim);
    const b = simulate(engine, evolved, parts.controller, drawnSim);
    expect(a.fitness).toEqual(b.fitness);
    expect(a.steps).toBe(b.steps);
    // and not as the drawn body: the body genes matter
    expect(simulate(engine, human, parts.controller, drawnSim).fitness).not.toEqual(a.fitness);
    expect(motorTorques(evolved, 1)).not.toEqual(motorTorques(human, 1));
  });
});
