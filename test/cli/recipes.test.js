// skelevo evolve --recipe: the registry's names in the help, a typo refused
// in one line naming the flag, and a recipe's settings under the flags and
// the settings file a user gives with it.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { RECIPES, configFromFlags } from '../../lib/internals.js';
import { runSkelevo } from '../support/cli.js';

const skelevo = async (args, cwd) => {
  const r = await runSkelevo(args, cwd);
  return { code: r.status, out: r.stdout, err: r.stderr };
};

describe('skelevo evolve --recipe', () => {
  it("lists the registry's recipes in its help, each with what it does", async () => {
    const help = (await skelevo(['evolve', '--help'])).out.replace(/\s+/g, ' ');
    for (const r of Object.values(RECIPES)) expect(help).toContain(`${r.name}: ${r.description}`);
  });

  it('refuses a misspelt recipe in one line naming the flag, with the nearest name, exit 2', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-recipe-cli-'));
    const r = await skelevo(['evolve', '--recipe', 'wak', '--preset', 'human'], dir);
    expect(r.code).toBe(2);
    expect(r.err).toBe('skelevo: --recipe: unknown recipe "wak" (did you mean "walk"? recipes: walk, reach, explore, jump, climb)\n');
    expect(r.out).toBe('');
    writeFileSync(join(dir, 's.json'), JSON.stringify({ recipe: 'jumpp' }));
    const file = await skelevo(['evolve', '--config', 's.json'], dir);
    expect(file.code).toBe(2);
    expect(file.err).toBe('skelevo: s.json: recipe: unknown recipe "jumpp" (did you mean "jump"? recipes: walk, reach, explore, jump, climb)\n');
  });

  it("runs a recipe's settings under the flags given with it, and records the recipe", async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-recipe-cli-'));
    const r = await skelevo(['evolve', '--recipe', 'walk', '--preset', 'human', '--evaluations', '24', '--seconds', '2', '--workers', '1', '--out', 'run'], dir);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(/^evolving human \(\d+ joints, goal [\d.]+ m\), recipe walk, with cmaes and the simbicon controller /);
    const { config } = JSON.parse(readFileSync(join(dir, 'run', 'config.json'), 'utf8'));
    expect(config).toMatchObject({ fromRecipe: 'walk', fitness: 'locomotion', optimizer: 'cmaes', controller: 'simbicon', evaluations: 24, locomotion: { seconds: 2 } });
    expect(config).not.toHaveProperty('recipe');
    // --population sizes the recipe's optimizer, CMA-ES, as it would with --optimizer cmaes
    expect(configFromFlags({ recipe: 'walk', population: 30 })).toEqual({ recipe: 'walk', cmaes: { populationSize: 30 } });
    expect(configFromFlags({ population: 30 }, { recipe: 'walk' })).toEqual({ recipe: 'walk', cmaes: { populationSize: 30 } });
    expect(configFromFlags({ population: 30 }, { recipe: 'walk', optimizer: 'ga' })).toEqual({ recipe: 'walk', optimizer: 'ga', populationSize: 30 });
    // the file's settings over the recipe's, the flags over the file's
    writeFileSync(join(dir, 's.json'), JSON.stringify({ recipe: 'walk', controller: 'cpg', evaluations: 100 }));
    const f = await skelevo(['evolve', '--config', 's.json', '--preset', 'human', '--evaluations', '12', '--seconds', '1', '--workers', '1', '--out', 'file', '--quiet'], dir);
    expect(f.code).toBe(0);
    expect(JSON.parse(readFileSync(join(dir, 'file', 'config.json'), 'utf8')).config).toMatchObject({ fromRecipe: 'walk', controller: 'cpg', evaluations: 12 });
  });
});
