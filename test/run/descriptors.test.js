// The behaviour measures a run's MAP-Elites archive may name (gait, body,
// main-thread and controller measures) and the hook that computes them.
import { describe, it, expect } from 'vitest';
import { resolveDescriptorSpec, createDescriber, MEASURES, DEFAULT_DESCRIPTOR } from '../../lib/run/descriptors.js';
import { genesFor } from '../../lib/controllers/open-loop/genes.js';
import { resolveConfig } from '../../lib/run/config.js';

describe("a run's descriptor spec and hook", () => {
  it('fills ranges from the measures, and names the bad field', () => {
    expect(resolveDescriptorSpec({ names: ['time', 'progress'], bins: [3, 4] })).toEqual({ names: ['time', 'progress'], ranges: [[0, 1], [0, 1]], bins: [3, 4] });
    const err = (s) => { try { resolveDescriptorSpec(s, { prefix: 'mapElites.descriptor' }); } catch (e) { return String(e); } return null; };
    expect(err({ names: ['speed'], bins: [3] })).toBe('mapElites.descriptor.names[0]: unknown measure "speed" (known: upright, contact, tilt, legRatio, massRatio, time, progress, drive)');
    expect(err({ names: ['time'], bins: [3, 3] })).toBe('mapElites.descriptor.bins: expected 1 bin counts, one per name');
    expect(err({ names: ['time'], bins: [0] })).toBe('mapElites.descriptor.bins[0]: expected an integer in [1, 10000], found 0');
    expect(err({ names: ['time'], ranges: [[1, 0]], bins: [3] })).toBe('mapElites.descriptor.ranges[0]: expected [low, high] with low < high, found [1,0]');
    expect(err({ names: ['time'], bins: [3], cells: 3 })).toBe('mapElites.descriptor.cells: unknown option (known: names, ranges, bins)');
    expect(err({ names: ['time', 'drive'], bins: [2000, 2000] })).toMatch(/expected at most 1000000 cells in all, found 4000000/);
  });

  it("takes gait measures from the simulation's descriptor and computes the main-thread measures here", () => {
    const spec = resolveDescriptorSpec({ names: ['upright', 'time', 'drive'], bins: [2, 2, 2] });
    const describe = createDescriber(spec, { maxSteps: 1200, fitnessWeights: { goal: 100000 } });
    const c = genesFor(2).map(() => 0);
    c[3] = 10; c[4] = 30; // joint 0 drives 10 of every 40 steps
    c[10] = 0; c[11] = 0; // joint 1 never rests nor drives: counted as half
    const r = { fitness: { total: 1, distance: 50000 }, steps: 300, goalReached: false, headTouched: false };
    // the simulation fills its gait measures and leaves NaN for the others
    expect(describe(c, { ...r, descriptor: [0.7, NaN, NaN] })).toEqual([0.7, 0.25, (0.25 + 0.5) / 2]);
    // without the simulation's descriptor a gait measure is unknown: the archive leaves the individual out
    expect(describe(c, r)).toEqual([NaN, 0.25, (0.25 + 0.5) / 2]);
    expect(MEASURES.progress.measure(c, r, { maxSteps: 1200, fitnessWeights: { goal: 100000 } })).toBe(0.5);
  });

  it('defaults to how much of the time the creature stays up against how far its torso turns', () => {
    expect(DEFAULT_DESCRIPTOR).toEqual({ names: ['upright', 'tilt'], ranges: [[0, 1], [0, 1]], bins: [10, 10] });
  });
});

describe("a run's MAP-Elites settings", () => {
  it('default to the default behaviour space, and refuse a name the run cannot measure', () => {
    expect(resolveConfig({ optimizer: 'map-elites' }).mapElites).toEqual({ descriptor: DEFAULT_DESCRIPTOR, initialEvaluations: 100, isoSigma: 0.05, lineSigma: 0.2 });
    expect(Object.keys(resolveConfig({ optimizer: 'map-elites', mapElites: { isoSigma: 0.1 } }).mapElites)).toEqual(['descriptor', 'initialEvaluations', 'isoSigma', 'lineSigma']);
    expect(() => resolveConfig({ optimizer: 'map-elites', mapElites: { descriptor: { names: ['x'], bins: [2] } } }))
      .toThrow(expect.objectContaining({ path: 'mapElites.descriptor.names[0]' }));
  });
});
