// skelevo doctor: what this machine can do with skelevo, and how to fix what is missing.
import { checkEnvironment } from '../../lib/internals.js';
import { namingFlags } from '../exits.js';

/** @param {import('commander').Command} program */
export function register(program) {
  program.command('doctor')
    .description('check what this machine can do with skelevo: Node and npm, the physics engine, node-canvas, a browser for the studio and Redis, with the command that fixes each thing missing')
    .option('--queue <url>', 'the Redis to try (default: redis://127.0.0.1:6379)')
    .action(async (o) => {
      const { checks, ok } = await namingFlags(() => checkEnvironment({ redisUrl: o.queue }), { queue: '--queue' });
      const width = Math.max(...checks.map((c) => c.name.length));
      for (const c of checks) {
        process.stdout.write(`${c.ok ? 'ok     ' : c.core ? 'FAIL   ' : 'missing'} ${c.name.padEnd(width)}  ${c.detail}\n`);
        if (c.fix) process.stdout.write(`        ${' '.repeat(width)}  fix: ${c.fix}\n`);
      }
      const missing = checks.filter((c) => !c.ok);
      process.stdout.write(ok
        ? `skelevo works here${missing.length ? ` (without ${missing.map((c) => c.name).join(', ')})` : ', with everything'}\n`
        : `skelevo cannot run here: fix ${missing.filter((c) => c.core).map((c) => c.name).join(', ')} first\n`);
      if (!ok) process.exitCode = 1;
    });
}
