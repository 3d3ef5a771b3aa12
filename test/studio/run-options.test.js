// The Evolve form's fields (studio/run-options.js), in Node: the module
// touches the page only when it renders or reads a form, so its list of
// fields, and the words and bounds it takes from the registries, are
// checked here against the library itself.
import { describe, it, expect } from 'vitest';
import { registryDescriptors, OPTIMIZERS, DEFAULT_CONFIG, resolveConfig, limitsFor } from '../../lib/core-internals.js';
import { RUN_FIELDS, GROUPS, kindLabel, CHOICE_LABEL_MAX, populationWords, fieldOf, describeProblem, goalSetup } from '../../studio/run-options.js';
import { RECIPES } from '../../lib/internals.js';
import { loadPreset } from '../../lib/node/runs/presets.js';

const KINDS = registryDescriptors();
const field = (key) => RUN_FIELDS.find((f) => f.key === key);
const values = (key) => field(key).choices.map((c) => c.value);

describe("a kind's words in a select", () => {
  it("is its label when that writes out its name, else its name with the label beside it, else its name alone", () => {
    expect(kindLabel({ name: 'cmaes', label: 'CMA-ES' })).toBe('CMA-ES');
    expect(kindLabel({ name: 'ga', label: 'the GA' })).toBe('GA');
    expect(kindLabel({ name: 'jump', label: 'a jump' })).toBe('jump');
    expect(kindLabel({ name: 'cpg', label: 'a central pattern generator' })).toBe('cpg (a central pattern generator)');
    const long = 'x'.repeat(CHOICE_LABEL_MAX + 1);
    expect(kindLabel({ name: 'simbicon', label: long })).toBe('simbicon');
  });

  it('fits every built-in kind in a select', () => {
    for (const key of ['controller', 'optimizer', 'fitness', 'task', 'terrain']) {
      for (const c of field(key).choices) expect(c.label.length, `${key} ${c.value}`).toBeLessThanOrEqual(`${c.value} ()`.length + CHOICE_LABEL_MAX);
    }
  });
});

describe('the kinds the form offers', () => {
  const byRegistry = { controller: 'controllers', optimizer: 'optimizers', fitness: 'fitness', task: 'tasks' };

  it("are every registry's kinds, in its order, each saying on hover what its registry says it is", () => {
    for (const [key, registry] of Object.entries(byRegistry)) {
      expect(values(key)).toEqual(KINDS[registry].map((k) => k.name));
      for (const k of KINDS[registry]) {
        const choice = field(key).choices.find((c) => c.value === k.name);
        expect(choice.label).toBe(kindLabel(k));
        expect(choice.title).toContain(k.label);
        expect(choice.title).toContain(k.description);
        expect(field(key).title).toContain(`• ${k.name}: ${k.description}`);
      }
    }
  });

  it('offer the ground as drawn, then every terrain kind but the polyline, which only a drawing holds', () => {
    expect(values('terrain')).toEqual(['', ...KINDS.terrain.map((k) => k.name).filter((n) => n !== 'polyline')]);
    expect(field('terrain').choices[0].label).toBe('as drawn');
  });

  it("open on the library's defaults", () => {
    for (const key of Object.keys(byRegistry)) expect(field(key).value, key).toBe(DEFAULT_CONFIG[key]);
  });
});

