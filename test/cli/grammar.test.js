// One grammar for the whole command line, walked flag by flag: the commands
// and their options are commander's own (program.commands, cmd.options), so
// a flag added tomorrow is held to the same rules without a line here.
// - a bad value is refused with exit 2 and one line naming the flag typed;
// - help texts name only flags that exist (and no retired name);
// - an --out that writes a file refuses an extension it does not write, and
//   an --out directory refuses a file's name;
// - a flag that does nothing in a combination is refused or warned: what a
//   flag depends on is said in its help, "with --flag[ value or value]: …",
//   and the test gives it without that.
// Every call runs the CLI in-process (bin/program.js) and is refused before
// any physics, but for a fixture made once: one generation of two.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createProgram, runCli } from '../../bin/program.js';
import { itWith } from '../support/requirements.js';

const program = createProgram();
const commands = program.commands;
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-grammar-'));
let run = ''; // a MAP-Elites run directory: elite.json, archive.json, generations.jsonl
let aFile = '';

/** The CLI on these arguments, in-process; a call that is not refused in 30 s counts as accepted. */
async function cli(args) {
  let out = '', err = '';
  const code = await Promise.race([
    runCli(['node', 'skelevo', ...args], { writeOut: (s) => { out += s; }, writeErr: (s) => { err += s; } }),
    new Promise((resolve) => { setTimeout(() => resolve('still running'), 30_000).unref(); }),
  ]);
  return { code, out, err };
}

// What each command needs besides the flag under test, to be refused for that flag alone.
const BASE = {
  // (a resumed run keeps its settings and directory: they go with a new run only)
  evolve: (flag) => (flag === '--resume' ? ['--quiet'] : ['--generations', '1', '--population', '2', '--steps', '30', '--workers', '1', '--quiet', '--out', join(tmp(), 'run')]),
  replay: () => [run],
  render: () => [run, '--out', tmp()],
  'export-animation': () => [run, '--out', tmp()],
  plot: () => [run, '--out', join(tmp(), 'fitness.png')],
  studio: () => [],
  worker: () => ['--queue', 'redis://127.0.0.1:1'],
  doctor: () => [],
  validate: () => [join(run, 'elite.json')],
};

// Numbers a flag may rightly take however large: seeds, budgets, times, an index checked against its archive.
const ANY_SIZE = new Set(['--seed', '--terrain-seed', '--perturb-seed', '--evaluations', '--eval-timeout', '--lock-duration', '--render-every', '--checkpoint-every', '--cell']);

const placeholder = (o) => /<([^>]+)>/.exec(o.flags)?.[1] ?? '';
const refusesWords = (o) => { try { o.parseArg('x', undefined); return false; } catch { return true; } };

/** Values `o` must refuse, each with what makes it bad. */
function badValues(o) {
  if (o.argChoices) return ['no-such-choice'];
  if (o.parseArg && refusesWords(o)) return ['x', '-1', ...(ANY_SIZE.has(o.long) ? [] : ['1000000000'])];
  const p = placeholder(o);
  if (p === 'file') return [join(aFile, 'missing.json')];
  if (p === 'url') return ['ftp://example.invalid'];
  if (p === 'dir') return o.long === '--resume' ? [join(tmp(), 'no-such-run')] : [aFile];
  if (p === 'text') return []; // a title is any text
  return ['no-such-name'];
}

/** Every option of every command that takes a value. */
const valued = commands.flatMap((c) => c.options.filter((o) => o.required).map((o) => [c.name(), o]));

beforeAll(async () => {
  const dir = tmp();
  aFile = join(dir, 'a-file');
  writeFileSync(aFile, 'not a directory');
  run = join(dir, 'run');
  const r = await cli(['evolve', '--preset', 'mudfish', '--optimizer', 'map-elites', '--generations', '1', '--population', '2', '--steps', '30', '--workers', '1', '--quiet', '--out', run]);
  expect(r.code, r.err).toBe(0);
});

/** Refused: exit 2 and one line naming the flag (or, for a missing file, the file typed). */
function expectRefused(r, flag, value) {
  const lines = r.err.split('\n').filter(Boolean);
  expect({ code: r.code, lines: lines.length }, `${flag} ${value}: ${r.err}`).toEqual({ code: 2, lines: 1 });
  expect(lines[0], `${flag} ${value}`).toMatch(/^skelevo: /);
  const names = lines[0].includes(`: ${flag}: `) || lines[0].startsWith(`skelevo: ${flag}: `) || (value && lines[0].startsWith(`skelevo: ${value}: `));
  expect(names, `${flag} ${value}: the error names neither the flag nor what was typed: ${lines[0]}`).toBe(true);
}

