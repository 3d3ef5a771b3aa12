// skelevo validate: whether a file skelevo reads or writes is one it would
// accept, its kind worked out from what it holds (or forced with --kind).
import { Option } from 'commander';
import { validateFile, FILE_KINDS } from '../../lib/internals.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('validate')
    .description('check a file skelevo reads or writes, its kind found from what it holds: a skeleton, elite.json, settings file, '
      + 'config.json, checkpoint.json, archive.json, animation.json, a sprite sheet\'s atlas, a Spine file, generations.jsonl, elites.jsonl or .skelevo-run')
    .argument('<file>', 'a file skelevo reads or writes')
    .addOption(new Option('--kind <kind>', 'check it as this kind, whatever it holds').choices(FILE_KINDS))
    .action((file, o) => {
      cli.out.write(`${file}: ${validateFile(file, { kind: o.kind }).summary}\n`);
    });
}
