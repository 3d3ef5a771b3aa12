#!/usr/bin/env node
// The skelevo command line: one file per command under commands/, each a thin
// parser over the public entry (lib/index.js), wired up in program.js, which
// turns every error into one line, `skelevo: <where>: <what>`, with its
// class's exit code (exits.js).
import { runCli } from './program.js';

// A reader that stops reading (`skelevo replay … | head`) is not an error:
// what it wanted has been written, and the rest has nowhere to go.
process.stdout.on('error', (e) => {
  if (/** @type {NodeJS.ErrnoException} */ (e).code === 'EPIPE') process.exit(0);
  throw e;
});

process.exitCode = await runCli(process.argv);
