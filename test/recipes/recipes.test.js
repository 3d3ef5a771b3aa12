// Recipes (lib/recipes/): named settings that fill what a run leaves out,
// applied once where a config is resolved, recorded as information only.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { RECIPES, RECIPE_NAMES, resolveRecipe, recipeSettings, applyRecipe } from '../../lib/recipes/index.js';
import { resolveConfig, DEFAULT_CONFIG } from '../../lib/run/config.js';
import { loadPreset, findLegs, prepareRun, runEvolution, readEliteFile, readCheckpoint, validateFile, replayEliteFile } from '../../lib/internals.js';
import { parseConfigDocument } from '../../lib/node/documents/config-file.js';
import { recordedConfig } from '../../lib/run/versions.js';

const human = loadPreset('human');
const err = (f) => { try { f(); } catch (e) { return String(e); } return null; };
/** A resolved config as a file holds it (plain JSON, no longer marked resolved). */
const asRecorded = (c) => JSON.parse(JSON.stringify(c));

describe('the recipes', () => {
  it('offer walk, reach, explore, jump and climb, each labelled and described, and no run (no controller reaches a running speed)', () => {
    expect(RECIPE_NAMES).toEqual(['walk', 'reach', 'explore', 'jump', 'climb']);
    expect(RECIPE_NAMES).not.toContain('run');
    for (const r of Object.values(RECIPES)) {
      expect(r.description.length).toBeGreaterThan(20);
      // a picker's words: a short label, and one plain line that names no setting
      expect(r.label.length).toBeLessThanOrEqual(20);
      expect(r.summary).not.toMatch(/\n|CMA-ES|MAP-Elites|GA\b|profile|controller|evaluations/);
      // every setting a recipe sets is a run setting, so a run of it resolves
      expect(() => resolveConfig({ recipe: r.name }, { model: human })).not.toThrow();
    }
  });

  it('reach is the defaults: the same config to the bit, with only the recipe recorded; no recipe records none', () => {
    const { fromRecipe, ...rest } = resolveConfig({ recipe: 'reach' });
    expect(fromRecipe).toBe('reach');
    expect(JSON.stringify(rest)).toBe(JSON.stringify(resolveConfig({})));
    expect(resolveConfig({})).not.toHaveProperty('fromRecipe');
    expect(RECIPES.reach.settings).toEqual({});
  });

  it("walk is bench/locomotion.js's --controller auto: simbicon on two or more legs, cpg on fewer", () => {
    for (const name of ['human', 'spider', 'mudfish', 'snake', 'strider', 'chain']) {
      const model = loadPreset(name);
      const controller = findLegs(model).legs.length >= 2 ? 'simbicon' : 'cpg';
      const bench = resolveConfig({ seed: 3, optimizer: 'cmaes', controller, fitness: 'locomotion', evaluations: 6000 });
      const { fromRecipe, ...walk } = resolveConfig({ recipe: 'walk', seed: 3 }, { model });
      expect(fromRecipe).toBe('walk');
      expect(walk, name).toEqual({ ...bench });
    }
    expect(recipeSettings('walk', human).controller).toBe('simbicon');
    expect(recipeSettings('walk', loadPreset('snake')).controller).toBe('cpg');
    expect(recipeSettings('walk')).not.toHaveProperty('controller');
  });

  it("is defaults only: the user's settings win", () => {
    const c = resolveConfig({ recipe: 'walk', controller: 'cpg', evaluations: 40, locomotion: { seconds: 4 } }, { model: human });
    expect(c).toMatchObject({ fitness: 'locomotion', optimizer: 'cmaes', controller: 'cpg', evaluations: 40, generations: 40, locomotion: { seconds: 4 } });
    // a generation limit given with the recipe's budget: both bind
    expect(resolveConfig({ recipe: 'walk', generations: 3 }, { model: human })).toMatchObject({ evaluations: 6000, generations: 3 });
    expect(applyRecipe({ recipe: 'walk', fitness: 'natural', controller: 'cpg' })).toEqual({ fitness: 'natural', controller: 'cpg', optimizer: 'cmaes', evaluations: 6000, fromRecipe: 'walk' });
    // options without a recipe are taken as they are
    const plain = { seed: 1 };
    expect(applyRecipe(plain)).toBe(plain);
  });

  it('records its name as fromRecipe, which a resolved config read back from a file never applies again', () => {
    const walk = resolveConfig({ recipe: 'walk', evaluations: 40 }, { model: human });
    expect(walk).not.toHaveProperty('recipe');
    // as a file holds it: the same config, and no creature needed
    expect(resolveConfig(asRecorded(walk))).toEqual(walk);
    // a recorded walk config without the recipe's fitness or budget keeps its own: nothing is filled in from the recipe
    const { evaluations, ...withoutBudget } = asRecorded(resolveConfig({ recipe: 'walk', generations: 5 }, { model: human }));
    expect(evaluations).toBe(6000);
    const again = resolveConfig(withoutBudget);
    expect(again.evaluations).toBeUndefined();
    expect(again.fromRecipe).toBe('walk');
  });

  it('refuses a bad recipe in one line naming it, with the nearest name', () => {
    expect(err(() => resolveConfig({ recipe: 'walkk' }, { file: 'c.json' }))).toBe('c.json: recipe: unknown recipe "walkk" (did you mean "walk"? recipes: walk, reach, explore, jump, climb)');
    expect(err(() => resolveConfig({ recipe: 'run' }))).toBe('recipe: unknown recipe "run" (recipes: walk, reach, explore, jump, climb)');
    expect(err(() => resolveConfig({ recipe: 7 }))).toBe('recipe: unknown recipe 7 (recipes: walk, reach, explore, jump, climb)');
    expect(err(() => resolveRecipe('x'.repeat(500)))).toMatch(/^recipe: unknown recipe "x{40}… \(recipes: /);
    expect(err(() => resolveConfig({ recipe: 'walk' }))).toBe('recipe: the walk recipe picks the controller from the creature (simbicon on two or more legs, else cpg): give the creature, or the controller');
    expect(err(() => resolveConfig({ recipe: 'walk', fromRecipe: 'walk', controller: 'cpg' }))).toBe('fromRecipe: records the recipe a resolved config came from: give "recipe" alone');
    expect(err(() => resolveConfig({ fromRecipe: '' }))).toBe('fromRecipe: expected a recipe\'s name (at most 1000 characters), found ""');
    // a recorded name need not be a recipe of today's: a file keeps validating after its recipe is gone
    expect(resolveConfig({ fromRecipe: 'sprint' }).fromRecipe).toBe('sprint');
  });

  it('in a settings file is checked before the creature is known, and the run picks from the creature', async () => {
    expect(parseConfigDocument({ recipe: 'walk', seed: 2 }, { file: 's.json' })).toEqual({ recipe: 'walk', seed: 2 });
    expect(err(() => parseConfigDocument({ recipe: 'wallk' }, { file: 's.json' }))).toMatch(/^s\.json: recipe: unknown recipe "wallk" \(did you mean "walk"\?/);
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-recipe-'));
    const run = await prepareRun({ preset: 'snake', config: { recipe: 'walk' }, outDir: join(dir, 'snake') });
    expect(run.config).toMatchObject({ controller: 'cpg', fitness: 'locomotion', fromRecipe: 'walk' });
  });

  it('climb puts a creature drawn on flat ground on stairs, unless the run names a ground', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-recipe-'));
    const climb = await prepareRun({ preset: 'human', config: { recipe: 'climb' }, outDir: join(dir, 'a') });
    expect(climb.model.world.terrain.kind).toBe('stairs');
    expect(climb.config).toMatchObject({ task: 'climb', optimizer: 'cmaes', evaluations: 2000 });
    const seeded = await prepareRun({ preset: 'human', terrain: { seed: 4 }, config: { recipe: 'climb' }, outDir: join(dir, 'b') });
    expect(seeded.model.world.terrain).toMatchObject({ kind: 'stairs', seed: 4 });
    const own = await prepareRun({ preset: 'human', terrain: { kind: 'course' }, config: { recipe: 'climb' }, outDir: join(dir, 'c') });
    expect(own.model.world.terrain.kind).toBe('course');
    const walk = await prepareRun({ preset: 'human', config: { recipe: 'walk' }, outDir: join(dir, 'd') });
    expect(walk.model.world.terrain.kind).toBe('flat');
  });

  it("writes files that validate and replay exactly, the recipe recorded in every one's config", async () => {
    const dir = join(mkdtempSync(join(tmpdir(), 'skelevo-recipe-')), 'run');
    // the walk recipe's settings, its budget cut for a test
    const run = await prepareRun({ preset: 'human', config: { recipe: 'walk', evaluations: 24, locomotion: { seconds: 2 } }, outDir: dir });
    const result = await runEvolution({ run, workers: 1 });
    const config = JSON.parse(readFileSync(join(dir, 'config.json'), 'utf8'));
    expect(config.config).toMatchObject({ fromRecipe: 'walk', controller: 'simbicon', optimizer: 'cmaes', fitness: 'locomotion', evaluations: 24 });
    for (const f of ['elite.json', 'checkpoint.json', 'config.json']) expect(() => validateFile(join(dir, f)), f).not.toThrow();
    const elite = readEliteFile(join(dir, 'elite.json'));
    expect(elite.config.fromRecipe).toBe('walk');
    expect(readCheckpoint(dir).config.fromRecipe).toBe('walk');
    expect(recordedConfig(elite.config, 'elite', 4)).not.toHaveProperty('recipe');
    expect(result.elite.fitness.total).toBe(JSON.parse(readFileSync(join(dir, 'elite.json'), 'utf8')).fitness.total);
    // a check: a replay that differs from the recording throws
    const replay = await replayEliteFile(join(dir, 'elite.json'));
    expect(replay.matches).toBe(true);
    expect(replay.result.fitness.total).toBe(result.elite.fitness.total);
    expect(DEFAULT_CONFIG).not.toHaveProperty('fromRecipe');
    // a resume keeps the run's own settings, its recorded recipe among them, and takes no recipe
    const resumed = await prepareRun({ resume: true, outDir: dir, config: { evaluations: 48 } });
    expect(resumed.config).toMatchObject({ fromRecipe: 'walk', controller: 'simbicon', evaluations: 48 });
    await expect(prepareRun({ resume: true, outDir: dir, config: { recipe: 'jump' } })).rejects.toThrow(/^cannot be changed on resume/);
  });
});
