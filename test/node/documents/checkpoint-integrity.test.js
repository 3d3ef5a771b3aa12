// A run directory is data, checked before it is trusted: resume refuses an
// edited or damaged checkpoint or run file in one line, and rewrites nothing;
// it never runs code a file names. (resume.test.js kills and resumes runs
// for real; this file damages their directories.)
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync, readdirSync, cpSync, existsSync, appendFileSync, statSync, rmSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { runSkelevo as skelevo } from '../../support/cli.js';


/** Every file under dir with its hash: what "rewrites nothing" compares. */
function snapshot(dir) {
  const out = {};
  const walk = (at, rel) => {
    for (const d of readdirSync(at, { withFileTypes: true })) {
      if (d.isDirectory()) walk(join(at, d.name), `${rel}${d.name}/`);
      else out[`${rel}${d.name}`] = createHash('sha256').update(readFileSync(join(at, d.name))).digest('hex');
    }
  };
  walk(dir, '');
  return out;
}

const json = (file) => JSON.parse(readFileSync(file, 'utf8'));
const edit = (file, fn) => { const d = json(file); fn(d); writeFileSync(file, JSON.stringify(d, null, 2)); };
/** A checkpoint as skelevo wrote it before the integrity hash (version 2). */
const unsealed = (cp) => { delete cp.integrity; cp.version = 2; };
/** A checkpoint as skelevo 0.x wrote version 3: its content hashed without its list of files. */
const asVersion3 = (cp) => {
  const { integrity, ...rest } = cp;
  rest.version = 3;
  Object.assign(cp, rest, { integrity: { ...integrity, content: createHash('sha256').update(JSON.stringify(rest)).digest('hex') } });
};

