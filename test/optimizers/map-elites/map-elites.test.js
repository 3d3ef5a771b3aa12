// MAP-Elites' parts on their own: the grid archive (cells, replacement,
// coverage, QD-score), the iso+line emitter, the scheduler, the descriptor
// spec's shape, then the optimizer that joins them. What the run's measures
// are is tested with the run (test/run/descriptors.test.js).
import { describe, it, expect } from 'vitest';
import { createGridArchive } from '../../../lib/optimizers/map-elites/archive.js';
import { createIsoLineEmitter, randomGenotypes } from '../../../lib/optimizers/map-elites/emitters.js';
import { createScheduler } from '../../../lib/optimizers/map-elites/scheduler.js';
import { checkDescriptorSpec } from '../../../lib/optimizers/map-elites/descriptor-spec.js';
import { createMapElites, resolveMapElitesSettings } from '../../../lib/optimizers/map-elites/map-elites.js';
import { genesFor } from '../../../lib/controllers/open-loop/genes.js';
import { createRandom } from '../../../lib/support/random.js';

const spec = { names: ['time', 'drive'], ranges: [[0, 1], [0, 1]], bins: [4, 5] };
const entry = (descriptor, score, extra = {}) => ({ descriptor, score, chromosome: [0], genotype: [0], generation: 0, ...extra });

describe('grid archive', () => {
  it('numbers cells row-major (the last dimension fastest) and puts values beyond a range in its edge cells', () => {
    const a = createGridArchive(spec);
    expect(a.cellCount).toBe(20);
    expect(a.indexOf([0, 0])).toBe(0);
    expect(a.indexOf([0, 0.99])).toBe(4);
    expect(a.indexOf([0.26, 0])).toBe(5);
    expect(a.indexOf([1, 1])).toBe(19); // the upper end belongs to the last cell
    expect(a.indexOf([-3, 7])).toBe(4);
    expect(a.binsOf(13)).toEqual([2, 3]);
    expect(a.indexOf([NaN, 0.5])).toBe(-1);
    expect(a.indexOf([0.5])).toBe(-1);
  });

  it('keeps the best of each cell: a higher score replaces, an equal or lower one does not', () => {
    const a = createGridArchive(spec);
    expect(a.add(entry([0.1, 0.1], 5)).status).toBe('new');
    expect(a.add(entry([0.12, 0.15], 5, { generation: 1 })).status).toBe('rejected');
    expect(a.get(0).generation).toBe(0);
    expect(a.add(entry([0.2, 0.05], 7)).status).toBe('improved');
    expect(a.get(0).score).toBe(7);
    expect(a.get(0).descriptor).toEqual([0.2, 0.05]); // the measured behaviour, not the cell's centre
    expect(a.add(entry([NaN, 0], 100)).status).toBe('rejected');
    expect(a.size).toBe(1);
  });

  it('reports coverage and a QD-score offset below every score', () => {
    const a = createGridArchive(spec);
    a.add(entry([0.1, 0.1], -10));
    a.add(entry([0.9, 0.9], 30));
    expect(a.coverage).toBe(2 / 20);
    expect(a.qdScore(-100)).toBe(90 + 130);
    expect(a.entries().map((c) => c.index)).toEqual([0, 19]);
  });

  it('restores from its state and samples filled cells uniformly', () => {
    const a = createGridArchive(spec);
    for (let k = 0; k < 20; k++) a.add(entry([k / 20, (k % 5) / 5], k));
    const b = createGridArchive(spec, { state: JSON.parse(JSON.stringify(a.getState())) });
    expect(b.entries()).toEqual(a.entries());
    const counts = new Map();
    const r = createRandom(1);
    for (const c of b.sample(4000, r)) counts.set(c.index, (counts.get(c.index) ?? 0) + 1);
    expect(counts.size).toBe(b.size);
    for (const n of counts.values()) expect(n).toBeGreaterThan(4000 / b.size / 2);
  });
});

describe('iso+line emitter and scheduler', () => {
  it('samples uniformly while the archive is empty, then children of archived elites inside the box', () => {
    const a = createGridArchive(spec);
    const e = createIsoLineEmitter({ dimension: 3, isoSigma: 0.05, lineSigma: 0.2 });
    const r = createRandom(2);
    const first = e.ask(a, 5, r);
    expect(first).toHaveLength(5);
    a.add(entry([0.1, 0.1], 1, { genotype: [1, 1, 1] }));
    a.add(entry([0.9, 0.9], 2, { genotype: [9, 9, 9] }));
    const children = e.ask(a, 200, r);
    for (const c of children) for (const v of c) { expect(v).toBeGreaterThanOrEqual(0); expect(v).toBeLessThanOrEqual(10); }
    // the line part spreads children along (1,1,1)–(9,9,9), the iso part around it
    const spread = (i) => Math.max(...children.map((c) => c[i])) - Math.min(...children.map((c) => c[i]));
    expect(spread(0)).toBeGreaterThan(3);
    expect(randomGenotypes(3, 2, createRandom(1))).toEqual(randomGenotypes(3, 2, createRandom(1)));
  });

  it('splits a batch between emitters and offers the results to the archive in order', () => {
    const a = createGridArchive(spec);
    const fixed = (v) => ({ name: 'fixed', ask: (_, count) => Array.from({ length: count }, () => [v]) });
    const s = createScheduler({ archive: a, emitters: [fixed(1), fixed(2)] });
    const { genotypes, emitter } = s.ask(5, createRandom(1));
    expect(genotypes).toEqual([[1], [1], [1], [2], [2]]);
    expect(emitter).toEqual([0, 0, 0, 1, 1]);
    const st = s.tell([entry([0.1, 0.1], 1), null, entry([0.1, 0.1], 1), entry([0.1, 0.1], 2)]);
    expect(st.map((x) => x.status)).toEqual(['new', 'rejected', 'rejected', 'improved']);
  });
});

