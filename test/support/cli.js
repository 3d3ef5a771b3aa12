// The command line run in this process, from a given directory, its output
// captured: what a command prints and exits with, without a process of its
// own. A spawn of bin/skelevo.js costs each call a Node start, the module
// graph and a WASM compile (0.5–1 s on a 2-core machine), which a test of a
// message or an exit code does not need. What only a real process shows (the
// exit code through the binary, a signal, a pipe, no hang) is still tested by
// spawning it: BIN and spawnSkelevo below.
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { runCli } from '../../bin/program.js';

export const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));

/**
 * A real skelevo process; a hang fails the test here (the process is killed)
 * rather than holding the suite.
 * @param {string[]} args
 * @param {string} [cwd]
 * @param {Record<string, string>} [env]  added to this process's
 */
export const spawnSkelevo = (args, cwd, env = {}) => spawnSync(process.execPath, [BIN, ...args], {
  cwd, encoding: 'utf8', timeout: 60_000, killSignal: 'SIGKILL', env: { ...process.env, ...env },
});

// One call at a time: the working directory is the process's, and two calls
// sharing it would read each other's relative paths.
let last = Promise.resolve();

/**
 * `skelevo …args` run by runCli in `cwd`, with the shape of spawnSync's
 * answer (status, stdout, stderr, signal) so a test reads it as it would a
 * spawned one's.
 * @param {string[]} args
 * @param {string} [cwd]
 * @returns {Promise<{ status: number, stdout: string, stderr: string, signal: null }>}
 */
export function runSkelevo(args, cwd) {
  const run = last.then(async () => {
    let stdout = '', stderr = '';
    const home = process.cwd();
    if (cwd) process.chdir(cwd);
    try {
      const status = await runCli(['node', 'skelevo', ...args], { writeOut: (s) => { stdout += s; }, writeErr: (s) => { stderr += s; } });
      return { status, stdout, stderr, signal: null };
    } finally {
      process.chdir(home);
    }
  });
  last = run.catch(() => {});
  return run;
}
