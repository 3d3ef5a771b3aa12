// The README and docs/*.md as a reader follows them: the blocks marked
// `<!-- runs -->` run in order in a fresh directory and do what they say, and
// every relative link resolves. docs/contributing.md is the convention, and
// SKELEVO_DOCS_BUDGET the generations each evolve may run (default 3).
import { describe, it, expect, afterAll } from 'vitest';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, mkdirSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { dirname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runnableBlocks, readRunnableBlocks, shellForTest, scriptForTest, scriptOfShellBlock } from './support/runnable-docs.js';
import { itWith, itLongWith } from './support/requirements.js';

const ROOT_URL = new URL('../', import.meta.url);
const ROOT = fileURLToPath(ROOT_URL);
const BIN = join(ROOT, 'bin', 'skelevo.js');
const BUDGET = Number(process.env.SKELEVO_DOCS_BUDGET ?? 3);
const DOCS = ['README.md', ...readdirSync(join(ROOT, 'docs')).filter((f) => f.endsWith('.md')).sort().map((f) => `docs/${f}`)];

const dirs = [];
afterAll(() => { for (const d of dirs) rmSync(d, { recursive: true, force: true }); });

/** A fresh directory where `import 'skelevo'` is this checkout, as an installed package. */
function freshDirectory() {
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-docs-'));
  dirs.push(dir);
  mkdirSync(join(dir, 'node_modules'));
  symlinkSync(ROOT, join(dir, 'node_modules', 'skelevo'), 'dir');
  return dir;
}

/** Runs one file's marked blocks in order; throws naming the file and line of the first that fails. */
function runBlocks(blocks, dir) {
  for (const block of blocks) {
    let r;
    if (block.lang === 'sh') {
      r = spawnSync('bash', ['-c', scriptOfShellBlock(block.body, { bin: BIN, budget: BUDGET })], { cwd: dir, encoding: 'utf8' });
    } else {
      const script = join(dir, `${block.file.replace(/\W/g, '-')}-${block.line}.mjs`);
      writeFileSync(script, scriptForTest(block.body.join('\n'), BUDGET));
      r = spawnSync(process.execPath, [script], { cwd: dir, encoding: 'utf8' });
    }
    const output = r.stdout + r.stderr;
    if (r.status !== 0) {
      const at = /@@line (\d+)/.exec(r.stderr);
      const line = at ? block.line + Number(at[1]) : block.line;
      const what = at ? block.body[Number(at[1]) - 1].trim() : `the ${block.lang} block`;
      throw new Error(`${block.file}:${line}: ${what} exited ${r.status ?? r.signal}:\n${r.stderr.replace(/@@line \d+\n?/, '').trim() || r.stdout.trim()}`);
    }
    for (const file of block.writes) {
      if (!existsSync(join(dir, file))) throw new Error(`${block.file}:${block.line}: the block says it writes ${file}, and it did not`);
    }
    for (const text of block.prints) {
      if (!output.includes(text)) throw new Error(`${block.file}:${block.line}: the block says it prints "${text}", and it did not:\n${output.trim()}`);
    }
  }
}

describe('marked blocks (docs/contributing.md)', () => {
  it('are found with their lines, commands and promises', () => {
    const text = ['# t', '<!-- runs writes="a.txt b/c.json" prints="done|ok" -->', '```sh', 'npx skelevo evolve \\', '  --preset mudfish  # a comment',
      '', '# a comment line', 'echo done', '```', '```sh', 'not marked', '```', '````md', '<!-- runs -->', '```sh', 'shown, not run', '```', '````', '<!-- runs -->', '```js', 'console.log(1);', '```'].join('\n');
    expect(runnableBlocks(text, 'x.md')).toMatchObject([
      { file: 'x.md', line: 3, lang: 'sh', commands: [{ line: 4, text: 'npx skelevo evolve  --preset mudfish  # a comment' }, { line: 8, text: 'echo done' }],
        writes: ['a.txt', 'b/c.json'], prints: ['done', 'ok'] },
      { file: 'x.md', line: 20, lang: 'js', commands: [{ line: 20, text: 'console.log(1);' }], writes: [], prints: [] },
    ]);
  });

  it('must be sh or js, right after the marker, and name only what it checks', () => {
    expect(() => runnableBlocks('<!-- runs -->\n\n```sh\nls\n```', 'x.md')).toThrow('x.md:1: <!-- runs --> must be followed');
    expect(() => runnableBlocks('<!-- runs -->\n```json\n{}\n```', 'x.md')).toThrow('x.md:1:');
    expect(() => runnableBlocks('<!-- runs creates="a" -->\n```sh\nls\n```', 'x.md')).toThrow('unknown <!-- runs --> attribute creates');
    expect(() => runnableBlocks('<!-- runs prints="\\"a\\"" -->\n```sh\nls\n```', 'x.md')).toThrow('x.md:1: a <!-- runs --> marker that does not parse');
  });

  it('run evolve within the budget, on this checkout', () => {
    const run = (c) => shellForTest(c, { bin: '/r/bin/skelevo.js', budget: 3 });
    expect(run('npx skelevo evolve --preset mudfish')).toBe('node "/r/bin/skelevo.js" evolve --preset mudfish --generations 3');
    expect(run('npx skelevo evolve --preset human --generations 300 --out runs/a   # note'))
      .toBe('node "/r/bin/skelevo.js" evolve --preset human --generations 3 --out runs/a   # note');
    expect(run('npx skelevo evolve --optimizer cmaes --evaluations 6000')).toBe('node "/r/bin/skelevo.js" evolve --optimizer cmaes --evaluations 60');
    expect(run('npx skelevo evolve --preset snake --generations 2 && npx skelevo replay runs/snake-seed1'))
      .toBe('node "/r/bin/skelevo.js" evolve --preset snake --generations 2 && node "/r/bin/skelevo.js" replay runs/snake-seed1');
    expect(run('npx skelevo evolve --preset snake > log.txt')).toBe('node "/r/bin/skelevo.js" evolve --preset snake --generations 3 > log.txt');
    expect(scriptForTest('config: { seed: 7, generations: 100 }, other: { generations: 2 }', 3)).toBe('config: { seed: 7, generations: 3 }, other: { generations: 2 }');
  });
});

