// skelevo check-adapter: the physics adapter conformance suite, run on a module.
import { loadEngine, checkAdapter } from '../../lib/index.js';
import { EXIT_USAGE } from '../exits.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('check-adapter')
    .description('run the physics adapter conformance suite against an adapter module')
    .argument('<adapter>', 'a built-in adapter name or the path of an adapter module')
    .action(async (spec) => {
      const engine = await loadEngine(spec);
      const results = checkAdapter(engine);
      for (const r of results) cli.out.write(`${r.ok ? 'ok  ' : 'FAIL'} ${r.name}${r.ok ? '' : `\n     ${r.error}`}\n`);
      const failed = results.filter((r) => !r.ok).length;
      cli.out.write(`${engine.name} ${engine.version}: ${results.length - failed} passed, ${failed} failed\n`);
      // the adapter is the user's input, as a skeleton file is: a failing one is exit 2, like any input skelevo refuses
      if (failed) cli.exitCode = EXIT_USAGE;
    });
}
