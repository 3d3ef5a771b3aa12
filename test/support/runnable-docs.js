// The blocks of the README and docs/*.md marked `<!-- runs -->`, and how
// test/docs.test.js runs them (docs/contributing.md is the convention).
import { readFileSync } from 'node:fs';

const MARKER = /^<!-- runs(?<attrs>(?:\s+\w+="[^"]*")*)\s*-->$/;
const ATTR = /(\w+)="([^"]*)"/g;

/**
 * @typedef {object} Block
 * @property {string} file       as the repository names it (README.md, docs/runs.md)
 * @property {number} line       1-based line of the fence
 * @property {'sh' | 'js'} lang
 * @property {string[]} body     the lines between the fences
 * @property {{ line: number, text: string }[]} commands  sh: one per command; js: the whole block
 * @property {string[]} writes   files that must exist after the block
 * @property {string[]} prints   texts its output must hold
 */

/**
 * The marked blocks of one Markdown text, in order.
 * @param {string} text
 * @param {string} file
 * @returns {Block[]}
 */
export function runnableBlocks(text, file) {
  const lines = text.split('\n');
  /** @type {Block[]} */
  const blocks = [];
  for (let i = 0; i < lines.length; i++) {
    const open = /^(`{3,})/.exec(lines[i]);
    if (open) { // an unmarked block, whose text may show a marker without being one (docs/contributing.md's)
      i++;
      while (i < lines.length && !lines[i].startsWith(open[1])) i++;
      continue;
    }
    if (!lines[i].startsWith('<!-- runs')) continue;
    const marker = MARKER.exec(lines[i].trim());
    if (!marker) throw new Error(`${file}:${i + 1}: a <!-- runs --> marker that does not parse (attributes are name="text", with no " inside)`);
    const fence = /^```(\w+)\s*$/.exec(lines[i + 1] ?? '');
    if (!fence || !['sh', 'js'].includes(fence[1])) {
      throw new Error(`${file}:${i + 1}: <!-- runs --> must be followed on the next line by a \`\`\`sh or \`\`\`js fence`);
    }
    const attrs = Object.fromEntries([...(marker.groups?.attrs ?? '').matchAll(ATTR)].map((m) => [m[1], m[2]]));
    const unknown = Object.keys(attrs).filter((k) => k !== 'writes' && k !== 'prints');
    if (unknown.length) throw new Error(`${file}:${i + 1}: unknown <!-- runs --> attribute ${unknown[0]} (expected writes or prints)`);
    const start = i + 2;
    let end = start;
    while (end < lines.length && !lines[end].startsWith('```')) end++;
    if (end === lines.length) throw new Error(`${file}:${i + 2}: the fence is never closed`);
    const body = lines.slice(start, end);
    const lang = /** @type {'sh' | 'js'} */ (fence[1]);
    blocks.push({
      file, line: i + 2, lang,
      body,
      commands: lang === 'js' ? [{ line: i + 2, text: body.join('\n') }] : shellCommands(body, start + 1),
      writes: (attrs.writes ?? '').split(/\s+/).filter(Boolean),
      prints: (attrs.prints ?? '').split('|').map((s) => s.trim()).filter(Boolean),
    });
    i = end;
  }
  return blocks;
}

/**
 * The bodies of every fenced block of one language in a Markdown file,
 * marked to run or not (the README's tsconfig.json, docs/library.md's
 * TypeScript), in order: what a test compiles is what a reader copies.
 * @param {URL} root
 * @param {string} path  relative to the repository
 * @param {string} lang  the fence's info string (json, ts)
 * @returns {string[]}
 */
