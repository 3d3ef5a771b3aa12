// The limits table (lib/support/limits.js): every number a document can give has a
// bound, per profile, and a document beyond one is refused in one line that
// names the field, the bound and whose limit it is, before any of it is
// simulated or allocated.
import { describe, it, expect } from 'vitest';
import { LIMITS, LIMIT_PROFILES, limitsFor } from '../lib/support/limits.js';
import { checkRunLimits } from '../lib/run/run-limits.js';
import { validateSkeleton } from '../lib/creature/skeleton.js';
import { resolveConfig } from '../lib/run/config.js';
import { parseEliteDocument } from '../lib/run/elite.js';
import { SkeletonError, ConfigError, SkelevoError } from '../lib/support/errors.js';
import { readFileSync } from 'node:fs';
import { limitsTable } from '../scripts/limits-table.js';

const worm = () => ({
  name: 'w', head: { radius: 0.1 }, goal: { distance: 5 },
  bones: [{ id: 't', from: [0, 1], to: [1, 1], width: 0.2 }, { id: 'a', parent: 't', from: [0.5, 1], to: [0.5, 0.5], width: 0.1 }],
});

/** The one line a skeleton document gets, or 'ok'. */
function answer(mutate, limits) {
  const d = worm();
  mutate(d);
  try {
    validateSkeleton(d, { file: 'w.json', ...(limits ? { limits } : {}) });
    return 'ok';
  } catch (e) {
    expect(e).toBeInstanceOf(SkeletonError);
    return String(e);
  }
}

const chain = (n) => {
  const d = worm();
  d.bones = [d.bones[0]];
  for (let i = 1; i < n; i++) d.bones.push({ id: `b${i}`, parent: i === 1 ? 't' : `b${i - 1}`, from: [0.5, 1], to: [0.5, 1.5], width: 0.2 });
  return d;
};

describe('the limits table', () => {
  it('bounds every limit for every profile that has it, the studio and queue workers never above the library', () => {
    for (const [name, l] of Object.entries(LIMITS)) {
      expect(l.what, name).toBeTruthy();
      expect(l.why, name).toBeTruthy();
      for (const p of LIMIT_PROFILES) {
        if (typeof l[p] !== 'number' || typeof l.library !== 'number') continue;
        expect(l[p], `${name}: ${p}`).toBeLessThanOrEqual(l.library);
        expect(l[p], `${name}: ${p}`).toBeGreaterThan(l.min ?? 0);
      }
    }
    expect(limitsFor('studio').bones).toBe(64);
    expect(() => limitsFor(/** @type {any} */ ('cli'))).toThrow(/unknown limit profile/);
  });

  it("gives a queue worker the studio's bounds, but for the numbers a worker is never told", () => {
    const studio = limitsFor('studio'), queue = limitsFor('queue');
    const unseen = Object.keys(LIMITS).filter((k) => LIMITS[k].queue === null);
    expect(unseen).toEqual(['checkpointBytes', 'linesBytes', 'generations', 'evaluations', 'stepsPerRun', 'cmaesDimension', 'liveRuns', 'requestMs']);
    for (const k of Object.keys(LIMITS)) expect(queue[k], k).toBe(unseen.includes(k) ? Infinity : studio[k]);
  });

  it("is docs/limits.md's table, as scripts/limits-table.js prints it", () => {
    expect(readFileSync(new URL('../docs/limits.md', import.meta.url), 'utf8')).toContain(limitsTable());
  });
});

