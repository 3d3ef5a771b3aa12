// The registries are the one place a kind is declared: every schema that
// lists kinds must list every registry's names, and every kind's settings
// must be the schema's, so that a run of a new kind that evolves also
// replays and resumes (its elite.json and checkpoint.json pass their schemas).
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { registryDescriptors, settingOwner } from '../../lib/run/registries.js';
import { OPTIMIZERS } from '../../lib/optimizers/index.js';
import { CONTROLLERS } from '../../lib/controllers/index.js';
import { PROFILES, LEGACY_PROFILES } from '../../lib/fitness/index.js';
import { TASKS } from '../../lib/fitness/tasks.js';
import { TERRAIN_KINDS, GENERATORS } from '../../lib/terrain/index.js';
import { resolveConfig } from '../../lib/run/config.js';

const schema = (name) => JSON.parse(readFileSync(fileURLToPath(new URL(`../../schemas/${name}.schema.json`, import.meta.url)), 'utf8'));
const config = schema('config');
const terrainOf = (kind) => schema('skeleton').properties.world.properties.terrain.allOf.find((b) => b.if.properties.kind.const === kind);

describe('every registry name is in every schema that lists kinds', () => {
  it.each([
    ['config.optimizer', config.properties.optimizer.enum, Object.keys(OPTIMIZERS)],
    ['config.controller', config.properties.controller.enum, Object.keys(CONTROLLERS)],
    ['config.task', config.properties.task.enum, Object.keys(TASKS)],
    ['config.fitness (by name)', config.properties.fitness.oneOf[0].enum, [...Object.keys(PROFILES), ...Object.keys(LEGACY_PROFILES)]],
    ['elite.controller.kind', schema('elite').properties.controller.properties.kind.enum, Object.keys(CONTROLLERS)],
    ['checkpoint.state.optimizer', schema('checkpoint').properties.state.properties.optimizer.enum, Object.values(OPTIMIZERS).map((o) => o.stateTag).filter(Boolean)],
    ['skeleton world.terrain.kind', schema('skeleton').properties.world.properties.terrain.properties.kind.enum, TERRAIN_KINDS],
  ])('%s', (_, listed, names) => {
    expect(listed).toEqual(names);
  });

  it('every terrain kind has its block in the skeleton schema, naming each of its sizes', () => {
    for (const kind of TERRAIN_KINDS) {
      const block = terrainOf(kind);
      expect(block, kind).toBeDefined();
      for (const k of Object.keys(GENERATORS[kind]?.DEFAULTS ?? {})) expect(block.then.properties, `${kind}.${k}`).toHaveProperty(k);
    }
  });
});

describe('every kind\'s settings', () => {
  const kinds = Object.values(registryDescriptors()).flat().filter((k) => k.settingsKey);

  it.each(kinds.map((k) => [k.settingsKey, k]))('config.%s: the schema holds exactly the kind\'s settings, each with its rule\'s spec', (key, kind) => {
    expect(config.properties[key].additionalProperties).toBe(false);
    expect(config.properties[key].properties).toEqual(kind.settings);
  });

  it('every setting has its help, and every default passes its own rule', () => {
    for (const [name, rules, defaults] of [
      ...Object.values(OPTIMIZERS).map((o) => [o.name, o.settings.rules, o.settings.defaults]),
      ...Object.values(CONTROLLERS).map((c) => [c.name, c.rules, c.defaults]),
      ...Object.values(PROFILES).filter((p) => p.settings).map((p) => [p.name, p.settings.rules, p.settings.defaults]),
    ]) {
      for (const [k, rule] of Object.entries(rules)) {
        expect(rule.spec?.description, `${name}.${k}`).toMatch(/\S/);
        if (defaults[k] !== undefined) expect(rule(defaults[k]), `${name}.${k}`).toBe(null);
      }
    }
  });

  it('every kind with settings resolves with its defaults filled in under its key', () => {
    for (const kind of registryDescriptors().controllers.filter((c) => c.settingsKey)) {
      const resolved = resolveConfig({ controller: kind.name });
      expect(Object.keys(resolved[kind.settingsKey]).sort()).toEqual(Object.keys(kind.settings).sort());
    }
  });

  it('the listing is plain data: labels for every kind, JSON safe', () => {
    const all = registryDescriptors();
    expect(JSON.parse(JSON.stringify(all))).toEqual(all);
    for (const k of Object.values(all).flat()) expect(k.label, k.name).toMatch(/\S/);
  });

  it("says which kind owns a setting, so that a form shows it with that kind's choice alone", () => {
    expect(settingOwner('mutationRate')).toEqual({ key: 'optimizer', value: 'ga' });
    expect(settingOwner('selection')).toEqual({ key: 'optimizer', value: 'ga' });
    expect(settingOwner('cmaes.sigma0')).toEqual({ key: 'optimizer', value: 'cmaes' });
    expect(settingOwner('locomotion.froude')).toEqual({ key: 'fitness', value: 'locomotion' });
    expect(settingOwner('cpg.servoGain')).toEqual({ key: 'controller', value: 'cpg' });
    // a run's own options belong to no kind
    for (const key of ['populationSize', 'seed', 'generations', 'cmaes']) expect(settingOwner(key), key).toBeNull();
    // every kind's every setting has its owner
    for (const [registry, chosenBy] of [['optimizers', 'optimizer'], ['controllers', 'controller'], ['fitness', 'fitness']]) {
      for (const kind of registryDescriptors()[registry]) {
        for (const k of Object.keys(kind.settings)) expect(settingOwner(kind.settingsKey ? `${kind.settingsKey}.${k}` : k)).toEqual({ key: chosenBy, value: kind.name });
      }
    }
  });
});