export function fencedBlocks(root, path, lang) {
  const lines = readFileSync(new URL(path, root), 'utf8').split('\n');
  const found = [];
  for (let i = 0; i < lines.length; i++) {
    const open = /^(`{3,})(\w*)\s*$/.exec(lines[i]);
    if (!open) continue;
    const start = i + 1;
    i = start;
    while (i < lines.length && !lines[i].startsWith(open[1])) i++;
    if (open[2] === lang) found.push(lines.slice(start, i).join('\n'));
  }
  return found;
}

/** @param {string} path  relative to the repository */
export function readRunnableBlocks(root, path) {
  return runnableBlocks(readFileSync(new URL(path, root), 'utf8'), path);
}

/**
 * A shell block's commands: a line ending in `\` continues on the next, and
 * blank and comment-only lines are none.
 * @param {string[]} body
 * @param {number} firstLine  1-based line of body[0]
 */
function shellCommands(body, firstLine) {
  const commands = [];
  for (let k = 0; k < body.length; k++) {
    const line = firstLine + k;
    let text = body[k];
    while (text.endsWith('\\') && k + 1 < body.length) text = `${text.slice(0, -1)} ${body[++k].trim()}`;
    if (text.trim() && !text.trim().startsWith('#')) commands.push({ line, text: text.trim() });
  }
  return commands;
}

/**
 * A shell command as the test runs it: `npx skelevo` is this checkout's CLI,
 * and an evolve runs at most `budget` generations (20 × budget evaluations).
 * @param {string} command
 * @param {{ bin: string, budget: number }} options
 */
export function shellForTest(command, { bin, budget }) {
  return command.split(/(\s*(?:&&|\|\||;|\|)\s*)/).map((part) => {
    if (!/^\s*npx skelevo\b/.test(part)) return part;
    let cli = part.replace(/^\s*npx skelevo\b/, `node ${JSON.stringify(bin)}`);
    if (!/\bevolve\b/.test(cli)) return cli;
    cli = capFlag(cli, '--generations', budget);
    cli = capFlag(cli, '--evaluations', 20 * budget);
    if (!/--generations\b/.test(cli) && !/--evaluations\b/.test(cli)) cli = insertFlag(cli, `--generations ${budget}`);
    return cli;
  }).join('');
}

const capFlag = (cli, flag, cap) => cli.replace(new RegExp(`${flag}(\\s+|=)(\\d+)`, 'g'),
  (_, sep, n) => `${flag}${sep}${Math.min(Number(n), cap)}`);

// Before a trailing comment or redirection, so that the flag reaches skelevo.
function insertFlag(cli, flag) {
  const cut = cli.search(/\s(#|>|2>|\|)/);
  return cut < 0 ? `${cli} ${flag}` : `${cli.slice(0, cut)} ${flag}${cli.slice(cut)}`;
}

/**
 * A js block as the test runs it: `generations: N` capped at the budget.
 * @param {string} source
 * @param {number} budget
 */
export function scriptForTest(source, budget) {
  return source.replace(/\bgenerations:\s*(\d+)/g, (_, n) => `generations: ${Math.min(Number(n), budget)}`);
}

/**
 * A shell block as one bash script, so that a heredoc or a `cd` holds across
 * its lines: each command as the test runs it (shellForTest), continued lines
 * joined and padded so that the script's line k is the block's line k, and an
 * ERR trap that prints the failing line (`@@line k`) before `set -e` stops it.
 * @param {string[]} body
 * @param {{ bin: string, budget: number }} options
 */
export function scriptOfShellBlock(body, options) {
  const out = [];
  let inHeredoc = null;
  for (let k = 0; k < body.length; k++) {
    if (inHeredoc) { out.push(body[k]); if (body[k].trim() === inHeredoc) inHeredoc = null; continue; }
    let text = body[k];
    let joined = 0;
    while (text.endsWith('\\') && k + 1 < body.length) { text = `${text.slice(0, -1)} ${body[++k].trim()}`; joined++; }
    const heredoc = /<<-?\s*'?(\w+)'?/.exec(text);
    if (heredoc) inHeredoc = heredoc[1];
    out.push(text.trim().startsWith('#') ? text : shellForTest(text, options), ...Array(joined).fill(''));
  }
  // line 1 is the prelude, so the block's line k is the script's line k + 1
  return [`set -eo pipefail; trap 'echo "@@line $((LINENO - 1))" >&2' ERR`, ...out].join('\n');
}
