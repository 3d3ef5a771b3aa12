// skelevo worker: evaluation jobs taken from a Redis queue, until a signal.
// Its defaults are the library's (startQueueWorker): this file reads flags.
import { Option } from 'commander';
import { POOL_DEFAULTS, QUEUE_WORKER_DEFAULTS, BUILTIN_ADAPTERS, startQueueWorker, checkWorkers } from '../../lib/internals.js';
import { integer, integerIn } from '../parse.js';
import { namingFlags, untilSignal } from '../exits.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('worker')
    .description('take evaluation jobs from a Redis queue (skelevo evolve --queue) and evaluate them here')
    .requiredOption('--queue <url>', 'redis://HOST:PORT[/DB] or rediss://… (a password in the URL is never printed) (required)')
    .option('--concurrency <n>', 'jobs taken at once (default: twice --threads, so that no thread idles at the end of a job)', integerIn(1, 1000))
    .option('--threads <n>', `worker threads evaluating each job on this machine (default: one per core, ${QUEUE_WORKER_DEFAULTS.threads()} here)`, (v) => checkWorkers(integer(1)(v), '--threads'))
    .addOption(new Option('--workers <n>', 'the same as --threads (the word evolve uses)').argParser((v) => checkWorkers(integer(1)(v), '--workers')).conflicts('threads'))
    .option('--lock-duration <ms>', `a job whose worker stops renewing its lock this long is re-run elsewhere (default: ${QUEUE_WORKER_DEFAULTS.lockDuration})`, integer(500))
    .option('--eval-timeout <ms>', `time limit of one evaluation: one that overruns it is stopped and counts as failed; SIGTERM waits at most this long for the jobs under way (default: ${POOL_DEFAULTS.evaluationTimeout})`, integer(1))
    .option('--engine <path>', 'also run jobs of runs on this adapter module (relative to this directory; repeatable). '
      + `Built in: ${Object.keys(BUILTIN_ADAPTERS).join(', ')}. A run names its engine by adapter name, never by path`, (v, all = []) => [...all, v])
    .action(async (o) => {
      const log = (/** @type {string} */ line) => cli.err.write(`${new Date().toISOString()} ${line}\n`);
      const w = await namingFlags(() => startQueueWorker({
        url: o.queue, engines: o.engine ?? [], concurrency: o.concurrency, threads: o.workers ?? o.threads,
        lockDuration: o.lockDuration, evaluationTimeout: o.evalTimeout, log,
      }));
      await untilSignal();
      log(`stopping: finishing the jobs under way (for at most ${w.settings.evaluationTimeout} ms, --eval-timeout)`);
      await w.close();
    });
}
