#!/usr/bin/env node
// The skelevo command line: one file per command under commands/, each a thin
// parser over the public entry (lib/index.js). This file wires them up and
// turns every error into one line, `skelevo: <where>: <what>`, with its
// class's exit code (exits.js).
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

// A reader that stops reading (`skelevo replay … | head`) is not an error:
// what it wanted has been written, and the rest has nowhere to go.
process.stdout.on('error', (e) => {
  if (/** @type {NodeJS.ErrnoException} */ (e).code === 'EPIPE') process.exit(0);
  throw e;
});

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

const program = new Command()
  .name('skelevo')
  .description('Evolve 2D skeletal creatures with a genetic algorithm on real physics.')
  .version(VERSION)
  .configureOutput({ outputError: (str, write) => write(usageLine(str)) })
  .exitOverride();
for (const command of COMMANDS) command.register(program);
// every subcommand answers as the program does: one line, as the errors the library raises are
for (const c of program.commands) c.configureOutput({ outputError: (str, write) => write(usageLine(str)) });

try {
  await program.parseAsync(process.argv);
} catch (e) {
  if (e instanceof CommanderError) {
    // Commander already printed its message (or the help / version text).
    process.exitCode = e.exitCode === 0 ? 0 : EXIT_USAGE;
  } else if (e instanceof SkelevoError) {
    process.stderr.write(`skelevo: ${e}\n`);
    process.exitCode = e.exitCode;
  } else {
    process.stderr.write(`skelevo: internal error (please report it): ${e?.stack ?? e}\n`);
    process.exitCode = 1;
  }
}