describe('skeleton documents beyond the limits', () => {
  it("refuses the issue's numbers that validated and then blew up the physics", () => {
    expect(answer((d) => { d.bones[1].to = [1e308, 1]; })).toBe("w.json: bones[1].to: expected two numbers within ±1000 m (skelevo's limit), found [1e308, 1]");
    expect(answer((d) => { d.bones[0].width = 5e-324; })).toBe("w.json: bones[0].width: expected a number in [0.001, 100] m (skelevo's limit), found 5e-324");
    expect(answer((d) => { d.bones[1].density = 1e300; })).toBe("w.json: bones[1].density: expected a number in [0.001, 1000] kg/m² (skelevo's limit), found 1e300");
    expect(answer((d) => { d.world = { gravity: [0, -1e308] }; })).toBe("w.json: world.gravity: expected two numbers within ±1000 m/s² (skelevo's limit), found [0, -1e308]");
    expect(answer((d) => { d.goal.distance = 5e-324; })).toBe("w.json: goal.distance: expected a number in [0.01, 1000] m (skelevo's limit), found 5e-324");
    expect(answer((d) => { d.head.friction = 1e9; })).toBe("w.json: head.friction: expected a number in [0, 100] (skelevo's limit), found 1e9");
    expect(answer((d) => { d.bones[1].to = [0.5, 1 - 1e-9]; })).toMatch(/^w\.json: bones\[1\]\.to: its length is expected to be a number in \[0\.001, 100\] m \(skelevo's limit\), found 9\.99\d*e-10$/);
    expect(answer((d) => { d.name = 'x'.repeat(1001); })).toBe("w.json: name: expected at most 1000 characters (skelevo's limit), found 1001");
  });

  it('refuses terrain that would take minutes or all memory to build, at once', () => {
    expect(answer((d) => { d.world = { terrain: { kind: 'hills', start: -1e308 } }; })).toBe("w.json: world.terrain.start: expected a number within ±1000 m (skelevo's limit), found -1e308");
    expect(answer((d) => { d.world = { terrain: { kind: 'hills', start: -1e7 } }; })).toBe("w.json: world.terrain.start: expected a number within ±1000 m (skelevo's limit), found -1e7");
    expect(answer((d) => { d.world = { terrain: { kind: 'hills', wavelength: 1e-300 } }; })).toMatch(/^w\.json: world\.terrain\.wavelength: expected a number in \[0\.001, 100\] m/);
    // within every single bound, and still more ground than the limit allows
    expect(answer((d) => { d.goal.distance = 1000; d.world = { terrain: { kind: 'hills', start: -1000, wavelength: 0.001 } }; }))
      .toMatch(/^w\.json: world\.terrain: the hills would need more than 200000 points of ground from x = -1000 to \d+(\.\d+)? m: .* \(skelevo's limit\)$/);
    expect(answer((d) => { d.world = { terrain: { kind: 'polyline', points: Array.from({ length: 200_001 }, (_, i) => [i * 0.001 - 100, 0]) } }; }))
      .toBe("w.json: world.terrain.points: expected at most 200000 points (skelevo's limit), found 200001");
  });

  it('accepts documents at the limits', () => {
    expect(validateSkeleton(chain(1000)).bones).toHaveLength(1000);
    expect(answer((d) => { d.goal.distance = 1000; d.world = { terrain: { kind: 'hills', start: -1000 } }; })).toBe('ok');
    expect(answer((d) => { d.world = { gravity: [1000, -1000], terrain: { kind: 'polyline', points: [[-1000, 0], [1000, 0]] } }; })).toBe('ok');
    expect(() => validateSkeleton(chain(1001))).toThrow("expected at most 1000 bones (skelevo's limit), found 1001");
  });

  it("holds the studio's and a queue worker's tighter limits when asked to", () => {
    expect(answer((d) => { d.bones = chain(65).bones; }, limitsFor('studio'))).toBe("w.json: bones: expected at most 64 bones (the studio's limit), found 65");
    expect(answer((d) => { d.world = { terrain: { kind: 'polyline', points: Array.from({ length: 20_001 }, (_, i) => [i * 0.01 - 100, 0]) } }; }, limitsFor('queue')))
      .toBe("w.json: world.terrain.points: expected at most 20000 points (a queue worker's limit), found 20001");
  });
});

describe('run configurations beyond the limits', () => {
  const err = (o, where) => {
    try { resolveConfig(o, { file: 'c.json', ...where }); } catch (e) {
      expect(e).toBeInstanceOf(ConfigError);
      return String(e);
    }
    return 'ok';
  };

  it("refuses the issue's numbers: steps past a typed array's length, a population of 10^9, 10^15 generations and evaluations", () => {
    expect(err({ maxSteps: 9007199254740991 })).toBe('c.json: maxSteps: expected an integer in [1, 1000000], found 9007199254740991');
    expect(err({ populationSize: 1e9 })).toBe('c.json: populationSize: expected an integer in [2, 100000], found 1000000000');
    expect(err({ generations: 1e15 })).toBe('c.json: generations: expected an integer in [1, 100000000], found 1000000000000000');
    expect(err({ evaluations: 1e15 })).toBe('c.json: evaluations: expected an integer in [1, 10000000000], found 1000000000000000');
    expect(err({ timeStep: 5e-324 })).toBe('c.json: timeStep: expected a number in [0.0001, 1], found 5e-324');
  });

  it('refuses an option named like a property every object has, as an unknown option', () => {
    expect(err(JSON.parse('{"__proto__": {}}'))).toMatch(/^c\.json: __proto__: unknown option \(known: seed, /);
    expect(err({ constructor: 1 })).toMatch(/^c\.json: constructor: unknown option/);
    expect(err({ fitness: 'constructor' })).toMatch(/^c\.json: fitness: expected one of "report", "natural", "locomotion" or a profile definition/);
    expect(err({ fitness: { name: 'mine', terms: { toString: 1 } } })).toMatch(/fitness\.terms\.toString: unknown term/);
    expect(err({ task: 'hasOwnProperty' })).toMatch(/^c\.json: task: expected one of "distance"/);
  });

  it("holds the studio's limits on single numbers", () => {
    const studio = { limits: limitsFor('studio') };
    expect(err({ maxSteps: 12_001 }, studio)).toBe("c.json: maxSteps: expected at most 12000 steps (the studio's limit), found 12001");
    expect(err({ perturbTrain: 1000 }, studio)).toBe("c.json: perturbTrain: expected at most 100 trials (the studio's limit), found 1000");
    expect(err({ generations: 1e6 }, studio)).toBe("c.json: generations: expected at most 100000 generations (the studio's limit), found 1000000");
    // a replay is one simulation: its run's population does not count
    expect(err({ populationSize: 5000 }, { ...studio, run: false })).toBe('ok');
  });

  it('refuses products no single limit catches: steps × population × trials, steps × bodies, population × genes', () => {
    const model = validateSkeleton(worm());
    const run = (o, limits) => {
      try { checkRunLimits(model, resolveConfig(o), { limits: limitsFor(limits), file: 'c.json' }); } catch (e) {
        expect(e).toBeInstanceOf(ConfigError);
        return String(e);
      }
      return 'ok';
    };
    // the 1,000 trials × population 1,000 × 12,000 steps, with the studio's most trials
    expect(run({ perturbTrain: 100, populationSize: 1000, maxSteps: 12_000 }, 'studio'))
      .toBe("c.json: populationSize: expected steps a generation at most 1.2e7 (the studio's limit), found 1200000 steps an evaluation × 1000 individuals = 1.2e9");
    expect(run({ perturbTrain: 100, maxSteps: 12_001 }, 'library')).toBe('ok');
    expect(run({ perturbTrain: 100, terrainSamples: 2, maxSteps: 12_000 }, 'studio'))
      .toBe("c.json: perturbTrain: expected maxSteps × perturbTrain × terrainSamples at most 1200000 steps an evaluation (the studio's limit), found 12000 × 100 × 2 = 2400000");
    expect(run({ populationSize: 1000, maxSteps: 12_000 }, 'studio')).toBe('ok');
    expect(run({ populationSize: 1000, maxSteps: 12_000, perturbTrain: 2 }, 'studio'))
      .toBe("c.json: populationSize: expected steps a generation at most 1.2e7 (the studio's limit), found 24000 steps an evaluation × 1000 individuals = 2.4e7");
    expect(run({ perturbTrain: 1000, maxSteps: 1_000_000, terrainSamples: 2 }, 'library'))
      .toBe("c.json: perturbTrain: expected maxSteps × perturbTrain × terrainSamples at most 1e9 steps an evaluation (skelevo's limit), found 1000000 × 1000 × 2 = 2e9");
    expect(run({ generations: 1e8, populationSize: 100_000 }, 'library')).toMatch(/^c\.json: generations: expected steps a run at most 1e15 \(skelevo's limit\), found 1e13 evaluations × 1200 steps = 1\.2e16$/);
    // CMA-ES's population after its nine doublings is the one that counts
    expect(run({ optimizer: 'cmaes', maxSteps: 12_000 }, 'studio')).toMatch(/^c\.json: cmaes\.restarts: expected steps a generation at most 1\.2e7 \(the studio's limit\), found 12000 steps an evaluation × 4608 individuals \(CMA-ES's largest population, 9 × 2\^9 after its restarts\)/);
    const big = validateSkeleton(chain(1000));
    expect(() => checkRunLimits(big, resolveConfig({ maxSteps: 100_000 }))).toThrow("expected maxSteps × bodies at most 2e7 (skelevo's limit), found 100000 × 1001 = 1.001e8 (a simulation records every body at every step)");
    expect(() => checkRunLimits(big, resolveConfig({ controller: 'neural', populationSize: 10_000 }))).toThrow(/^expected genes a generation at most 2e7 \(skelevo's limit\), found 10000 individuals × \d+ genes/);
  });

  it("refuses an elite whose maxSteps no typed array can hold, before it is replayed", () => {
    const doc = { version: 2, skeleton: worm(), chromosome: [1, -1, 2, 5, 5, 5, 0], fitness: { total: 0, distance: 0, backtrack: 0, headContact: 0, time: 0 }, config: { maxSteps: 2 ** 53 - 1 } };
    let e;
    try { parseEliteDocument(doc, { file: 'e.json' }); } catch (x) { e = x; }
    expect(e).toBeInstanceOf(SkelevoError);
    expect(String(e)).toBe('e.json: maxSteps: expected an integer in [1, 1000000], found 9007199254740991');
  });
});