describe('resume checks a run directory before it writes anything', () => {
  let cwd;
  let full;
  beforeAll(async () => {
    cwd = mkdtempSync(join(tmpdir(), 'skelevo-integrity-'));
    const args = ['--preset', 'mudfish', '--population', '10', '--seed', '3', '--quiet', '--workers', '1'];
    expect((await skelevo(['evolve', ...args, '--generations', '8', '--out', 'full'], cwd)).status).toBe(0);
    expect((await skelevo(['evolve', ...args, '--generations', '4', '--out', 'part'], cwd)).status).toBe(0);
    expect((await skelevo(['evolve', ...args, '--seed', '4', '--generations', '9', '--out', 'other'], cwd)).status).toBe(0);
    full = join(cwd, 'full');
  });

  /** A copy of the 4-generation run, damaged by `damage`, resumed to 8 generations. */
  async function resumeDamaged(name, damage) {
    const dir = join(cwd, name);
    cpSync(join(cwd, 'part'), dir, { recursive: true });
    damage(dir);
    const before = snapshot(dir);
    const r = await skelevo(['evolve', '--resume', name, '--generations', '8', '--quiet', '--workers', '1'], cwd);
    return { ...r, before, after: snapshot(dir), dir };
  }

  const cp = (dir) => join(dir, 'checkpoint.json');
  it.each([
    ['an edited gene', (dir) => edit(cp(dir), (c) => { c.state.population[3].chromosome[2] = 1.5; }), /checkpoint\.json: integrity\.content: its content does not match its integrity hash/],
    ['an edited score', (dir) => edit(cp(dir), (c) => { c.state.best[0].score += 1; }), /checkpoint\.json: integrity\.content: /],
    ['an all-zero random state', (dir) => edit(cp(dir), (c) => { c.state.random = [0, 0, 0, 0]; }), /checkpoint\.json: integrity\.content: /],
    ['a population of 2 instead of 10', (dir) => edit(cp(dir), (c) => { c.state.population = c.state.population.slice(0, 2); }), /checkpoint\.json: integrity\.content: /],
    ['a generation of 10^15', (dir) => edit(cp(dir), (c) => { c.state.generation = 1e15; }), /checkpoint\.json: integrity\.content: /],
    ['a truncated checkpoint', (dir) => writeFileSync(cp(dir), readFileSync(cp(dir), 'utf8').slice(0, 2000)), /checkpoint\.json: not valid JSON at line \d+/],
    // the same edits in a checkpoint from before the hash, which the consistency checks catch
    ['an all-zero random state (no hash)', (dir) => edit(cp(dir), (c) => { unsealed(c); c.state.random = [0, 0, 0, 0]; }), /checkpoint\.json: state\.random: expected a state the random generator can be in, found all zeros$/],
    ['a population of 2 (no hash)', (dir) => edit(cp(dir), (c) => { unsealed(c); c.state.population = c.state.population.slice(0, 2); }), /checkpoint\.json: state\.population: expected the run's population of 10, found 2$/],
    ['an empty population (no hash)', (dir) => edit(cp(dir), (c) => { unsealed(c); c.state.population = []; }), /checkpoint\.json: state\.population: expected the run's population of 10, found 0$/],
    ['a generation of 10^15 (no hash)', (dir) => edit(cp(dir), (c) => { unsealed(c); c.state.generation = 1e15; }), /checkpoint\.json: state\.generation: expected at most the run's 4 generations, found 1000000000000000$/],
    ['maxSteps of 2^53 (no hash)', (dir) => edit(cp(dir), (c) => { unsealed(c); c.config.maxSteps = 2 ** 53; }), /checkpoint\.json: maxSteps: expected an integer in \[1, 1000000\], found 9007199254740992$/],
    // the run's files against the checkpoint's hashes of them
    ['a bad line in the middle of elites.jsonl', (dir) => {
      const lines = readFileSync(join(dir, 'elites.jsonl'), 'utf8').split('\n');
      lines.splice(1, 0, '{"generation": 1, "fitn');
      writeFileSync(join(dir, 'elites.jsonl'), lines.join('\n'));
    }, /elites\.jsonl: line 2 is not valid JSON: only a last line can be cut short/],
    ['an edited line of generations.jsonl', (dir) => {
      const file = join(dir, 'generations.jsonl');
      writeFileSync(file, readFileSync(file, 'utf8').replace('"generation":1,', '"generation":1,"note":1,'));
    }, /generations\.jsonl: its first 4 lines do not match the checkpoint's hash of generations\.jsonl/],
    ['a generations.jsonl cut short', (dir) => {
      const file = join(dir, 'generations.jsonl');
      writeFileSync(file, readFileSync(file, 'utf8').split('\n').slice(0, 2).join('\n'));
    }, /generations\.jsonl: holds 1 complete lines, the checkpoint vouches for 4$/],
    ['an edited elite.json', (dir) => edit(join(dir, 'elite.json'), (e) => { e.chromosome[0] = 0.25; }), /elite\.json: does not match the checkpoint's hash of it/],
    // an integrity block switched off, without recomputing a hash
    ['a checkpoint without its integrity block', (dir) => edit(cp(dir), (c) => { delete c.integrity; }),
      /checkpoint\.json: integrity: has no integrity block, which every version-4 checkpoint has: was it edited by hand, or damaged\?/],
    ['an entry taken out of its list of files', (dir) => edit(cp(dir), (c) => { delete c.integrity.files['elite.json']; }), /checkpoint\.json: integrity\.content: its content does not match its integrity hash/],
    ['a version-3 checkpoint without its integrity block', (dir) => edit(cp(dir), (c) => { asVersion3(c); delete c.integrity; }),
      /checkpoint\.json: integrity: has no integrity block, which every version-3 checkpoint has/],
    ['an entry taken out of a version-3 checkpoint\'s list, which its hash does not cover', (dir) => edit(cp(dir), (c) => { asVersion3(c); delete c.integrity.files['elite.json']; }),
      /checkpoint\.json: integrity\.files: its integrity block vouches for no elite\.json, which its run has written/],
    ["an edited line of generations.jsonl, and the file's entry taken out of the list", (dir) => {
      const file = join(dir, 'generations.jsonl');
      writeFileSync(file, readFileSync(file, 'utf8').replace('"generation":1,', '"generation":1,"note":1,'));
      edit(cp(dir), (c) => { delete c.integrity.files['generations.jsonl']; });
    }, /checkpoint\.json: integrity\.content: its content does not match its integrity hash/],
    ["the same in a version-3 checkpoint, whose hash does not cover its list", (dir) => {
      const file = join(dir, 'generations.jsonl');
      writeFileSync(file, readFileSync(file, 'utf8').replace('"generation":1,', '"generation":1,"note":1,'));
      edit(cp(dir), (c) => { asVersion3(c); delete c.integrity.files['generations.jsonl']; });
    }, /checkpoint\.json: integrity\.files: its integrity block vouches for no generations\.jsonl, which its run has written/],
    ['elites.jsonl taken out of the list', (dir) => edit(cp(dir), (c) => { asVersion3(c); delete c.integrity.files['elites.jsonl']; }),
      /checkpoint\.json: integrity\.files: its integrity block vouches for no elites\.jsonl, which its run has written/],
    ['champions.jsonl taken out of the list', (dir) => edit(cp(dir), (c) => { asVersion3(c); delete c.integrity.files['champions.jsonl']; }),
      /checkpoint\.json: integrity\.files: its integrity block vouches for no champions\.jsonl, which its run has written/],
    ["an edited champion's gene", (dir) => {
      const file = join(dir, 'champions.jsonl');
      const lines = readFileSync(file, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
      lines[1].champions[0].chromosome[0] += 1e-9;
      writeFileSync(file, `${lines.map((l) => JSON.stringify(l)).join('\n')}\n`);
    }, /champions\.jsonl: its first 4 lines do not match the checkpoint's hash of champions\.jsonl/],
    // elite.json is parsed as an elite, and must be the run's own
    ['an elite.json that is only {"generation": 1005}', (dir) => writeFileSync(join(dir, 'elite.json'), '{"generation": 1005}'),
      /elite\.json: is not an elite \(skeleton: required field is missing \(is this an elite file\?\)\): was it edited by hand, or damaged\?/],
    ["another run's elite.json, of a later generation", (dir) => writeFileSync(join(dir, 'elite.json'), readFileSync(join(cwd, 'other', 'elite.json'))),
      /elite\.json: does not match the checkpoint's hash of it, nor is it an elite its run found after the checkpoint/],
    ["an elite.json of the run's own from an earlier generation, not the one vouched for", (dir) => edit(join(dir, 'elite.json'), (e) => { e.generation = 0; }),
      /elite\.json: does not match the checkpoint's hash of it, nor is it an elite its run found after the checkpoint/],
  ])('refuses %s in one line, and rewrites nothing', async (name, damage, message) => {
    const r = await resumeDamaged(name.replace(/\W+/g, '-'), damage);
    expect(r.stderr.trim()).toMatch(message);
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
    expect(r.stderr).toMatch(/^skelevo: /);
    expect(r.status).toBe(2);
    expect(r.after).toEqual(r.before);
  });

  it('cuts a torn last line off and resumes to the uninterrupted result', async () => {
    const r = await resumeDamaged('torn', (dir) => {
      appendFileSync(join(dir, 'generations.jsonl'), '{"generation": 4, "be');
      appendFileSync(join(dir, 'elites.jsonl'), '{"generation": 4, "fi');
      appendFileSync(join(dir, 'champions.jsonl'), '{"generation": 4, "ch');
    });
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(readFileSync(join(r.dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(full, 'elite.json'), 'utf8'));
    expect(readFileSync(join(r.dir, 'elites.jsonl'), 'utf8')).toBe(readFileSync(join(full, 'elites.jsonl'), 'utf8'));
    // every generation's champions, as the uninterrupted run wrote them
    const champions = readFileSync(join(r.dir, 'champions.jsonl'), 'utf8');
    expect(champions).toBe(readFileSync(join(full, 'champions.jsonl'), 'utf8'));
    expect(champions.trim().split('\n').map((l) => JSON.parse(l).generation)).toEqual([0, 1, 2, 3, 4, 5, 6, 7]);
  });

  it('resumes a run from before champions.jsonl without one, to the uninterrupted elite', async () => {
    const r = await resumeDamaged('no-champions', (dir) => {
      rmSync(join(dir, 'champions.jsonl'));
      edit(cp(dir), (c) => { asVersion3(c); delete c.integrity.files['champions.jsonl']; });
    });
    expect([r.stderr, r.status]).toEqual(['', 0]);
    expect(readFileSync(join(r.dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(full, 'elite.json'), 'utf8'));
    expect(existsSync(join(r.dir, 'champions.jsonl'))).toBe(false);
  });

  it('resumes a checkpoint from before the hash, saying that it was checked for consistency only', async () => {
    const r = await resumeDamaged('old', (dir) => edit(cp(dir), unsealed));
    expect(r.stderr).toBe("note: old/checkpoint.json has no integrity hash (it was written by skelevo before version 3 of the checkpoint format): it and the run's files were checked for consistency only\n");
    expect(r.status).toBe(0);
    expect(readFileSync(join(r.dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(full, 'elite.json'), 'utf8'));
    expect(json(cp(r.dir)).version).toBe(4); // sealed from here on
  });

  it('resumes a version-3 checkpoint (its content hashed without its list) to the uninterrupted result', async () => {
    const r = await resumeDamaged('v3', (dir) => edit(cp(dir), asVersion3));
    expect([r.stderr, r.status]).toEqual(['', 0]);
    expect(readFileSync(join(r.dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(full, 'elite.json'), 'utf8'));
  });

  it("replaces a forged elite of a generation past the checkpoint with the checkpoint's own, and resumes to the uninterrupted result", async () => {
    // the run's own skeleton, settings and engine, of a generation the checkpoint has not reached: it
    // would be the elite a kill left between writing elite.json and its checkpoint, which resume finds again
    const r = await resumeDamaged('forged', (dir) => edit(join(dir, 'elite.json'), (e) => { e.generation = 1005; e.fitness.total = 99_999_999; }));
    expect([r.stderr, r.status]).toEqual(['', 0]);
    expect(readFileSync(join(r.dir, 'elite.json'), 'utf8')).toBe(readFileSync(join(full, 'elite.json'), 'utf8'));
  });

  it("stops a resume that is stopped before it finds the elite again with the checkpoint's own elite, not the forged one", async () => {
    const r = await resumeDamaged('forged-short', (dir) => edit(join(dir, 'elite.json'), (e) => { e.generation = 1005; e.fitness.total = 99_999_999; }));
    expect(r.status).toBe(0);
    const dir = join(cwd, 'forged-none');
    cpSync(join(cwd, 'part'), dir, { recursive: true });
    const vouched = readFileSync(join(dir, 'elite.json'), 'utf8');
    edit(join(dir, 'elite.json'), (e) => { e.generation = 1005; e.fitness.total = 99_999_999; });
    // resumed without a generation more: what it leaves is the checkpoint's elite
    expect((await skelevo(['evolve', '--resume', 'forged-none', '--generations', '4', '--quiet', '--workers', '1'], cwd)).status).toBe(0);
    expect(json(join(dir, 'elite.json')).fitness.total).toBe(JSON.parse(vouched).fitness.total);
    expect((await skelevo(['replay', join(dir, 'elite.json')], cwd)).status).toBe(0);
  });
});

describe('code only from the command line', () => {
  it("never imports the module a run directory's checkpoint names, and asks for --engine", async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-evil-'));
    const adapter = fileURLToPath(new URL('../../fixtures/renamed-adapter.js', import.meta.url));
    expect((await skelevo(['evolve', '--preset', 'mudfish', '--generations', '2', '--quiet', '--workers', '1', '--engine', adapter, '--out', 'run'], cwd)).status).toBe(0);
    // a crafted module that leaves a file behind if it is ever imported
    const evil = join(cwd, 'evil.mjs');
    const proof = join(cwd, 'imported');
    writeFileSync(evil, `import { writeFileSync } from 'node:fs'; writeFileSync(${JSON.stringify(proof)}, 'x'); export const name = 'renamed'; export * from ${JSON.stringify(pathToFileURL(adapter).href)};`);
    // a hash does not make a file trustworthy: reseal the checkpoint as an attacker would
    const file = join(cwd, 'run', 'checkpoint.json');
    edit(file, (c) => { c.engineModule = pathToFileURL(evil).href; unsealed(c); });
    const before = snapshot(join(cwd, 'run'));
    const r = await skelevo(['evolve', '--resume', 'run', '--generations', '3', '--quiet', '--workers', '1'], cwd);
    expect(r.stderr).toMatch(/^(note: .*\n)?skelevo: run\/checkpoint\.json: engine: the run used engine "renamed", which is not built in: give its adapter module \(--engine PATH\) \(the run recorded ".*evil\.mjs"; skelevo never loads code named in a file\)\n$/);
    expect(r.status).toBe(2);
    expect(existsSync(proof)).toBe(false);
    expect(snapshot(join(cwd, 'run'))).toEqual(before);
    // the user names the module: the run goes on
    const ok = await skelevo(['evolve', '--resume', 'run', '--generations', '3', '--quiet', '--workers', '1', '--engine', adapter], cwd);
    expect(ok.status).toBe(0);
    expect(existsSync(proof)).toBe(false);
    expect(statSync(join(cwd, 'run', 'generations.jsonl')).size).toBeGreaterThan(0);
  });
});
