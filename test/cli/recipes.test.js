// skelevo evolve --recipe: the registry's names in the help, a typo refused
// in one line naming the flag, and a recipe's settings under the flags and
// the settings file a user gives with it.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { RECIPES, configFromFlags } from '../../lib/internals.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const skelevo = (args, cwd) => {
  const r = spawnSync(process.execPath, [BIN, ...args], { cwd, encoding: 'utf8' });
  return { code: r.status, out: r.stdout, err: r.stderr };
};

describe('skelevo evolve --recipe', () => {
  it("lists the registry's recipes in its help, each with what it does", () => {
    const help = skelevo(['evolve', '--help']).out.replace(/\s+/g, ' ');
    for (const r of Object.values(RECIPES)) expect(help).toContain(`${r.name}: ${r.description}`);
  });

  it('refuses a misspelt recipe in one line naming the flag, with the nearest name, exit 2', () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-recipe-cli-'));
    const r = skelevo(['evolve', '--recipe', 'wak', '--preset', 'human'], dir);
    expect(r.code).toBe(2);
    expect(r.err).toBe('skelevo: --recipe: unknown recipe "wak" (did you mean "walk"? recipes: walk, reach, explore, jump, climb)\n');
    expect(r.out).toBe('');
    writeFileSync(join(dir, 's.json'), JSON.stringify({ recipe: 'jumpp' }));
    const file = skelevo(['evolve', '--config', 's.json'], dir);
    expect(file.code).toBe(2);
    expect(file.err).toBe('skelevo: s.json: recipe: unknown recipe "jumpp" (did you mean "jump"? recipes: walk, reach, explore, jump, climb)\n');
  });

  it("runs a recipe's settings under the flags given with it, and records the recipe", () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-recipe-cli-'));
    const r = skelevo(['evolve', '--recipe', 'walk', '--preset', 'human', '--evaluations', '24', '--seconds', '2', '--workers', '1', '--out', 'run'], dir);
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
    const f = skelevo(['evolve', '--config', 's.json', '--preset', 'human', '--evaluations', '12', '--seconds', '1', '--workers', '1', '--out', 'file', '--quiet'], dir);
    expect(f.code).toBe(0);
    expect(JSON.parse(readFileSync(join(dir, 'file', 'config.json'), 'utf8')).config).toMatchObject({ fromRecipe: 'walk', controller: 'cpg', evaluations: 12 });
  });
});