describe('the README', () => {
  const blocks = readRunnableBlocks(ROOT_URL, 'README.md');
  it('checks its quick start (evolve, replay, render) and its library example', () => {
    const sh = blocks.filter((b) => b.lang === 'sh').flatMap((b) => b.commands.map((c) => c.text.split(' ').slice(0, 3).join(' ')));
    expect(sh).toEqual(expect.arrayContaining(['npx skelevo evolve', 'npx skelevo replay', 'npx skelevo render']));
    expect(blocks.some((b) => b.lang === 'js' && /from 'skelevo'/.test(b.commands[0].text))).toBe(true);
  });

  it('is a landing page of at most 250 lines', () => {
    expect(readFileSync(join(ROOT, 'README.md'), 'utf8').trimEnd().split('\n').length).toBeLessThanOrEqual(250);
  });
});

describe('the docs, run as written', () => {
  for (const file of DOCS) {
    const blocks = readRunnableBlocks(ROOT_URL, file);
    if (!blocks.length) continue;
    const renders = blocks.some((b) => b.commands.some((c) => /skelevo (render|plot)\b|render[A-Z]\w*\(|plotGenerations/.test(c.text)));
    // the README's in npm test; the topic pages' minutes of runs in test:all
    (file === 'README.md' ? itWith : itLongWith)(renders ? ['canvas'] : [], `${file}: ${blocks.length} marked block(s), in order, in a fresh directory`, () => {
      runBlocks(blocks, freshDirectory());
    }, 600_000);
  }
});

describe('the elites the docs show (docs/media/elites/)', () => {
  const ELITES = join(ROOT, 'docs', 'media', 'elites');
  const files = readdirSync(ELITES).filter((f) => f.endsWith('.json')).sort();
  it.each(files)('%s replays to its recorded fitness exactly, and the fitness the docs quote is its own', (name) => {
    const r = spawnSync(process.execPath, [BIN, 'replay', join(ELITES, name), '--json'], { encoding: 'utf8' });
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    const replay = JSON.parse(r.stdout);
    expect(replay.matches).toBe(true);
    // the README and docs/benchmarks.md quote each elite's total, rounded
    const quoted = Math.round(replay.fitness.total).toLocaleString('en-US');
    expect(['README.md', 'docs/benchmarks.md'].some((f) => readFileSync(join(ROOT, f), 'utf8').includes(quoted)), `${quoted} quoted`).toBe(true);
  });
});

describe('links', () => {
  const slug = (heading) => heading.trim().toLowerCase().replace(/[^\p{L}\p{N}_\- ]/gu, '').replace(/ /g, '-');
  it.each(DOCS)('%s: every relative link and image resolves, anchors included', (file) => {
    const text = readFileSync(join(ROOT, file), 'utf8');
    const broken = [];
    for (const [, target] of text.matchAll(/\]\(([^)\s]+)\)/g)) {
      if (/^[a-z]+:/.test(target)) continue;
      const [path, anchor] = target.split('#');
      const full = path ? normalize(join(ROOT, dirname(file), path)) : join(ROOT, file);
      if (!existsSync(full)) { broken.push(`${target} (no such file)`); continue; }
      if (anchor && full.endsWith('.md')) {
        const headings = [...readFileSync(full, 'utf8').matchAll(/^#+ (.*)$/gm)].map((m) => slug(m[1]));
        if (!headings.includes(anchor)) broken.push(`${target} (no such heading)`);
      }
    }
    expect(broken).toEqual([]);
  });
});
