// skelevo doctor: what this machine can do with skelevo, and how to fix what is missing.
import { checkEnvironment } from '../../lib/internals.js';
import { namingFlags } from '../exits.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('doctor')
    .description('check what this machine can do with skelevo: Node and npm, the physics engine, node-canvas, a browser for the studio and Redis, with the command that fixes each thing missing')
    .option('--queue <url>', 'the Redis to try (default: redis://127.0.0.1:6379)')
    .action(async (o) => {
      const { checks, ok } = await namingFlags(() => checkEnvironment({ redisUrl: o.queue }), { queue: '--queue' });
      const width = Math.max(...checks.map((c) => c.name.length));
      for (const c of checks) {
        cli.out.write(`${c.ok ? 'ok     ' : c.core ? 'FAIL   ' : 'missing'} ${c.name.padEnd(width)}  ${c.detail}\n`);
        if (c.fix) cli.out.write(`        ${' '.repeat(width)}  fix: ${c.fix}\n`);
      }
      const missing = checks.filter((c) => !c.ok);
      cli.out.write(ok
        ? `skelevo works here${missing.length ? ` (without ${missing.map((c) => c.name).join(', ')})` : ', with everything'}\n`
        : `skelevo cannot run here: fix ${missing.filter((c) => c.core).map((c) => c.name).join(', ')} first\n`);
      if (!ok) cli.exitCode = 1;
    });
}
