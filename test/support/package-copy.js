// A copy of the package for the "one file and its registry line" tests
// (issue 33): a throwaway kind is written into the copy, its registry gains
// one line, `npm run build:validators` regenerates what is derived, and the
// test then checks that nothing else needed a hand edit.
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, writeFileSync, symlinkSync, realpathSync, readdirSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const COPIED = ['lib', 'bin', 'adapters', 'schemas', 'scripts', 'studio', 'fixtures', 'docs', 'package.json'];

/** Every file under dir, relative, with its text. */
function snapshot(dir) {
  const out = {};
  const walk = (d) => {
    for (const f of readdirSync(d)) {
      const p = join(d, f);
      if (f === 'node_modules') continue;
      if (statSync(p).isDirectory()) walk(p);
      else out[relative(dir, p)] = readFileSync(p, 'utf8');
    }
  };
  walk(dir);
  return out;
}

/**
 * A fresh copy with one new file and one registry line, built.
 * @param {{ file: string, text: string, registry: string, edits: [string, string][] }} kind
 *   file: the new file's path; registry: the registry's path; edits: each a text of the registry and what replaces it
 * @returns {{ dir: string, build: import('node:child_process').SpawnSyncReturns<string>, changed: string[], generated: Set<string>,
 *   after: Record<string, string>, added: number, node: (args: string[]) => import('node:child_process').SpawnSyncReturns<string>,
 *   skelevo: (args: string[]) => import('node:child_process').SpawnSyncReturns<string> }}
 */
export function copyWithKind({ file, text, registry, edits }) {
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-new-kind-'));
  for (const f of COPIED) cpSync(join(ROOT, f), join(dir, f), { recursive: true });
  symlinkSync(realpathSync(join(ROOT, 'node_modules')), join(dir, 'node_modules'), 'dir');
  const before = snapshot(dir);
  writeFileSync(join(dir, file), text);
  const original = readFileSync(join(dir, registry), 'utf8');
  let edited = original;
  for (const [from, to] of edits) {
    if (!edited.includes(from)) throw new Error(`${registry} no longer holds ${JSON.stringify(from)}`);
    edited = edited.replace(from, to);
  }
  writeFileSync(join(dir, registry), edited);
  const node = (args) => spawnSync(process.execPath, args, { cwd: dir, encoding: 'utf8', env: { ...process.env, CI: 'true' } });
  const build = node(['scripts/build-validators.js']);
  const after = snapshot(dir);
  const changed = Object.keys(after).filter((f) => after[f] !== before[f]).sort();
  const generated = new Set((build.stdout.match(/^wrote (.+)$/gm) ?? []).map((l) => l.slice('wrote '.length)));
  return {
    dir, build, changed, generated, after, added: edited.split('\n').length - original.split('\n').length,
    node, skelevo: (args) => node([join(dir, 'bin/skelevo.js'), ...args]),
  };
}

/**
 * Evolves 2 generations, replays the elite, resumes to 4 and evolves 4 unbroken: the resumed elite
 * must be the unbroken one's.
 * @param {ReturnType<typeof copyWithKind>} copy
 * @param {string[]} flags  the kind's own (e.g. ['--optimizer', 'random'])
 */
export function evolveReplayResume(copy, flags) {
  const evolve = (out, generations) => copy.skelevo(['evolve', '--preset', 'mudfish', ...flags, '--generations', String(generations),
    '--population', '6', '--steps', '120', '--workers', '1', '--quiet', '--out', out]);
  const elite = (d) => JSON.parse(readFileSync(join(copy.dir, d, 'elite.json'), 'utf8'));
  const first = evolve('part', 2);
  if (first.status !== 0) return { step: 'evolve', result: first };
  const replay = copy.skelevo(['replay', 'part/elite.json']);
  if (replay.status !== 0 || !/fitness matches the recording exactly/.test(replay.stdout)) return { step: 'replay', result: replay };
  const resumed = copy.skelevo(['evolve', '--resume', 'part', '--generations', '4', '--workers', '1', '--quiet']);
  if (resumed.status !== 0) return { step: 'resume', result: resumed };
  const whole = evolve('whole', 4);
  if (whole.status !== 0) return { step: 'whole', result: whole };
  return { step: 'done', part: elite('part'), whole: elite('whole') };
}
