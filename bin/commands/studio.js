// skelevo studio: the browser studio's server, until a signal stops it.
import { spawn } from 'node:child_process';
import { availableParallelism } from 'node:os';
import { DEFAULT_ENGINE, startStudio, checkWorkers } from '../../lib/internals.js';
import { integer } from '../parse.js';
import { namingFlags, untilSignal } from '../exits.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('studio')
    .description('open the browser studio: draw a skeleton, evolve it live, play and export its elites')
    .option('--port <n>', 'port on 127.0.0.1 (0: any free port)', integer(0), 0)
    .option('--open', 'open it in the default browser', false)
    .option('--runs <dir>', 'where runs started in the studio are written', 'runs')
    .option('--engine <name|path>', 'physics adapter', DEFAULT_ENGINE)
    .option('--workers <n>', `worker threads every run evaluates on, shared (default: one per core, ${availableParallelism()} here)`, (v) => checkWorkers(integer(1)(v), '--workers'))
    .option('--max-runs <n>', `runs going at once; one more is refused with a 503 (default: one per core, ${availableParallelism()} here)`, integer(1))
    .action(async (o) => {
      const studio = await namingFlags(() => startStudio({
        port: o.port, runsDir: o.runs, engine: o.engine, workers: o.workers, maxRuns: o.maxRuns,
        onError: (e, r) => cli.err.write(`skelevo studio: ${r.method} ${r.url}: ${/** @type {any} */ (e)?.stack ?? e}\n`),
      }), { port: '--port', workers: '--workers', maxRuns: '--max-runs', engine: '--engine', runsDir: '--runs' });
      cli.out.write(`skelevo studio on ${studio.url} (loopback only; Ctrl-C to stop)\n`);
      if (o.open) openBrowser(cli, studio.url);
      await untilSignal();
      await studio.close();
    });
}

/** @param {import('../program.js').Cli} cli @param {string} url */
function openBrowser(cli, url) {
  const opener = process.platform === 'darwin' ? 'open' : process.platform === 'win32' ? 'start' : 'xdg-open';
  spawn(opener, [url], { stdio: 'ignore', detached: true, shell: process.platform === 'win32' }).on('error', () => {
    cli.err.write(`could not start a browser: open ${url} yourself\n`);
  }).unref();
}
