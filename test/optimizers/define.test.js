// An optimizer's entry states only where it differs from most (lib/optimizers/define.js),
// and an entry the registry could not read is refused as its module loads, naming the field.
import { describe, it, expect } from 'vitest';
import { defineOptimizer } from '../../lib/optimizers/define.js';
import { OPTIMIZERS } from '../../lib/optimizers/index.js';

const settings = { defaults: {}, rules: {} };
const declared = () => ({
  name: 'walker', label: 'a walker', settingsKey: 'walker', description: 'd', settings,
  resolveSettings: (s) => s ?? {}, population: 'p', populationKey: 'populationSize',
  stateSize: () => ({ numbers: 0, individuals: 1, why: 'one', path: 'populationSize' }), create: () => null,
});

describe('defineOptimizer', () => {
  it("fills in what most optimizers share: states tagged with its name, no archive, its state's count, the run's population", () => {
    const entry = defineOptimizer(declared());
    expect(entry).toMatchObject({ stateTag: 'walker', archive: false });
    expect(entry.evaluationsOf({ evaluations: 37 }, {})).toBe(37);
    expect(entry.largestPopulation({}, 4, 12)).toEqual({ size: 12, path: 'populationSize' });
    expect(Object.isFrozen(entry)).toBe(true);
  });

  it('keeps what an entry states instead, a null stateTag among them', () => {
    const entry = defineOptimizer({ ...declared(), stateTag: null, archive: true, evaluationsOf: () => 5 });
    expect([entry.stateTag, entry.archive, entry.evaluationsOf({ evaluations: 1 }, {})]).toEqual([null, true, 5]);
    // the registered ones: only the GA's states name no optimizer, and only MAP-Elites keeps an archive
    expect(Object.values(OPTIMIZERS).map((o) => [o.name, o.stateTag, o.archive]))
      .toEqual([['ga', null, false], ['cmaes', 'cmaes', false], ['map-elites', 'map-elites', true]]);
  });

  it('refuses an entry the registry could not read, naming the field', () => {
    const without = (key) => { const d = declared(); delete d[key]; return d; };
    expect(() => defineOptimizer(without('create'))).toThrow(new TypeError('optimizer "walker": create: expected function, found undefined'));
    expect(() => defineOptimizer({ ...declared(), stateTags: 'w' })).toThrow(/^optimizer "walker": unknown field "stateTags" \(known: name, /);
    expect(() => defineOptimizer({ ...declared(), label: '' })).toThrow('optimizer "walker": label: expected string, found an empty string');
    expect(() => defineOptimizer({ ...declared(), archive: 'yes' })).toThrow('optimizer "walker": archive: expected boolean, found string');
    expect(() => defineOptimizer({ ...declared(), settingsKey: undefined })).toThrow('optimizer "walker": settingsKey: expected string or null, found undefined');
    expect(() => defineOptimizer(without('resolveSettings'))).toThrow('optimizer "walker": resolveSettings: expected a function, as it has a settingsKey');
    expect(() => defineOptimizer({ ...declared(), settingsKey: null })).toThrow('optimizer "walker": topLevelSettings: expected its top-level settings, as its settingsKey is null');
    expect(() => defineOptimizer({ ...declared(), settings: { defaults: {} } })).toThrow('optimizer "walker": settings: expected { defaults, rules }');
  });
});
