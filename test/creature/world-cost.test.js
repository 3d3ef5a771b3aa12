// What a creature on its ground asks of the physics before its first step:
// a ground that stacks segments over one x, or more pairs of boxes than the
// engine can build at once, is refused where the skeleton is checked (the
// library, the studio, a run's terrain samples), in one line naming the
// field, before any engine is asked to build it.
import { describe, it, expect } from 'vitest';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { withTerrain, terrainFor } from '../../lib/creature/ground.js';
import { worldCost } from '../../lib/creature/world-cost.js';
import { checkRunLimits } from '../../lib/run/run-limits.js';
import { resolveConfig } from '../../lib/run/config.js';
import { limitsFor, LIBRARY_LIMITS } from '../../lib/support/limits.js';
import { loadPreset, listPresets } from '../../lib/node/runs/presets.js';
import { SEEDED_KINDS } from '../../lib/terrain/index.js';
import { SkeletonError } from '../../lib/support/errors.js';

const STUDIO = limitsFor('studio');
const worm = () => loadPreset('mudfish').document;
const on = (terrain) => ({ ...worm(), world: { terrain } });
/** N points at x = 5, alternately at y 0 and 1000: every segment's box over every other's. */
const walls = (n) => on({ kind: 'polyline', points: Array.from({ length: n }, (_, i) => [5, i % 2 ? 1000 : 0]) });
const refusal = (doc, limits) => {
  try {
    validateSkeleton(doc, { file: 'w.json', limits });
  } catch (e) {
    expect(e).toBeInstanceOf(SkeletonError);
    return String(e);
  }
  throw new Error('accepted');
};

describe('the cost of a world to the physics', () => {
  it('refuses 19,999 walls stacked at one x, inside the points limits, in the library and the studio', () => {
    const doc = walls(19_999);
    expect(doc.world.terrain.points.length).toBeLessThanOrEqual(STUDIO.terrainPoints);
    expect(refusal(doc)).toBe("w.json: world.terrain.points: expected at most 1000 segments of ground within 0.1 m of one x (skelevo's limit): a body there meets each of them every step, "
      + 'found 20000 at x = 5 in the ground; spread its points out in x, or stack fewer walls at one x');
    expect(refusal(doc, STUDIO)).toMatch(/^w\.json: world\.terrain\.points: expected at most 16 segments of ground within 0\.1 m of one x \(the studio's limit\)/);
  });

  it('refuses hills of the largest amplitude and the smallest wavelength, inside the points limit', () => {
    const doc = on({ kind: 'hills', amplitude: 100, wavelength: 0.001 });
    expect(refusal(doc)).toMatch(/^w\.json: world\.terrain: expected at most 1000 segments of ground within 0\.1 m of one x \(skelevo's limit\): .*found \d+ at x = [\d.]+ in the hills \(seed 1\); make its features larger/);
  });

  it('refuses more pairs of boxes than a world may build, with every stack within the density limit', () => {
    // stacks of 14 walls, a segment's width apart: no more than 16 segments near one x
    const points = Array.from({ length: 3000 }, (_, i) => [Math.floor(i / 14) * 0.3 - 10, i % 2 ? -0.5 : -1.5]);
    const doc = on({ kind: 'polyline', points });
    const cost = worldCost(validateSkeleton(doc), terrainFor(validateSkeleton(doc)));
    expect(cost.deepest).toBeLessThanOrEqual(STUDIO.groundDensity);
    const limits = { ...STUDIO, worldPairs: cost.pairs - 1 };
    expect(refusal(doc, limits)).toBe(`w.json: world.terrain.points: expected at most ${cost.pairs - 1} pairs of shapes whose boxes overlap in x (the studio's limit): `
      + `the physics pairs every one of them as it builds the world, found ${cost.pairs} in the ground and the creature's bodies; use fewer points, or smaller bones`);
    expect(validateSkeleton(doc, { limits: { ...limits, worldPairs: cost.pairs } }).name).toBe('mudfish');
  });

  it('accepts every preset on every kind of ground, and the finest polylines the points limits allow', () => {
    for (const name of listPresets()) {
      for (const kind of SEEDED_KINDS) expect(withTerrain(loadPreset(name), { kind }, { limits: STUDIO }).world.terrain.kind).toBe(kind);
    }
    // the library: a point every 5 mm (the closest two may be), 41 segments near each x; the studio: every 14.5 mm, 16
    const fine = (n, dx) => on({ kind: 'polyline', points: Array.from({ length: n }, (_, i) => [-99 + i * dx, (i % 2) * 0.001 - 0.5]) });
    expect(validateSkeleton(fine(LIBRARY_LIMITS.terrainPoints, 0.00501)).name).toBe('mudfish');
    expect(validateSkeleton(fine(STUDIO.terrainPoints, 0.0145), { limits: STUDIO }).name).toBe('mudfish');
    expect(() => validateSkeleton(fine(STUDIO.terrainPoints, 0.00501), { limits: STUDIO })).toThrow(/expected at most 16 segments of ground within 0\.1 m of one x \(the studio's limit\)/);
  });

  it("holds a run's every terrain sample to the limits, not only the document's seed", () => {
    const model = validateSkeleton(on({ kind: 'hills', seed: 1, wavelength: 0.05, amplitude: 0.5 }));
    const depth = (seed) => worldCost(model, terrainFor(model, seed)).deepest;
    const own = depth(1);
    const deeper = [2, 3, 4, 5, 6, 7, 8].find((s) => depth(s) > own);
    const limits = { ...STUDIO, groundDensity: own };
    let error;
    try { checkRunLimits(model, resolveConfig({ terrainSamples: deeper }), { limits, file: 'c.json' }); } catch (e) { error = String(e); }
    expect(error).toBe(`c.json: terrainSamples: expected at most ${own} segments of ground within 0.1 m of one x on every terrain sample (the studio's limit), `
      + `found ${depth(deeper)} on seed ${deeper}: sample fewer seeds, or make the terrain's features larger`);
    expect(() => checkRunLimits(model, resolveConfig({ terrainSamples: deeper - 1 }), { limits })).not.toThrow();
  });
});
