// The skelevo command line as one commander program, apart from the process
// that runs it: skelevo.js runs it on process.argv, and the grammar test
// (test/cli/grammar.test.js) walks its commands and flags in-process.
import { Command, CommanderError } from 'commander';
import { SkelevoError, VERSION } from '../lib/index.js';
import { EXIT_USAGE } from './exits.js';
import * as evolve from './commands/evolve.js';
import * as replay from './commands/replay.js';
import * as render from './commands/render.js';
import * as exportAnimation from './commands/export-animation.js';
import * as plot from './commands/plot.js';
import * as checkAdapter from './commands/check-adapter.js';
import * as studio from './commands/studio.js';
import * as worker from './commands/worker.js';
import * as doctor from './commands/doctor.js';
import * as presets from './commands/presets.js';
import * as validate from './commands/validate.js';

const COMMANDS = [evolve, replay, render, exportAnimation, plot, checkAdapter, studio, worker, doctor, presets, validate];

/**
 * Commander's usage errors in skelevo's one style: "error: option '--seed <s>'
 * argument 'x' is invalid. expected …" becomes "skelevo: --seed: expected …".
 * @param {string} text
 */
export function usageLine(text) {
  const [first, ...rest] = text.replace(/\n$/, '').split('\n');
  const m = /^error: (.*)$/.exec(first);
  if (!m) return text;
  const body = m[1];
  /** @type {[RegExp, (...parts: string[]) => string][]} */
  const patterns = [
    [/^option '(--[\w-]+)[^']*' argument '(.*)' is invalid\. (.*)$/s, (flag, _v, why) => `${flag}: ${why.replace(/^Allowed choices are (.*)\.$/, 'expected one of $1')}${why.startsWith('Allowed') ? `, found "${_v}"` : ''}`],
    [/^unknown option '(.*)'$/, (flag) => `${flag}: unknown option`],
    [/^required option '(--[\w-]+)[^']*' not specified$/, (flag) => `${flag}: required option not given`],
    [/^option '(--[\w-]+)[^']*' argument missing$/, (flag) => `${flag}: expected a value after it`],
    [/^option '(--[\w-]+)[^']*' cannot be used with option '(--[\w-]+)[^']*'$/, (a, b) => `${a}: cannot be combined with ${b}`],
    [/^missing required argument '(.*)'$/, (arg) => `<${arg}>: required argument not given`],
    [/^unknown command '(.*)'$/, (cmd) => `${cmd}: unknown command`],
    [/^too many arguments.*$/, () => body],
  ];
  for (const [re, say] of patterns) {
    const hit = re.exec(body);
    if (hit) {
      const hint = rest.filter((l) => l.trim()).map((l) => l.replace(/^\((.*)\)$/, '$1').replace(/^Did you mean/, 'did you mean')).join(' ');
      return `skelevo: ${say(...hit.slice(1))}${hint ? ` (${hint})` : ''}\n`;
    }
  }
  return `skelevo: ${body}${rest.length ? `\n${rest.join('\n')}` : ''}\n`;
}

/**
 * The program, every command registered, its usage errors in skelevo's style.
 * @param {{ writeOut?: (s: string) => void, writeErr?: (s: string) => void }} [io]  where help and errors go (default: the process's)
 */
export function createProgram(io = {}) {
  return programFor(cliOf(io));
}

/**
 * What one run of the command line writes to and exits with. The commands
 * write here, never to the process's streams, and set `exitCode` rather than
 * process.exitCode: a run in-process (the tests, a host program) then leaves
 * nothing behind for the next.
 * @typedef {{ write: (s: string) => unknown, isTTY?: boolean }} Sink
 * @typedef {{ out: Sink, err: Sink, exitCode: number }} Cli
 */

/**
 * @param {{ writeOut?: (s: string) => void, writeErr?: (s: string) => void }} io
 * @returns {Cli}
 */
function cliOf(io) {
  return {
    // the process's own streams when no sink is given, so that a terminal still gets evolve's progress bar
    out: io.writeOut ? { write: io.writeOut } : process.stdout,
    err: io.writeErr ? { write: io.writeErr } : process.stderr,
    exitCode: 0,
  };
}

/** @param {Cli} cli */
function programFor(cli) {
  const output = {
    writeOut: (/** @type {string} */ s) => { cli.out.write(s); },
    writeErr: (/** @type {string} */ s) => { cli.err.write(s); },
    outputError: (/** @type {string} */ str, /** @type {(s: string) => void} */ write) => write(usageLine(str)),
  };
  const program = new Command()
    .name('skelevo')
    .description('Evolve 2D skeletal creatures with a genetic algorithm on real physics.')
    .version(VERSION)
    .configureOutput(output)
    .exitOverride();
  for (const command of COMMANDS) command.register(program, cli);
  // every subcommand answers as the program does: one line, as the errors the library raises are
  for (const c of program.commands) c.configureOutput(output);
  return program;
}

/**
 * Runs the command line `argv` (as process.argv: node, script, arguments…);
 * every error becomes one line, `skelevo: <where>: <what>`, on `writeErr`.
 * @param {string[]} argv
 * @param {{ writeOut?: (s: string) => void, writeErr?: (s: string) => void }} [io]
 * @returns {Promise<number>}  the exit code (exits.js): an action's own (a failed check, a stopped run), or its error's
 */
export async function runCli(argv, io = {}) {
  const cli = cliOf(io);
  const writeErr = (/** @type {string} */ s) => { cli.err.write(s); };
  try {
    await programFor(cli).parseAsync(argv);
    return cli.exitCode;
  } catch (e) {
    // Commander already printed its message (or the help / version text).
    if (e instanceof CommanderError) return e.exitCode === 0 ? 0 : EXIT_USAGE;
    if (e instanceof SkelevoError) {
      writeErr(`skelevo: ${e}\n`);
      return e.exitCode;
    }
    // anything may be thrown: an Error's stack says most
    writeErr(`skelevo: internal error (please report it): ${/** @type {{ stack?: string } | null | undefined} */ (e)?.stack ?? e}\n`);
    return 1;
  }
}