describe('descriptor spec (its shape only: what a name measures is the caller\'s)', () => {
  it('takes any names with their ranges, and without a catalogue of measures requires the ranges', () => {
    expect(checkDescriptorSpec({ names: ['speed', 'lean'], ranges: [[0, 2], [-1, 1]], bins: [3, 4] }))
      .toEqual({ names: ['speed', 'lean'], ranges: [[0, 2], [-1, 1]], bins: [3, 4] });
    const err = (s, o) => { try { checkDescriptorSpec(s, { prefix: 'settings.descriptor', ...o }); } catch (e) { return String(e); } return null; };
    expect(err({ names: ['speed'], bins: [3] })).toBe('settings.descriptor.ranges: expected 1 ranges, one per name');
    expect(err({ names: [7], ranges: [[0, 1]], bins: [3] })).toBe('settings.descriptor.names[0]: expected a measure name, found 7');
    expect(err({ names: ['speed'], ranges: [[0, 1]], bins: [0] })).toBe('settings.descriptor.bins[0]: expected an integer in [1, 10000], found 0');
    expect(err({ names: ['a', 'b'], ranges: [[0, 1], [0, 1]], bins: [2000, 2000] })).toMatch(/expected at most 1000000 cells in all, found 4000000/);
  });

  it('checks names against a catalogue when given one, and fills the ranges left out from it', () => {
    const measures = { speed: { range: [0, 5] }, lean: { range: [-1, 1] } };
    expect(checkDescriptorSpec({ names: ['lean'], bins: [2] }, { measures })).toEqual({ names: ['lean'], ranges: [[-1, 1]], bins: [2] });
    expect(() => checkDescriptorSpec({ names: ['time'], bins: [2] }, { measures, prefix: 'd' }))
      .toThrow(expect.objectContaining({ path: 'd.names[0]', message: 'unknown measure "time" (known: speed, lean)' }));
  });
});

describe('MAP-Elites', () => {
  const genes = genesFor(2);
  const score = (c) => -c.reduce((a, v, i) => a + ((v - (genes[i].min + genes[i].max) / 2) / (genes[i].max - genes[i].min)) ** 2, 0);
  const make = (o = {}) => createMapElites({
    genes, batchSize: 10, qdOffset: -100, describe: (c) => [c[0] / 3, c[7] / 3],
    settings: { descriptor: { names: ['time', 'drive'], ranges: [[0, 1], [0, 1]], bins: [5, 5] }, initialEvaluations: 30 }, ...o,
  });
  const results = (cs) => cs.map((c) => ({ fitness: { total: score(c) }, steps: 1, goalReached: false, headTouched: false }));

  it('starts with random individuals, then fills the archive with children; coverage and QD-score only grow', () => {
    const me = make();
    let last = { coverage: 0, qdScore: 0 };
    for (let g = 0; g < 30; g++) {
      const cs = me.ask();
      expect(cs).toHaveLength(10);
      const { report } = me.tell(cs.map(score), results(cs));
      expect(report.coverage).toBeGreaterThanOrEqual(last.coverage);
      expect(report.qdScore).toBeGreaterThanOrEqual(last.qdScore);
      last = report;
    }
    expect(last.coverage).toBeGreaterThan(0.9);
    expect(last.cells).toBe(me.archive.size);
  });

  it('never archives a failed evaluation, but it can still be the best individual told', () => {
    const me = make();
    const cs = me.ask();
    const rs = results(cs).map((r) => ({ ...r, failed: 'physics-explosion' }));
    me.tell(cs.map(() => -1), rs);
    expect(me.archive.size).toBe(0);
    expect(me.elites).toHaveLength(1);
  });

  it('resolves its settings with defaults, its behaviour space the problem\'s, and refuses unknown ones', () => {
    const space = { names: ['speed'], ranges: [[0, 1]], bins: [4] };
    expect(resolveMapElitesSettings({}, {}, { descriptor: space })).toEqual({ descriptor: space, initialEvaluations: 100, isoSigma: 0.05, lineSigma: 0.2 });
    // the descriptor first, in the order every config.json recorded
    expect(Object.keys(resolveMapElitesSettings({ lineSigma: 0.1, descriptor: space }))).toEqual(['descriptor', 'initialEvaluations', 'isoSigma', 'lineSigma']);
    expect(() => resolveMapElitesSettings({})).toThrow(expect.objectContaining({ path: 'descriptor', message: 'required option is missing' }));
    expect(() => resolveMapElitesSettings({ sigma: 1 }, { prefix: 'mapElites.' })).toThrow(expect.objectContaining({ path: 'mapElites.sigma' }));
  });
});