describe("the settings the form asks for a kind's", () => {
  const setting = (registry, kind, key) => KINDS[registry].find((k) => k.name === kind).settings[key];

  it("take their default, bounds and words from the kind's registry entry", () => {
    for (const [key, registry, kind, name] of [['mutationRate', 'optimizers', 'ga', 'mutationRate'], ['elites', 'optimizers', 'ga', 'elites'], ['locomotion.seconds', 'fitness', 'locomotion', 'seconds']]) {
      const spec = setting(registry, kind, name);
      const f = field(key);
      expect({ value: f.value, min: f.min, max: f.max, title: f.title }, key).toEqual({ value: spec.default, min: spec.minimum, max: spec.maximum, title: spec.description });
    }
    expect(values('selection')).toEqual(setting('optimizers', 'ga', 'selection').enum);
    expect(field('selection').value).toBe(DEFAULT_CONFIG.selection);
  });

  it("ask for one Froude target above 0, within the profile's maximum", () => {
    const spec = setting('fitness', 'locomotion', 'froude');
    const number = spec.oneOf.find((s) => s.type === 'number');
    expect(field('locomotion.froude')).toMatchObject({ value: spec.default, max: number.maximum, title: spec.description });
    expect(field('locomotion.froude').min).toBeGreaterThan(number.exclusiveMinimum);
  });

  it("are shown only with their kind chosen", () => {
    for (const key of ['mutationRate', 'elites', 'selection']) expect(field(key).when).toEqual({ key: 'optimizer', value: 'ga' });
    for (const key of ['locomotion.seconds', 'locomotion.froude']) expect(field(key).when).toEqual({ key: 'fitness', value: 'locomotion' });
  });
});

describe('the form as a whole', () => {
  it('gives each field its own id and key, a group that exists (or the toolbar), and words for its label and hover', () => {
    expect(new Set(RUN_FIELDS.map((f) => f.id)).size).toBe(RUN_FIELDS.length);
    expect(new Set(RUN_FIELDS.map((f) => f.key)).size).toBe(RUN_FIELDS.length);
    for (const f of RUN_FIELDS) {
      expect(f.toolbar || Object.hasOwn(GROUPS, f.group), f.key).toBe(true);
      expect(f.label.length && f.title.length, f.key).toBeGreaterThan(0);
      if (f.when) expect(field(f.when.key), `${f.key}'s owner`).toBeDefined();
    }
  });

  it("opens on a config the studio's limits take: every default as the form shows it", () => {
    const shown = (f) => !f.when || [f.when.value].flat().includes(field(f.when.key).value);
    const config = {};
    for (const f of RUN_FIELDS) if (f.config !== false && f.omit !== f.value && !f.key.includes('.') && shown(f)) config[f.key] = f.value;
    expect(Object.keys(config)).toContain('generations');
    expect(() => resolveConfig(config, { limits: limitsFor('studio') })).not.toThrow();
  });

  it("says the population in each optimizer's own words (CMA-ES's λ)", () => {
    const f = field('populationSize');
    expect(populationWords('ga', f)).toEqual({ label: 'population', title: `under ${OPTIMIZERS.ga.label}: ${OPTIMIZERS.ga.population}` });
    expect(populationWords('cmaes', f).label).toBe(`population (${OPTIMIZERS.cmaes.population.split(' ')[0]})`);
    expect(populationWords('no-such-optimizer', f)).toEqual({ label: f.label, title: f.title });
  });

  it("puts a library message under the field's own label, whether the path is the config's or the server's", () => {
    expect(fieldOf('populationSize')).toBe(field('populationSize'));
    expect(fieldOf('options.terrainSeed')).toBe(field('terrainSeed'));
    expect(fieldOf('locomotion.froude')).toBe(field('locomotion.froude'));
    expect(describeProblem('mutationRate', 'expected a number in [0, 1]')).toEqual({ field: field('mutationRate'), message: 'mutation: expected a number in [0, 1]' });
    expect(describeProblem('maxSteps', 'too many')).toEqual({ field: undefined, message: 'too many' });
    expect(describeProblem(undefined, 'no path')).toEqual({ field: undefined, message: 'no path' });
  });

  it('says what the goal named asks and the setup it recommends, picking from the creature only once it is valid', () => {
    expect(goalSetup('walk', loadPreset('human').document)).toEqual({
      summary: RECIPES.walk.summary, setup: 'recommended for human: locomotion fitness, CMA-ES, the simbicon controller, 6,000 evaluations',
    });
    expect(goalSetup('walk', { bones: 'not yet' })?.setup).toBe('recommended for a valid creature: locomotion fitness, CMA-ES, 6,000 evaluations');
    for (const name of ['', 'no-such-goal', 'toString']) expect(goalSetup(name, undefined), name).toBeNull();
  });
});