describe('the grammar of every command', () => {
  it('has a way in for every command with options', () => {
    for (const c of commands) if (c.options.length) expect(Object.keys(BASE), `BASE has no ${c.name()}`).toContain(c.name());
    expect(valued.length).toBeGreaterThan(60);
  });

  // a rendering command without node-canvas says so first (exit 1), before it reads its --out
  itWith(['canvas'], 'refuses a bad value of every flag with exit 2 and one line naming the flag', async () => {
    for (const [name, o] of valued) {
      for (const value of badValues(o)) expectRefused(await cli([name, ...BASE[name](o.long), o.long, value]), o.long, value);
    }
  });

  it('names in its help texts only flags that exist, none retired, with one default each', () => {
    const current = (c) => new Set(c.options.filter((o) => !o.hidden).map((o) => o.long));
    const all = new Set(commands.flatMap((c) => [...current(c)]));
    const names = commands.map((c) => c.name());
    for (const c of [program, ...commands]) {
      const texts = [c.description(), ...c.registeredArguments.map((a) => a.description), ...c.options.filter((o) => !o.hidden).map((o) => o.description)];
      for (const text of texts) {
        // "replay --perturb-trials" is that command's flag; a bare one is this command's, or another's it speaks of
        for (const m of text.matchAll(/(?:\b([a-z-]+) )?(--[a-z][\w-]*)/g)) {
          const [, before, flag] = m;
          const of = names.includes(before) ? current(commands.find((x) => x.name() === before)) : all;
          expect(of.has(flag), `${c.name()}: help "${text}" names ${before && names.includes(before) ? `${before} ` : ''}${flag}, which is no current flag`).toBe(true);
        }
      }
      // commander appends "(default: …)" for a default it holds: a help text saying another would be a second
      for (const o of c.options) if (o.defaultValue !== undefined && o.defaultValue !== false) expect(o.description, `${c.name()} ${o.long}`).not.toMatch(/\bdefault\b/);
    }
  });

  it('documents every flag in docs/cli.md', () => {
    const doc = readFileSync(new URL('../../docs/cli.md', import.meta.url), 'utf8');
    const missing = commands.flatMap((c) => c.options.filter((o) => !o.hidden && !doc.includes(o.long)).map((o) => `${c.name()} ${o.long}`));
    expect(missing, 'flags docs/cli.md does not mention').toEqual([]);
  });

  it('refuses an --out of a kind the command does not write', async () => {
    const outs = commands.flatMap((c) => c.options.filter((o) => o.long === '--out').map((o) => [c.name(), o]));
    expect(outs.map(([n]) => n).sort()).toEqual(['evolve', 'export-animation', 'plot', 'render']);
    for (const [name, o] of outs) {
      const dir = tmp();
      // a file's --out says in its help which extension it is named with
      const written = [...o.description.matchAll(/\.([a-z]+)\b/g)].map((m) => m[1]);
      const files = placeholder(o) === 'file';
      if (files) expect(written.length, `${name} --out names no extension in its help`).toBeGreaterThan(0);
      for (const ext of ['png', 'gif', 'json', 'jpg', 'svg']) {
        if (files && written.includes(ext)) continue;
        expectRefused(await cli([name, ...BASE[name](), '--out', join(dir, `out.${ext}`)]), '--out', join(dir, `out.${ext}`));
      }
    }
  });

  // A valid value for a flag given without what it depends on.
  const SAMPLE = { n: '2', k: '2', s: '1', r: '0.2', x: '1', share: '0.1', 'F[,F…]': '0.3', px: '64', index: '0' };
  // not its default: a setting left at its default is one the library cannot tell from one not given
  const sample = (o) => (o.required ? [o.argChoices?.find((v) => v !== o.defaultValue) ?? SAMPLE[placeholder(o)] ?? '1'] : []);
  const dependents = valued.concat(commands.flatMap((c) => c.options.filter((o) => !o.required).map((o) => [c.name(), o])))
    .map(([name, o]) => [name, o, /^with (--[\w-]+)((?: [\w-]+(?: or [\w-]+)*)?):/.exec(o.description ?? '')])
    .filter(([, , m]) => m);

  it('refuses (or warns of) a flag given without the flag its help says it is for', async () => {
    expect(dependents.map(([n, o]) => `${n} ${o.long}`)).toEqual(expect.arrayContaining(['render --film-seconds', 'render --seam-tolerance', 'replay --perturb-seed', 'evolve --mutation-rate', 'evolve --seconds', 'evolve --body-range']));
    for (const [name, o, [, on, values]] of dependents) {
      const cmd = commands.find((c) => c.name() === name);
      const dep = cmd.options.find((x) => x.long === on);
      expect(dep, `${name} ${o.long}: its help names ${on}, which ${name} has not`).toBeDefined();
      const wanted = values.trim() ? values.trim().split(' or ') : [];
      // what it depends on left out, or given a value the flag is not for
      const other = wanted.length ? dep.argChoices?.find((v) => !wanted.includes(v)) : undefined;
      if (wanted.length) expect(other, `${name} ${o.long}: ${on} has no choice but ${wanted}`).toBeDefined();
      const r = await cli([name, ...BASE[name](), ...(other ? [on, other] : []), o.long, ...sample(o)]);
      if (r.code === 0) expect(r.err, `${name} ${o.long} without ${on} ${wanted.join('|')}: neither refused nor warned`).toMatch(new RegExp(`^note: .*${o.long}`, 'm'));
      else expectRefused(r, o.long);
    }
  });

  it('refuses the flags that do nothing in a combination their help cannot say in one word', async () => {
    const cases = [
      ['render', ['--loop', '--hold', '1'], '--hold'],
      ['render', ['--format', 'svg', '--threads', '2'], '--threads'],
      ['render', ['--format', 'spritesheet', '--workers', '2'], '--workers'],
      ['render', ['--film', '--allow-mismatch'], '--allow-mismatch'],
      ['render', ['--film', '--loop'], '--loop'],
      ['evolve', ['--terrain', 'flat', '--terrain-seed', '3'], '--terrain-seed'],
      ['evolve', ['--optimizer', 'cmaes', '--selection', 'tournament'], '--selection'],
    ];
    for (const [name, args, flag] of cases) expectRefused(await cli([name, ...BASE[name](), ...args]), flag);
  });
});
